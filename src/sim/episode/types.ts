/** The episode runner's public types (src/sim/episode.ts re-exports them). */
import type { Episode } from '../episode';
import type { SpiderOptions } from '../physics/spider';
import type { SensorSettings, SternumFrame } from '../sensors';
import type { SpiderSim, Vec3Out } from '../spider-api';
import type { TaskSettings } from '../tasks/registry';
import type { LeadIn } from './lead-in';
import type { EpisodeSummary } from './summary';
import type { EpisodeTrace } from './trace';

/** What the episode needs from the physics beyond SpiderSim (the cannon-es spider has both). */
export interface EpisodeSpider extends SpiderSim {
  /** Preparation mode: every joint servoed to its rest angle with the thesis's gentler motor. */
  setPreparation(on: boolean): void;
  /**
   * 1/0 per body (bodyNames order): touched the ground during the last control step. Optional:
   * without it, a step with vital contact counts as one vital part on the ground.
   */
  readGroundContacts?(out: Uint8Array): void;
}

export interface EpisodeOptions<S extends EpisodeSpider = EpisodeSpider> {
  /** Physics options (mass variant, solver iterations, ...). */
  spider?: SpiderOptions;
  sensors?: Partial<SensorSettings>;
  /** Keep a per-step trace of the scored phase; `bodies` adds every body's pose. */
  trace?: boolean | { bodies: boolean };
  /**
   * Varied start poses: after the preparation, `seconds` more unscored seconds with every actuated
   * joint driven (by the normal motors) to its rest angle plus a uniform offset in ±jointAngle
   * radians (clamped to its range), drawn from the episode's seed.
   */
  perturbation?: { jointAngle: number; seconds: number } | null;
  /**
   * Lead-in (switch robustness): after the preparation and any perturbation, other controllers
   * drive the spider for some unscored seconds, one segment after another (a segment may be the
   * episode's own controller, 'self', each segment's controller reset as it begins); then the episode's controller takes over (reset,
   * as a drive-mode switch resets it) and the scored phase begins. The summary and the walk task
   * measure from where the lead-in left the sternum. The controllers' clock (the `time` argument
   * and the sin/cos inputs) runs on across the takeover, from 0 when the lead-in begins: drive mode
   * and the switching experiments keep the episode's clock at a switch, so the candidate learns to
   * take over at any phase of it. Task time (lifespan, checks) counts scored seconds only.
   */
  leadIn?: LeadIn | null;
  /** Scored seconds, overriding the task's (Infinity for a live session). */
  seconds?: number;
  /** Keep going when the task says stop (a live session); the end reason stays 'completed'. */
  ignoreTaskStop?: boolean;
  /**
   * Early-termination hook, called after every scored step: a string ends the episode now
   * ('early-stop', that string as the reason) with the task's fitness so far. For settings that
   * must travel to workers, prefer a task's own options (walk's `hopeless` checks).
   */
  earlyStop?: (episode: Episode<S>) => string | null;
  /**
   * The sternum's body axes for the attitude sensors and the upright test. Default: read from the
   * spider when the episode is built, which is right for a fresh spider (it faces +z, upright);
   * pass it (e.g. THESIS_STERNUM_FRAME, or another episode's `frame`) when the factory hands over
   * a spider that has already moved.
   */
  sternumFrame?: SternumFrame;
  /** Builds the spider (default: the cannon-es spider, createSpider). */
  spiderFactory?: (options: SpiderOptions) => S;
}

/**
 * Why an episode ended: it ran its length, the task stopped it (`reason` says why), the earlyStop
 * hook did, the body went NaN or exploded, the controller threw, or the caller stopped it.
 */
export type EpisodeEnd = 'completed' | 'task' | 'early-stop' | 'unhealthy' | 'controller-error' | 'stopped';

export interface EpisodeResult {
  readonly task: TaskSettings['task'];
  readonly settings: TaskSettings;
  readonly seed: number;
  readonly fitness: number;
  readonly end: EpisodeEnd;
  readonly reason: string | null;
  /** Scored control steps taken. */
  readonly steps: number;
  /** Joint outputs that were NaN (treated as 0), summed over the episode. */
  readonly nanOutputs: number;
  /** Unscored seconds the lead-in controller drove (0 without a lead-in). */
  readonly leadInSeconds: number;
  /** The sternum's position when the scored phase began (after the preparation, perturbation, lead-in). */
  readonly start: Readonly<Vec3Out>;
  /** The task's fitness components. */
  readonly components: Record<string, number>;
  readonly summary: EpisodeSummary;
  readonly trace: EpisodeTrace | null;
}

export type EpisodePhase = 'preparation' | 'perturbation' | 'lead-in' | 'scored' | 'done';

/** Vital parts (the thesis): abdomen, sternum, head, hip, neck, every trochanter, femur, patella. */
export function isVitalBodyName(name: string): boolean {
  return /^(Abdomin|Sternum|Eye|Hip|Neck)$|^(Trochanter|Femur|Patella)[LR][1-4]$/.test(name);
}
