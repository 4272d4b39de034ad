/**
 * Response times of switches, measured on a per-step speed trace the way the thesis did: the time
 * from a switch until the speed crosses a threshold (walk→stand: falls below it; stand→walk: rises
 * above it). A switch whose phase ends before the threshold is reached is a miss, reported as
 * such (null), never dropped from the count.
 *
 * `holdSteps` > 0 asks for more: the condition must then hold for that many consecutive steps
 * (all inside the phase), so a walker's gait that dips below the threshold for a moment at the
 * switch does not count as having stopped. 0 is the thesis's first crossing.
 *
 * Step convention: speed[i] is the speed after step i; a switch at step s takes effect at step s,
 * so reaching the threshold at step i is a response time of (i + 1 − s)·dt.
 */
import { sortedMedian } from '../core/math/median';

export type Crossing = 'below' | 'above';

export interface SwitchWindow {
  /** First step driven by the incoming controller. */
  readonly step: number;
  /** End of its phase (exclusive): the next switch or the end of the run. */
  readonly end: number;
}

/** Seconds from the switch to the threshold, or null if its phase ended first. */
export function responseTime(
  speed: Float64Array,
  window: SwitchWindow,
  crossing: Crossing,
  threshold: number,
  holdSteps: number,
  dt: number,
): number | null {
  const need = Math.max(1, holdSteps);
  let run = 0;
  for (let i = window.step; i < window.end; i++) {
    const v = speed[i]!;
    const ok = crossing === 'below' ? v < threshold : v > threshold;
    run = ok ? run + 1 : 0;
    if (run === need) return (i + 2 - need - window.step) * dt;
  }
  return null;
}

export interface ResponseSummary {
  /** Mean over the switches that reached the threshold; null if none did. */
  readonly mean: number | null;
  readonly median: number | null;
  readonly max: number | null;
  /** Switches that reached the threshold, and those whose phase ended first. */
  readonly reached: number;
  readonly missed: number;
  /** One per switch, in order: seconds, or null for a miss. */
  readonly times: readonly (number | null)[];
}

export function summarizeResponses(times: readonly (number | null)[]): ResponseSummary {
  const hit = times.filter((t): t is number => t !== null).sort((a, b) => a - b);
  const n = hit.length;
  return {
    mean: n === 0 ? null : hit.reduce((s, t) => s + t, 0) / n,
    median: sortedMedian(hit),
    max: n === 0 ? null : hit[n - 1]!,
    reached: n,
    missed: times.length - n,
    times: [...times],
  };
}
