/**
 * How long a driven run stands before the first ↑, drawn from the run's seed: without it every
 * seed of an experiment with no other random draw would be one and the same run. A person waits a
 * moment too, and the walker takes over at a different phase of the clock and of the stander's sway.
 */
import { Rng, mixSeed } from '../core/rng/rng';

/** Distinguishes this draw from the episode's other seeded draws. */
const STANDING_START_STREAM = 0x57a2d;

export const STANDING_START_SECONDS = Object.freeze({ min: 0.5, max: 2 });

/** Seconds of standing before walking for `seed` (uniform in STANDING_START_SECONDS). */
export function standingStartSeconds(seed: number): number {
  return new Rng(mixSeed(seed, STANDING_START_STREAM)).uniform(STANDING_START_SECONDS.min, STANDING_START_SECONDS.max);
}
