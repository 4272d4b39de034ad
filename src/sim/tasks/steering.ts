/**
 * Steering (not in the thesis): a walk along a commanded heading that turns. The command is the
 * heading change asked for since the scored phase began, in radians, counter-clockwise seen from
 * above (a left turn, like the yaw sensor). The episode subtracts it from the yaw input, so a
 * walker that holds its takeover heading (controller heading 'takeover') follows it.
 *
 * The schedule alternates straight stretches and turns at a fixed rate (as a held arrow key
 * turns the command), each stretch's length, each turn's size and its side drawn from the
 * episode's seed on a stream of its own; optionally it starts with a step to one side. The walk
 * is measured in windows: each window's displacement counts along the commanded direction at the
 * window's middle, and what went sideways of it counts against (× lateralWeight), so a walker
 * must turn to score, and a crab that slides sideways does not.
 */
import { z } from 'zod';
import { Rng, mixSeed } from '../../core/rng/rng';
import { wrapAngle } from '../../core/math/angles';
import { detCos, detSin } from '../../core/math/det-math';

const range = (min: number, max: number) =>
  z
    .tuple([z.number().nonnegative(), z.number().nonnegative()])
    .refine(([a, b]) => a <= b, 'the range must be [min, max] with min ≤ max')
    .default([min, max]);

export const steerSettingsSchema = z.strictObject({
  /** Seconds of straight command before each turn, drawn uniformly. */
  straightSeconds: range(1.5, 3),
  /** Size of each turn in degrees, drawn uniformly. */
  turnDegrees: range(60, 120),
  /**
   * A heading step at the start: the command begins this many degrees to one side (drawn
   * uniformly, the side as for turns), so that a walker scores only by turning to it and holding
   * it — a walk that ignores the yaw input goes off at that angle. Absent: 0 (and no draw, so
   * schedules without it are as before).
   */
  offsetDegrees: z
    .tuple([z.number().nonnegative(), z.number().nonnegative()])
    .refine(([a, b]) => a <= b, 'the range must be [min, max] with min ≤ max')
    .optional(),
  /** How fast the command turns, degrees per second (the drive keys' rate). */
  turnRateDegrees: z.number().positive().max(720).default(60),
  /** Which way the turns go; 'alternate': the first side drawn, then left and right by turns. */
  directions: z.enum(['both', 'left', 'right', 'alternate']).default('both'),
  /** k in along − k·sideways. */
  lateralWeight: z.number().nonnegative().default(1),
  /** Length of the measuring windows, seconds. */
  windowSeconds: z.number().positive().max(10).default(0.5),
  /**
   * 'walk' (absent): walk along the command. 'spin': turn on the spot with it — each window scores
   * the turn made towards the command's own turn in that window (no more than it turned), less
   * lateralWeight × the distance the sternum moved. 'arc': walk while turning with it — each
   * window scores the ground covered along the body's own heading (less lateralWeight × what went
   * sideways of it) × (arcStraightCredit + (1 − arcStraightCredit) × the fraction of the command's
   * turn in that window that the body made), so a walker that keeps straight on scores only the
   * credit, however the command runs (see ArcProgress).
   */
  mode: z.enum(['walk', 'spin', 'arc']).optional(),
  /** 'arc': the share of a window's ground that counts without any turn (absent: 0.25). */
  arcStraightCredit: z.number().min(0).max(1).optional(),
  /**
   * 'arc': a window's ground counts up to this many units a second (absent: no cap), so that
   * beyond a walking speed only the turn pays: a tight turn, not a fast wide curve.
   */
  arcSpeedCap: z.number().positive().optional(),
  /**
   * Keep the command within this many degrees of the turn the body has made (as the drive keys'
   * HeadingCommander does), so a body that lags is asked for "as fast as you can" instead of a
   * command that runs away past 180°; absent: no limit.
   */
  maxLeadDegrees: z.number().positive().max(180).optional(),
});
export type SteerSettings = z.infer<typeof steerSettingsSchema>;

/** Distinguishes the schedule's draws from the episode's other seeded draws (lead-in, perturbation). */
const STEER_STREAM = 0x57ee7;
const DEG = Math.PI / 180;

/** A piecewise-linear command: knot times and the command there (radians). */
export class SteerSchedule {
  private readonly times: Float64Array;
  private readonly values: Float64Array;
  private last = 0;

  constructor(settings: SteerSettings, seed: number, seconds: number) {
    const rng = new Rng(mixSeed(seed, STEER_STREAM));
    const rate = settings.turnRateDegrees * DEG;
    let side: boolean | null = null;
    const leftward = (): boolean => {
      if (settings.directions !== 'alternate')
        return settings.directions === 'left' || (settings.directions === 'both' && rng.chance(0.5));
      side = side === null ? rng.chance(0.5) : !side;
      return side;
    };
    let h = 0;
    if (settings.offsetDegrees) {
      const size = rng.uniform(settings.offsetDegrees[0], settings.offsetDegrees[1]) * DEG;
      h = leftward() ? size : -size;
    }
    const times = [0];
    const values = [h];
    let t = 0;
    const [s0, s1] = settings.straightSeconds;
    const [d0, d1] = settings.turnDegrees;
    // Stretches and turns until the episode is over (a live session's Infinity stops at an hour).
    const end = Math.min(seconds, 3600);
    while (t < end) {
      t += rng.uniform(s0, s1);
      times.push(t);
      values.push(h);
      const size = rng.uniform(d0, d1) * DEG;
      const turn = leftward() ? size : -size;
      t += Math.abs(turn) / rate;
      h += turn;
      times.push(t);
      values.push(h);
      if (s1 === 0 && size === 0) break; // a degenerate schedule of zeros: one knot pair is enough
    }
    this.times = Float64Array.from(times);
    this.values = Float64Array.from(values);
  }

