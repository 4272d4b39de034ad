/**
 * The walking turn, as the steering goal states it ("walking, a 90° heading change takes ≤ 4 s
 * with ≥ 50 % of straight-line speed kept"): the spider stands for a moment drawn from the seed
 * (src/control/standing-start.ts), the walker walks straight, then ← (or →) is held as
 * the drive keys hold it — the side's turning controller takes over when the set has one, the
 * heading command moving as the keys move it — until the body has turned 90° or the time is up.
 *
 * Measured per seed: the seconds from the key to 90° turned; the walking speed meanwhile and over
 * the straight walk's last seconds before it, each the mean of windows' ground covered (as the
 * robustness experiment measures a turning phase: a curve still gets each window's progress);
 * vital contact (falls) and leg interlocks until then. Each seed is a pure function of
 * (controllers, side, seed, options).
 */
import { wrapAngle } from '../core/math/angles';
import { median } from '../core/math/median';
import type { ControllerSpec } from '../controllers/controller-spec';
import { attachSwitcher } from '../controllers/episode-switcher';
import { IDLE } from '../controllers/scripted-controllers';
import { Episode } from '../sim/episode';
import { type ControllerSet, type Driver, driverFor, driverLabels, driverSpecs } from './drivers';
import { HeadingCommander, type HeadingCommanderSettings, type Turn, commanderSettingsFor } from './heading-commander';
import { meanWalkingSpeed } from './speed';
import { standingStartSeconds } from './standing-start';
import { ScoredStepRecord } from './step-record';

export type TurnSide = 'left' | 'right';

export interface WalkingTurnOptions {
  /** Seconds of straight walking before the key (the straight speed is measured over its last 2). */
  readonly straightSeconds?: number;
  /** Seconds the key may be held before the turn counts as not made. */
  readonly limitSeconds?: number;
  /** The speed windows' length, seconds. */
  readonly speedWindowSeconds?: number;
  /** How the held key moves the heading command (default: as the turning controller was trained to follow it). */
  readonly commander?: HeadingCommanderSettings;
}

export interface WalkingTurnSeed {
  seed: number;
  side: TurnSide;
  /** Seconds from the key to 90° turned; null if not within the limit. */
  turn90Seconds: number | null;
  /** Degrees turned towards the side from the key to 90° or the limit (unwrapped). */
  turnedDegrees: number;
  /** Mean walking speed over the straight walk's last 2 s (units per second). */
  straightSpeed: number;
  /** Mean walking speed from the key to 90° (or to the limit). */
  turnSpeed: number;
  relativeSpeed: number;
  falls: number;
  interlocks: number;
}

const DEG = Math.PI / 180;
const QUARTER = 90 * DEG;

