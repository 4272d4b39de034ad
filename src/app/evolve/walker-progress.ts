/**
 * The evolve view's read-out of a run until a walker, as plain text lines (no DOM, so it is tested
 * in Node): the bar, the latest champion's 15-s and 60-s distances beside it, the stage, the time
 * so far and a rough estimate of what is left.
 */
import type { GenerationRecord } from '../../evolution/evolution-run';
import type { StageState } from '../../evolution/stages';
import { WALKER_BAR } from '../../evolution/walker-bar';
import type { WalkerCheck } from '../../evolution/walker-goal';

/**
 * Generations the bundled walker's lineage needed to pass the bar: walk-r8's champion of
 * generation 64, stages 1–3 chained by hand (training/README.md). The estimate's yardstick.
 */
export const REFERENCE_GENERATIONS = 65;

export interface WalkerProgressInput {
  /** The latest champion judged, or null before the first. */
  check: WalkerCheck | null;
  /** The first that passed, or null. */
  walker: WalkerCheck | null;
  /** Generations evaluated, and the cap. */
  generations: number;
  cap: number;
  /** Wall seconds the run has been running (pauses left out). */
  elapsedSeconds: number;
  /** Wall seconds of the latest generations (evaluation and check), most recent last. */
  recentGenerationSeconds: readonly number[];
  /** 'stage 2/3 walk-60' for a staged run, or null. */
  stage: string | null;
}

export interface WalkerProgress {
  passed: boolean;
  lines: string[];
}

const f2 = (x: number | null): string => (x === null ? '–' : x.toFixed(2));
const ok = (b: boolean): string => (b ? '✓' : '✗');

export function formatMinutes(seconds: number): string {
  const s = Math.max(0, Math.round(seconds));
  const m = Math.floor(s / 60);
  return m >= 60 ? `${Math.floor(m / 60)} h ${m % 60} min` : m > 0 ? `${m} min ${s % 60} s` : `${s} s`;
}

/**
 * 'stage 1/2 walk-30' for a staged run (null otherwise), with how often its search started over
 * by the stage's restart rule, so that a watcher knows why the champions got worse.
 */
export function stageLabel(stages: StageState | undefined, history: readonly GenerationRecord[]): string | null {
  if (!stages) return null;
  const label = `stage ${stages.index + 1}/${stages.plan.length} ${stages.plan[stages.index]!.name}`;
  const restarts = history.filter((r) => r.stage?.restarted);
  if (restarts.length === 0) return label;
  const last = restarts[restarts.length - 1]!;
  const times = restarts.length === 1 ? 'once' : `${restarts.length} times`;
  return `${label} (search started over ${times}, last after generation ${last.generation}: ${last.stage!.restarted})`;
}

export function walkerProgress(p: WalkerProgressInput): WalkerProgress {
  const bar = WALKER_BAR;
  const lines = [
    `Goal, the walk bar (a 60-s replay): ≥ ${bar.distance15} units by 15 s, ≥ ${bar.ratio}× that at 60 s, no vital contact, sideways ≤ ⅕ of the distance.`,
  ];
  const shown = p.walker ?? p.check;
  if (shown) {
    const r = shown.result;
    const d15ok = r.distance_15s !== null && r.distance_15s >= bar.distance15;
    const d60 =
      r.distance_60s === null
        ? '60 s: not replayed (already short)'
        : `60 s: ${f2(r.distance_60s)} ${ok(r.distance_15s !== null && r.distance_60s >= bar.ratio * r.distance_15s)}`;
    lines.push(
      `Champion of generation ${shown.generation}: 15 s: ${f2(r.distance_15s)} ${ok(d15ok)} · ${d60} · sideways ${f2(r.sideways)}` +
        `${r.vital_contact_s > 0 ? ' · touched down' : ''}`,
    );
  } else lines.push('Champion: none judged yet (after the first generation).');
  const where = p.stage ? `${p.stage} · ` : '';
  if (p.walker) {
    lines.push(
      `A walker! Generation ${p.walker.generation}'s champion passes the bar, after ${p.generations} generations and ${formatMinutes(p.elapsedSeconds)}.`,
    );
    return { passed: true, lines };
  }
  const recent = p.recentGenerationSeconds.slice(-5);
  const perGeneration = recent.length > 0 ? recent.reduce((a, b) => a + b, 0) / recent.length : null;
  let estimate = 'estimate after the first generation';
  if (perGeneration !== null) {
    const toCap = Math.max(0, p.cap - p.generations) * perGeneration;
    const toReference = Math.max(0, REFERENCE_GENERATIONS - p.generations);
    estimate =
      toReference > 0 && REFERENCE_GENERATIONS < p.cap
        ? `rough estimate ${formatMinutes(toReference * perGeneration)} more, if it needs the bundled walker's ${REFERENCE_GENERATIONS} generations at ${perGeneration.toFixed(0)} s each (later stages cost more)`
        : `the cap of ${p.cap} generations is about ${formatMinutes(toCap)} away`;
  }
  lines.push(
    `${where}generation ${p.generations} of at most ${p.cap} · ${formatMinutes(p.elapsedSeconds)} so far · ${estimate}`,
  );
  return { passed: false, lines };
}
