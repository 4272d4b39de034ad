/**
 * One switching episode: a fresh spider, a stander and a walker (and the turning controllers there
 * are: src/control/drivers.ts) behind a ControllerSwitcher, and a schedule of phases (who drives,
 * for how many control steps, and whether a turn is held: the drive keys' ← / →, turning the
 * episode's heading command). Stepped like an Episode (the app can
 * run one live); records every scored step's sternum velocity, and its position, vital contact
 * and interlocks as every control experiment does (ScoredStepRecord). A pure function of (controllers, schedule,
 * options): no clock, no Math.random.
 */
import { Episode, type EpisodeEnd, type EpisodeOptions } from '../sim/episode';
import { resolveSpiderOptions } from '../sim/physics/options';
import type { Vec3Out } from '../sim/spider-api';
import { HeadingCommander, type Turn, commanderSettingsFor } from './heading-commander';
import type { InterlockDetector } from '../sim/interlock';
import { ScoredStepRecord } from './step-record';
import type { ControllerSpec } from '../controllers/controller-spec';
import { attachSwitcher } from '../controllers/episode-switcher';
import { type ControllerSet, type Driver, driverFor, driverSpecs, type Role } from './drivers';
import { IDLE } from '../controllers/scripted-controllers';
import type { ControllerSwitcher, SwitcherSettings } from '../controllers/switcher';

export interface SchedulePhase {
  readonly role: Role;
  readonly steps: number;
  /** A turn held through the phase (+1 left, −1 right; absent or 0: none). */
  readonly turn?: Turn;
}

export interface SwitchingRunOptions {
  readonly switcher?: Partial<SwitcherSettings>;
  /** Physics options and a seeded start-pose perturbation, as for any episode. */
  readonly spider?: EpisodeOptions['spider'];
  readonly perturbation?: EpisodeOptions['perturbation'];
  readonly seed?: number;
  /** Contact steps past which a leg-leg contact is an interlock (default 0.5 s). */
  readonly interlockSteps?: number;
}

/** A phase as run: who drove steps [start, end). */
export interface RunPhase {
  readonly role: Role;
  readonly turn: Turn;
  /** The controller that drove it: the role's, or a turning controller (src/control/drivers.ts). */
  readonly driver: Driver;
  readonly start: number;
  readonly end: number;
}

export class SwitchingRun {
  readonly episode: Episode;
  readonly switcher: ControllerSwitcher<Driver>;
  private readonly controllers: ControllerSet;
  readonly schedule: readonly SchedulePhase[];
  readonly dt: number;
  /** Scored steps the schedule asks for. */
  readonly totalSteps: number;
  /** Per scored step i (3 values each): the sternum's velocity after step i. */
  readonly velocity: Float64Array;
  /** Position sample k (3 values each) = the sternum's position after k scored steps; sample 0 the start. */
  readonly position: Float64Array;
  /** Per scored step: 1 when a vital part touched the ground. */
  readonly vital: Uint8Array;
  readonly interlocks: InterlockDetector;
  private readonly record: ScoredStepRecord;
  private readonly boundaries: Int32Array;
  private phaseIdx = 0;
  private steps = 0;
  private readonly v: Vec3Out = { x: 0, y: 0, z: 0 };
  private readonly commander = new HeadingCommander();
  /** Whether any phase holds a turn (without one the heading command stays 0 and is not computed). */
  private readonly turns: boolean;

