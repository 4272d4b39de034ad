/**
 * Checkpoints: the whole state of a run between two generations (settings, population with its
 * RNG state, the log so far) as versioned JSON. Resuming from one continues exactly as the
 * uninterrupted run would have. Loading validates and names what is wrong.
 */
import { z } from 'zod';
import { decodingProblems } from '../core/genome-io/decode-check';
import { formatIssues } from '../core/validation/issues';
import { Population } from '../core/neat/population';
import { EvolutionRun, type GenerationRecord } from './evolution-run';
import { NoveltySearch } from './novelty-search';
import { parseRunSettings } from './run-settings';
import { parseStageState, type StageState } from './stages';

export const CHECKPOINT_FORMAT = 'spider-evolution/checkpoint';
export const CHECKPOINT_VERSION = 1;

export interface Checkpoint {
  format: typeof CHECKPOINT_FORMAT;
  version: typeof CHECKPOINT_VERSION;
  settings: unknown;
  population: unknown;
  history: GenerationRecord[];
  /** Staged runs only: the plan, the stage the run is in and where that stage began (stages.ts). */
  stages?: StageState;
  /** Novelty-search runs only: the archive and the objective champion (novelty-search.ts). */
  novelty?: unknown;
}

const envelopeSchema = z.strictObject({
  format: z.literal(CHECKPOINT_FORMAT),
  version: z.literal(CHECKPOINT_VERSION),
  settings: z.record(z.string(), z.unknown()),
  population: z.record(z.string(), z.unknown()),
  history: z.array(z.record(z.string(), z.unknown())),
  stages: z.record(z.string(), z.unknown()).optional(),
  novelty: z.record(z.string(), z.unknown()).optional(),
});

export function makeCheckpoint(run: EvolutionRun): Checkpoint {
  return {
    format: CHECKPOINT_FORMAT,
    version: CHECKPOINT_VERSION,
    settings: run.settings,
    population: run.populationState,
    history: [...run.history],
    ...(run.stage ? { stages: { plan: run.stage.plan, index: run.stage.index, enteredAt: run.stage.enteredAt } } : {}),
    ...(run.noveltyState ? { novelty: run.noveltyState } : {}),
  };
}

/** Parses a checkpoint file's text into a run ready to go on; throws naming what is wrong. */
export function restoreCheckpoint(text: string, file = 'checkpoint'): EvolutionRun {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (e) {
    throw new Error(`${file}: not valid JSON (${(e as Error).message}); is the file truncated?`);
  }
  const env = envelopeSchema.safeParse(json);
  if (!env.success) {
    const problems = formatIssues(env.error, '', { root: '(file)' });
    throw new Error(`${file}: not a ${CHECKPOINT_FORMAT} v${CHECKPOINT_VERSION} file:\n  ${problems.join('\n  ')}`);
  }
  const settings = parseRunSettings(env.data.settings);
  let population: Population;
  try {
    population = Population.fromJSON(env.data.population);
  } catch (e) {
    throw new Error(`${file}: population: ${(e as Error).message}`);
  }
  if (JSON.stringify(population.settings) !== JSON.stringify(settings.neat)) {
    throw new Error(`${file}: the population's NEAT settings differ from the run settings`);
  }
  if (population.evaluated) throw new Error(`${file}: saved mid-generation (the generation was scored but not bred)`);
  // Every genome must decode to finite weights, as a genome file's must.
  const undecodable = population.genomes.flatMap((g, i) =>
    // decoded as the run decodes (a SUPG run's CPPNs have the time input)
    decodingProblems(g, settings.substrate, `population.genomes[${i}]`, settings),
  );
  if (undecodable.length > 0) throw new Error(`${file}:\n  ${undecodable.join('\n  ')}`);
  if (env.data.history.length !== population.generation) {
    throw new Error(
      `${file}: history has ${env.data.history.length} generations, the population is at generation ${population.generation}`,
    );
  }
  let novelty: NoveltySearch | null = null;
  if (settings.search) {
    if (!env.data.novelty) throw new Error(`${file}: a '${settings.search}' run without its novelty state`);
    try {
      novelty = NoveltySearch.fromJSON(env.data.novelty, settings);
    } catch (e) {
      throw new Error(`${file}: ${(e as Error).message}`);
    }
  } else if (env.data.novelty) throw new Error(`${file}: novelty state in a run that searches on the objective`);
  const run = EvolutionRun.restore(settings, population, env.data.history as unknown as GenerationRecord[], novelty);
  return env.data.stages ? restoreStages(run, env.data.stages, file) : run;
}

/** A staged run's checkpoint: the plan and stage, consistent with the log's stage marks. */
function restoreStages(run: EvolutionRun, input: unknown, file: string): EvolutionRun {
  try {
    const state = parseStageState(input, run.generation);
    const stray = run.history.findIndex((r, g) => g >= state.enteredAt && r.stage?.index !== state.index);
    if (stray >= 0)
      throw new Error(
        `history[${stray}] is not marked as stage ${state.index}, where the run has been since ${state.enteredAt}`,
      );
    return run.staged(state);
  } catch (e) {
    throw new Error(`${file}: ${(e as Error).message}`);
  }
}