/** One seed: walk straight, then hold the turn. */
export function runWalkingTurn(
  controllers: ControllerSet,
  side: TurnSide,
  seed: number,
  options: WalkingTurnOptions = {},
): WalkingTurnSeed {
  const straight = options.straightSeconds ?? 4;
  const limit = options.limitSeconds ?? 8;
  if (!(straight >= 2) || !(limit > 0))
    throw new Error('walking turn: straightSeconds must be ≥ 2 and limitSeconds > 0');
  const stand = standingStartSeconds(seed);
  const episode = new Episode(IDLE, { task: 'walk' }, seed, {
    seconds: stand + straight + limit,
    ignoreTaskStop: true,
  });
  const dt = episode.dt;
  const switcher = attachSwitcher(episode, driverSpecs(controllers) as Record<Driver, ControllerSpec>, 'stand');
  const commander = new HeadingCommander(options.commander);
  const steps = Math.round((stand + straight + limit) / dt);
  const record = new ScoredStepRecord(steps + 1, Math.round(0.5 / dt));
  const walkStep = Math.round(stand / dt);
  const keyStep = walkStep + Math.round(straight / dt);
  const turn: Turn = side === 'left' ? 1 : -1;
  let n = 0; // scored steps done; position sample k is after k steps
  let reached = -1;
  let turnedSoFar = 0;
  let lastHeading = 0;
  while (!episode.done) {
    if (episode.phase === 'scored') {
      const heading = episode.heading();
      const driver = n >= walkStep ? driverFor(controllers, 'walk', n >= keyStep ? turn : 0) : 'stand';
      if (switcher.switchTo(driver)) commander.reset(options.commander ?? commanderSettingsFor(controllers[driver]));
      episode.headingCommand = commander.update(n >= keyStep ? turn : 0, heading, dt);
      if (n === 0) record.start(episode.spider);
    }
    if (!episode.step()) break;
    if (episode.phase !== 'scored') continue;
    n = episode.scoredStepCount;
    record.record(episode.spider, n - 1);
    const heading = episode.heading();
    if (n > keyStep) turnedSoFar += turn * wrapAngle(heading - lastHeading);
    lastHeading = heading;
    if (n > keyStep && turnedSoFar >= QUARTER) {
      reached = n;
      break; // the turn is what is measured; the course and robustness runs go on for longer
    }
  }
  const window = Math.max(1, Math.round((options.speedWindowSeconds ?? 0.5) / dt));
  const straightSpeed = meanWalkingSpeed(record.position, keyStep - Math.round(2 / dt), keyStep, window, dt);
  const turnEnd = reached >= 0 ? reached : n;
  const turnSpeed = meanWalkingSpeed(record.position, keyStep, turnEnd, window, dt);
  return {
    seed,
    side,
    turn90Seconds: reached >= 0 ? (reached - keyStep) * dt : null,
    turnedDegrees: turnedSoFar / DEG,
    straightSpeed,
    turnSpeed,
    relativeSpeed: straightSpeed > 0 ? turnSpeed / straightSpeed : 0,
    falls: record.fallCount(0, n, Math.round(0.5 / dt)),
    interlocks: record.interlockCount,
  };
}

export interface WalkingTurnResult {
  controllers: Partial<Record<Driver, string>>;
  runs: WalkingTurnSeed[];
  totals: {
    runs: number;
    /** Runs that turned 90° within the limit. */
    turned: number;
    medianTurn90Seconds: number | null;
    maxTurn90Seconds: number | null;
    medianRelativeSpeed: number | null;
    minRelativeSpeed: number | null;
    falls: number;
    interlocks: number;
  };
}

/** Seeds firstSeed … firstSeed + seeds − 1, each side asked for. */
export function runWalkingTurnExperiment(
  controllers: ControllerSet,
  sides: readonly TurnSide[],
  seeds: number,
  firstSeed = 1,
  options: WalkingTurnOptions = {},
): WalkingTurnResult {
  const runs: WalkingTurnSeed[] = [];
  for (let s = firstSeed; s < firstSeed + seeds; s++)
    for (const side of sides) runs.push(runWalkingTurn(controllers, side, s, options));
  const made = runs.flatMap((r) => (r.turn90Seconds === null ? [] : [r.turn90Seconds]));
  const rel = runs.map((r) => r.relativeSpeed);
  return {
    controllers: driverLabels(controllers),
    runs,
    totals: {
      runs: runs.length,
      turned: made.length,
      // A turn not made counts as longer than any.
      medianTurn90Seconds: made.length * 2 > runs.length ? medianWithMissing(made, runs.length) : null,
      maxTurn90Seconds: made.length === runs.length && made.length > 0 ? Math.max(...made) : null,
      medianRelativeSpeed: rel.length ? median(rel) : null,
      minRelativeSpeed: rel.length ? Math.min(...rel) : null,
      falls: runs.reduce((k, r) => k + r.falls, 0),
      interlocks: runs.reduce((k, r) => k + r.interlocks, 0),
    },
  };
}

/** The median of `total` values of which those not in `made` are +∞ (the caller checks it is finite). */
function medianWithMissing(made: readonly number[], total: number): number {
  const all = [...made, ...new Array<number>(total - made.length).fill(Number.POSITIVE_INFINITY)];
  return median(all);
}