  constructor(controllers: ControllerSet, schedule: readonly SchedulePhase[], options: SwitchingRunOptions = {}) {
    if (schedule.length === 0) throw new Error('a switching run needs at least one phase');
    for (const [i, p] of schedule.entries()) {
      if (!(Number.isInteger(p.steps) && p.steps >= 1))
        throw new Error(`schedule[${i}].steps: must be an integer ≥ 1, got ${p.steps}`);
    }
    this.schedule = schedule;
    this.turns = schedule.some((p) => (p.turn ?? 0) !== 0);
    this.dt = resolveSpiderOptions(options.spider ?? {}).controlDt;
    this.boundaries = new Int32Array(schedule.length + 1);
    schedule.forEach((p, i) => (this.boundaries[i + 1] = this.boundaries[i]! + p.steps));
    this.totalSteps = this.boundaries[schedule.length]!;
    this.episode = new Episode(IDLE, { task: 'walk' }, options.seed ?? 0, {
      spider: options.spider,
      perturbation: options.perturbation ?? null,
      seconds: this.totalSteps * this.dt,
      ignoreTaskStop: true,
    });
    this.controllers = controllers;
    const first = schedule[0]!;
    const specs = driverSpecs(controllers) as Record<Driver, ControllerSpec>;
    this.switcher = attachSwitcher(
      this.episode,
      specs,
      driverFor(controllers, first.role, first.turn ?? 0),
      options.switcher,
    );
    this.velocity = new Float64Array(3 * this.totalSteps);
    this.record = new ScoredStepRecord(this.totalSteps, options.interlockSteps ?? Math.round(0.5 / this.dt));
    this.position = this.record.position;
    this.vital = this.record.vital;
    this.interlocks = this.record.interlocks;
  }

  /** Scored steps recorded so far. */
  get stepCount(): number {
    return this.steps;
  }
  get done(): boolean {
    return this.episode.done;
  }
  /** How the episode ended (null while it runs): 'completed' unless the body or a controller failed. */
  get end(): EpisodeEnd | null {
    return this.episode.done ? this.episode.result().end : null;
  }
  get reason(): string | null {
    return this.episode.done ? this.episode.result().reason : null;
  }

  /** Advances one control step (preparation steps included); false once the run is over. */
  step(): boolean {
    const ep = this.episode;
    if (ep.done) return false;
    if (ep.phase !== 'scored') {
      ep.step();
      if ((ep.phase as string) === 'scored') this.record.start(ep.spider);
      return !ep.done;
    }
    const k = this.steps;
    while (k >= this.boundaries[this.phaseIdx + 1]!) this.phaseIdx++;
    const phase = this.schedule[this.phaseIdx]!;
    // A switch (or the scored phase's start) is a takeover: the command starts again from 0.
    const driver = driverFor(this.controllers, phase.role, phase.turn ?? 0);
    if (this.switcher.switchTo(driver) || k === 0) this.commander.reset(commanderSettingsFor(this.controllers[driver]));
    if (this.turns) {
      ep.headingCommand = this.commander.update(phase.turn ?? 0, ep.heading(), this.dt);
    }
    ep.step();
    if (ep.scoredStepCount === k) return false; // the body or a controller failed before the step counted
    const s = ep.spider;
    s.sternumVelocity(this.v);
    this.velocity[3 * k] = this.v.x;
    this.velocity[3 * k + 1] = this.v.y;
    this.velocity[3 * k + 2] = this.v.z;
    this.record.record(s, k);
    this.steps = k + 1;
    return !ep.done;
  }

  /** Runs to the end of the schedule (or until the body fails). */
  run(): this {
    while (this.step());
    return this;
  }

  /** The phases as run (the last one cut short if the run ended early). */
  phases(): RunPhase[] {
    const out: RunPhase[] = [];
    for (let i = 0; i < this.schedule.length; i++) {
      const start = this.boundaries[i]!;
      if (start >= this.steps) break;
      const p = this.schedule[i]!;
      const turn = p.turn ?? 0;
      const driver = driverFor(this.controllers, p.role, turn);
      out.push({ role: p.role, turn, driver, start, end: Math.min(this.boundaries[i + 1]!, this.steps) });
    }
    return out;
  }
}

/** A schedule from phase lengths in seconds (each at least one step). */
export function scheduleFromSeconds(phases: readonly { role: Role; seconds: number }[], dt: number): SchedulePhase[] {
  return phases.map((p) => ({ role: p.role, steps: Math.max(1, Math.round(p.seconds / dt)) }));
}