  /** The command at scored time t (allocation-free; fastest when t only grows). */
  at(t: number): number {
    const times = this.times;
    let i = this.last;
    if (t < times[i]!) i = 0;
    while (i + 1 < times.length && times[i + 1]! <= t) i++;
    this.last = i;
    if (i + 1 >= times.length) return this.values[i]!;
    const t0 = times[i]!;
    const t1 = times[i + 1]!;
    const v0 = this.values[i]!;
    return t1 > t0 ? v0 + ((this.values[i + 1]! - v0) * (t - t0)) / (t1 - t0) : v0;
  }
}

/** What the walk task feeds a steering measure each scored step, and asks it for. */
export interface SteerMeasure {
  /** The sternum where the scored phase begins, and the world heading the command is measured from. */
  begin(x: number, z: number, baseHeading: number): void;
  /** The sternum and its world heading at scored time `time`. */
  record(time: number, x: number, z: number, heading: number): void;
  /** The score so far (≥ 0), the open window included. */
  distance(): number;
  /** Named parts for logs. */
  parts(): Record<string, number>;
}

/** A measure for the settings' mode. */
export function steerMeasure(settings: SteerSettings, schedule: SteerSchedule): SteerMeasure {
  if (settings.mode === 'spin') return new SpinProgress(settings, schedule);
  if (settings.mode === 'arc') return new ArcProgress(settings, schedule);
  return new SteerProgress(settings, schedule);
}

/** WindowedMeasure.project's result (module scratch: the measures run one step at a time). */
const _split = { along: 0, sideways: 0 };

/**
 * The window bookkeeping the measures share: where the open window began, the latest sample, and
 * the body's heading at the window's start and its turn since (unwrapped step by step). A window
 * closes on the first sample at least `windowSeconds` after it began.
 */
abstract class WindowedMeasure implements SteerMeasure {
  protected windowStart = 0;
  protected startX = 0;
  protected startZ = 0;
  protected lastTime = 0;
  protected lastX = 0;
  protected lastZ = 0;
  protected windowHeading = 0;
  protected windowTurn = 0;
  private lastHeading = 0;

  constructor(
    protected readonly settings: SteerSettings,
    protected readonly schedule: SteerSchedule,
  ) {}

  begin(x: number, z: number, baseHeading: number): void {
    this.windowStart = 0;
    this.startX = this.lastX = x;
    this.startZ = this.lastZ = z;
    this.lastTime = 0;
    this.lastHeading = this.windowHeading = baseHeading;
    this.windowTurn = 0;
    this.restart(baseHeading);
  }

  record(time: number, x: number, z: number, heading: number): void {
    this.windowTurn += wrapAngle(heading - this.lastHeading);
    this.lastHeading = heading;
    this.lastX = x;
    this.lastZ = z;
    this.lastTime = time;
    if (time - this.windowStart < this.settings.windowSeconds - 1e-9) return;
    this.closeWindow();
    this.windowStart = time;
    this.startX = x;
    this.startZ = z;
    this.windowHeading = heading;
    this.windowTurn = 0;
  }

  /** The command's turn in the open window (radians, signed). */
  protected windowAsked(): number {
    return this.schedule.at(this.lastTime) - this.schedule.at(this.windowStart);
  }

  /**
   * Splits the open window's displacement into along the heading h and sideways of it (into
   * _split); forward for a yaw h is (sin h, cos h) in (x, z), as the yaw sensor defines it.
   */
  protected project(h: number): void {
    const fx = detSin(h);
    const fz = detCos(h);
    const dx = this.lastX - this.startX;
    const dz = this.lastZ - this.startZ;
    _split.along = dx * fx + dz * fz;
    _split.sideways = Math.abs(dx * fz - dz * fx);
  }

  /** Totals back to zero at the start of the scored phase. */
  protected abstract restart(baseHeading: number): void;
  /** Adds the window from (windowStart, start) to (lastTime, last) to the totals. */
  protected abstract closeWindow(): void;
  abstract distance(): number;
  abstract parts(): Record<string, number>;
}

/**
 * Accumulates progress along the commanded direction, window by window. `baseHeading` is the
 * world yaw the command is measured from (the heading when the scored phase began); forward for
 * a yaw h is (sin h, cos h) in (x, z), as the yaw sensor's atan2(f.x, f.z) defines it.
 */
export class SteerProgress extends WindowedMeasure {
  along = 0;
  sideways = 0;
  private baseHeading = 0;
  /** The open window's parts, written by measureWindow. */
  private windowAlong = 0;
  private windowSideways = 0;

