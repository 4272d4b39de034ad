/**
 * The lead-in: unscored seconds in which another controller drives the spider before the scored
 * phase, so that a candidate is judged from the states that controller leaves behind (a stander
 * after a walk, a walker after a stand). Its length is fixed or drawn from the episode's seed on
 * a stream of its own, so adding a lead-in leaves every other seeded draw (the start-pose
 * perturbation) as it was.
 */
import type { Controller } from '../../core/controller';
import { Rng, mixSeed } from '../../core/rng/rng';
import type { JointRanges } from '../actuators';
import type { SensorSettings } from '../sensors';

export interface LeadInOptions {
  /**
   * The controller that drives first (reset when the lead-in begins), or a factory over the
   * episode's spider for controllers that need its joint ranges (the rest pose, the sine gait).
   */
  controller: Controller | ((joints: JointRanges) => Controller);
  /** Unscored seconds, or a range [min, max] drawn uniformly from the episode's seed. */
  seconds: number | { min: number; max: number };
  /** The lead-in controller's sensor settings over the defaults (a genome evolved with other
   *  sensors); absent: the episode's own. */
  sensors?: Partial<SensorSettings>;
}

/** Distinguishes the lead-in's draw from the episode's other seeded draws. */
const LEAD_IN_STREAM = 0x1ead1;

/** Every problem with lead-in seconds, each naming its field (empty when valid). */
export function leadInSecondsProblems(seconds: LeadInOptions['seconds']): string[] {
  const ok = (v: number) => Number.isFinite(v) && v >= 0;
  if (typeof seconds === 'number') return ok(seconds) ? [] : [`leadIn.seconds: must be a finite number ≥ 0, got ${seconds}`];
  const problems: string[] = [];
  if (!ok(seconds.min)) problems.push(`leadIn.seconds.min: must be a finite number ≥ 0, got ${seconds.min}`);
  if (!ok(seconds.max)) problems.push(`leadIn.seconds.max: must be a finite number ≥ 0, got ${seconds.max}`);
  if (problems.length === 0 && seconds.min > seconds.max) problems.push(`leadIn.seconds: min ${seconds.min} is above max ${seconds.max}`);
  return problems;
}

/** Control steps of the lead-in for this episode seed (a pure function of its arguments). */
export function leadInSteps(seconds: LeadInOptions['seconds'], seed: number, dt: number): number {
  const problems = leadInSecondsProblems(seconds);
  if (problems.length > 0) throw new Error(problems.join('; '));
  const s = typeof seconds === 'number' ? seconds : seconds.min === seconds.max ? seconds.min : new Rng(mixSeed(seed, LEAD_IN_STREAM)).uniform(seconds.min, seconds.max);
  return Math.round(s / dt);
}

export function leadInController(options: LeadInOptions, joints: JointRanges): Controller {
  const c = options.controller;
  return typeof c === 'function' ? c(joints) : c;
}
