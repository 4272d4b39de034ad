/**
 * The walk bar, the bundled walker's: `cli replay FILE --seconds 60` of a genome file goes at least
 * 7 units along +z by 15 s, at 60 s at least 3× its 15-s distance, with no vital part touching the
 * ground and sideways |x| never more than a fifth of the 60-s distance. One DOM-free place for it:
 * `cli train --until walker`, `bench:walker` and the page all judge by these functions.
 *
 * The check is a replay of its own (the genome file's task, sensors and seed, no lead-in, the
 * task's stopping rules ignored), so it draws nothing from a run's random stream and cannot change
 * the run. It stops as soon as the verdict is sure: a vital contact, or short of the bar at 15 s.
 */
import type { GenomeFile } from '../core/genome-io/genome-file';
import type { EpisodeSummary } from '../sim/episode';
import { replayGenome, type ReplayInput } from './replay';

export interface WalkerBar {
  /** Units along +z by 15 s (at least). */
  distance15: number;
  /** The distance at `seconds` is at least this many times the 15-s distance. */
  ratio: number;
  /** Sideways |x| at most this fraction of the distance at `seconds`. */
  sidewaysFraction: number;
  /** Replayed seconds (at least 15). */
  seconds: number;
}

export const WALKER_BAR: Readonly<WalkerBar> = { distance15: 7, ratio: 3, sidewaysFraction: 1 / 5, seconds: 60 };

export interface WalkerBarResult {
  passed: boolean;
  /** Distance along +z at 15 s (null: the replay ended before, which fails). */
  distance_15s: number | null;
  /** Distance along +z at the bar's `seconds` (null: the replay stopped early, already failed). */
  distance_60s: number | null;
  /** Largest sideways |x| over the replayed time. */
  sideways: number;
  vital_contact_s: number;
  /** Scored seconds replayed. */
  replayed_s: number;
  /** What fails, in words (empty when passed). */
  failures: string[];
}

/** What the verdict reads of a replay (an EpisodeSummary, as `cli replay --json` prints it). */
export type BarSummary = Pick<
  EpisodeSummary,
  'seconds' | 'distance_z' | 'distance_z_at_15s' | 'max_abs_x' | 'vital_contact_s'
>;

const f2 = (x: number): string => x.toFixed(2);

/** The verdict on a replay's summary (a replay of `bar.seconds`, or one stopped early). */
export function judgeWalker(s: BarSummary, bar: WalkerBar = WALKER_BAR): WalkerBarResult {
  const failures: string[] = [];
  const d15 = s.distance_z_at_15s;
  const complete = s.seconds >= bar.seconds - 1e-9;
  const d60 = complete ? s.distance_z : null;
  const vital = s.vital_contact_s > 0;
  // A replay that touched down was stopped there; that is its failure, not where it stopped.
  if (d15 === null && !vital) failures.push(`the replay ended at ${f2(s.seconds)} s, before 15 s`);
  else if (d15 !== null && d15 < bar.distance15) failures.push(`${f2(d15)} units at 15 s (bar ${bar.distance15})`);
  if (vital) failures.push(`vital contact for ${f2(s.vital_contact_s)} s`);
  if (d60 !== null && d15 !== null) {
    if (d60 < bar.ratio * d15)
      failures.push(`${f2(d60)} units at ${bar.seconds} s, under ${bar.ratio}× the 15-s ${f2(d15)}`);
    if (s.max_abs_x > bar.sidewaysFraction * d60)
      failures.push(`${f2(s.max_abs_x)} sideways, over ${f2(bar.sidewaysFraction)}× the ${f2(d60)} forward`);
  } else if (failures.length === 0) failures.push(`replayed ${f2(s.seconds)} s of ${bar.seconds}`);
  return {
    passed: failures.length === 0,
    distance_15s: d15,
    distance_60s: d60,
    sideways: s.max_abs_x,
    vital_contact_s: s.vital_contact_s,
    replayed_s: s.seconds,
    failures,
  };
}

/** The replay `cli replay FILE` runs for a genome file: its task, sensors and seed. */
export function replayInputOf(file: GenomeFile): ReplayInput {
  return {
    genome: file.genome,
    substrate: file.substrate,
    controller: file.controller,
    ...(file.sensors !== undefined ? { sensors: file.sensors } : {}),
    ...(file.method !== undefined ? { method: file.method, esHyperneat: file.esHyperneat ?? {} } : {}),
    ...(file.supg !== undefined ? { supg: file.supg } : {}),
    task: file.task ?? 'walk',
    seed: file.seed ?? 0,
  };
}

/** Replays a genome file against the bar, stopping as soon as it fails for sure. */
export function checkWalkerBar(file: GenomeFile, bar: WalkerBar = WALKER_BAR): WalkerBarResult {
  if (!(bar.seconds >= 15)) throw new Error(`walker bar: seconds must be at least 15, got ${bar.seconds}`);
  let nextCheck = 1;
  const r = replayGenome(replayInputOf(file), bar.seconds, {
    // Looked at once per scored second (a summary is made each time): vital contact fails at once,
    // and a walker short of the distance at 15 s cannot pass whatever it does next.
    earlyStop: (episode) => {
      if (episode.scoredTime < nextCheck - 1e-9) return null;
      nextCheck = Math.floor(episode.scoredTime + 1e-9) + 1;
      const s = episode.result().summary;
      if (s.vital_contact_s > 0) return 'vital contact';
      if (s.distance_z_at_15s !== null && s.distance_z_at_15s < bar.distance15) return 'short of the bar at 15 s';
      return null;
    },
  });
  return judgeWalker(r.summary, bar);
}