  protected restart(baseHeading: number): void {
    this.along = 0;
    this.sideways = 0;
    this.baseHeading = baseHeading;
  }

  protected closeWindow(): void {
    this.measureWindow();
    this.along += this.windowAlong;
    this.sideways += this.windowSideways;
  }

  /** The open window's displacement along the command at its middle, and sideways of it. */
  private measureWindow(): void {
    if (this.lastTime <= this.windowStart) {
      this.windowAlong = 0;
      this.windowSideways = 0;
      return;
    }
    this.project(this.baseHeading + this.schedule.at(0.5 * (this.windowStart + this.lastTime)));
    this.windowAlong = _split.along;
    this.windowSideways = _split.sideways;
  }

  /** max(along − k·sideways, 0), the open window included. */
  distance(): number {
    this.measureWindow();
    const along = this.along + this.windowAlong;
    const sideways = this.sideways + this.windowSideways;
    return Math.max(along - this.settings.lateralWeight * sideways, 0);
  }

  parts(): Record<string, number> {
    return { along: this.along, sideways: this.sideways };
  }
}

/**
 * Turning on the spot, window by window: the turn made in the direction the command turned in
 * that window, up to as far as it turned, less lateralWeight × the ground distance moved.
 */
export class SpinProgress extends WindowedMeasure {
  turned = 0;
  moved = 0;

  protected restart(): void {
    this.turned = 0;
    this.moved = 0;
  }

  protected closeWindow(): void {
    this.turned += this.windowScore();
    this.moved += this.windowMoved();
  }

  private windowScore(): number {
    const asked = this.windowAsked();
    if (asked === 0) return 0;
    const made = Math.sign(asked) * this.windowTurn;
    return Math.min(Math.abs(asked), Math.max(0, made));
  }

  private windowMoved(): number {
    return Math.hypot(this.lastX - this.startX, this.lastZ - this.startZ);
  }

  distance(): number {
    const open = this.windowScore();
    const moved = this.moved + this.windowMoved();
    return Math.max(this.turned + open - this.settings.lateralWeight * moved, 0);
  }

  parts(): Record<string, number> {
    return { turned: this.turned, moved: this.moved };
  }
}

/**
 * Walking a curve. Each window's ground counts along the body's mean heading in it (the heading at
 * its start plus half the turn made in it) less lateralWeight × what went sideways of that, up to
 * arcSpeedCap; ground lost (a window that went backwards) counts against in full. A window's
 * ground is weighted by c + (1 − c) × F, c = arcStraightCredit and F the share of the command's
 * turning so far (from the schedule, not the lead-limited command; over the windows in which it
 * turned, each turn counted the way it went) that the body made with it, in [0, 1]; while the
 * command has not turned yet, F = 1. The score is the sum, at least 0.
 * Unlike 'walk', a walker that keeps straight on earns only c of its ground however far the
 * command has run ahead; and because both the ground and the turn are totals, a body that rocks
 * forwards and back, or wobbles its heading, earns nothing for it (session 13: per-window credit
 * with lost ground ignored bred exactly that).
 */
export class ArcProgress extends WindowedMeasure {
  /** Total ground along the heading, less sideways, before the turn factor (for logs). */
  ground = 0;
  /** Total score, before the floor at 0. */
  score = 0;
  /** Totals over the windows in which the command turned: how far it turned, and the body with it (radians). */
  private askedSoFar = 0;
  private madeSoFar = 0;

  protected restart(): void {
    this.ground = 0;
    this.score = 0;
    this.askedSoFar = 0;
    this.madeSoFar = 0;
  }

  protected closeWindow(): void {
    const ground = this.windowGround();
    this.ground += ground;
    this.score += this.windowScore(ground);
    const asked = this.windowAsked();
    this.askedSoFar += Math.abs(asked);
    this.madeSoFar += Math.sign(asked) * this.windowTurn;
  }

  /** along − k·sideways of the open window, along its mean heading, up to the speed cap. */
  private windowGround(): number {
    this.project(this.windowHeading + 0.5 * this.windowTurn);
    const ground = _split.along - this.settings.lateralWeight * _split.sideways;
    const cap = this.settings.arcSpeedCap;
    return cap === undefined ? ground : Math.min(ground, cap * (this.lastTime - this.windowStart));
  }

  /** The open window's score for its ground: lost ground in full, gained ground × the turn factor. */
  private windowScore(ground: number): number {
    if (ground <= 0) return ground;
    const asked = this.windowAsked();
    const total = this.askedSoFar + Math.abs(asked);
    if (total === 0) return ground;
    const made = this.madeSoFar + Math.sign(asked) * this.windowTurn;
    const follow = Math.min(Math.max(made / total, 0), 1);
    const credit = this.settings.arcStraightCredit ?? 0.25;
    return ground * (credit + (1 - credit) * follow);
  }

  distance(): number {
    return Math.max(this.score + this.windowScore(this.windowGround()), 0);
  }

  parts(): Record<string, number> {
    return { ground: this.ground, arc: this.score };
  }
}
