/**
 * The one evaluation code path: genome → substrate network → episode(s) → fitness. It runs as a
 * worker job handler (Web Worker, Node worker thread) and in-process (SerialEvaluator) alike, and
 * is a pure function of (genome, run settings, generation): every episode's seed derives from
 * (run seed, generation, genome id, trial), never from which worker ran it (and so does a
 * lead-in's length, drawn by the episode from that seed).
 */
import { decoderFor, type NetworkDecoder } from '../core/hyperneat/network-decoder';
import { decodedController } from '../controllers/genome-controller';
import { connectionCount } from '../core/network/network-data';
import type { GenomeData } from '../core/neat/genome-types';
import { Episode, runEpisode, type EpisodeEnd, type EpisodeSummary } from '../sim/episode';
import { resolveSpiderOptions } from '../sim/physics/options';
import { createTask } from '../sim/tasks/registry';
import { episodeSetup, prepareEpisodes, type PreparedEpisodes } from './episode-setup';
import { EpisodeStreamer } from './evaluation-stream';
import type { JobStream } from './job-handler';
import { parseRunSettings, type RunSettings } from './run-settings';

export interface GenomeJob {
  /** The genome's id (results are keyed by it). */
  id: number;
  generation: number;
  genome: GenomeData;
}

export interface TrialOutcome {
  seed: number;
  fitness: number;
  end: EpisodeEnd;
  reason: string | null;
  summary: EpisodeSummary;
  /** Unscored seconds another controller drove first (0 without a lead-in). */
  leadInSeconds: number;
}

export interface GenomeEvaluation {
  fitness: number;
  connections: number;
  trials: TrialOutcome[];
  /**
   * Novelty-search runs only: every trial's behaviour vector, one after another (transferred, not
   * copied, from a worker). Absent when the run searches on the objective.
   */
  behaviour?: Float64Array;
}

/** What one worker derives once from the run settings and reuses for every job. */
export interface PreparedEvaluation {
  settings: RunSettings;
  /** The run's method: the fixed substrate or ES-HyperNEAT. */
  decoder: NetworkDecoder;
  /** The episodes' control step (SUPG patterns are tabled at it). */
  controlDt: number;
  /** The episodes' settings, with the lead-in made once (a genome file's network decoded here). */
  episodes: PreparedEpisodes;
  /** The task's worst fitness, which a trial with a non-finite fitness counts as. */
  worstFitness: number;
}

export function prepareEvaluation(settings: RunSettings): PreparedEvaluation {
  return {
    settings,
    decoder: decoderFor(settings.substrate, settings),
    controlDt: resolveSpiderOptions(settings.spider).controlDt,
    episodes: prepareEpisodes(settings),
    worstFitness: createTask(settings.task).worstFitness,
  };
}

/** With `streamer`, every episode sends live frames (the page's population view); the result is the same. */
export function evaluateGenomeWith(
  prep: PreparedEvaluation,
  job: GenomeJob,
  streamer: EpisodeStreamer | null = null,
): GenomeEvaluation {
  const { settings, decoder } = prep;
  // With SUPGs (settings.supg) the controller carries the painted patterns (docs/supg.md).
  const decoded = decodedController(decoder, job.genome, settings, settings.controller, prep.controlDt);
  const network = decoded.network;
  const controller = decoded.create();
  const trials: TrialOutcome[] = [];
  const recordBehaviour = settings.novelty?.behaviour ?? null;
  const behaviours: Float64Array[] = [];
  for (let trial = 0; trial < settings.evaluation.trials; trial++) {
    const { task, seed, options } = episodeSetup(prep.episodes, { job, trial });
    const opts = recordBehaviour ? { ...options, behaviour: recordBehaviour } : options;
    const r = streamer
      ? streamer.run(new Episode(controller, task, seed, opts), trial)
      : runEpisode(controller, task, seed, opts);
    if (r.behaviour) behaviours.push(r.behaviour);
    trials.push({
      seed,
      fitness: r.fitness,
      end: r.end,
      reason: r.reason,
      summary: r.summary,
      leadInSeconds: r.leadInSeconds,
    });
  }
  return {
    fitness: aggregateFitness(
      trials.map((t) => t.fitness),
      settings.evaluation.aggregate,
      prep.worstFitness,
    ),
    connections: connectionCount(network),
    trials,
    ...(recordBehaviour ? { behaviour: concatenate(behaviours) } : {}),
  };
}

function concatenate(parts: readonly Float64Array[]): Float64Array {
  const out = new Float64Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

/** A genome's fitness from its trials' (a non-finite one counts as the task's worst). */
export function aggregateFitness(
  fitnesses: readonly number[],
  aggregate: RunSettings['evaluation']['aggregate'],
  worst: number,
): number {
  const values = fitnesses.map((f) => (Number.isFinite(f) ? f : worst));
  if (aggregate === 'min') return Math.min(...values);
  return values.reduce((a, b) => a + b, 0) / values.length;
}

// ---- the worker job handler (see workers/registry.ts) ----

const prepared = new WeakMap<object, PreparedEvaluation>();

function preparedFor(context: unknown): PreparedEvaluation {
  const key = context as object;
  let prep = prepared.get(key);
  if (!prep) {
    prep = prepareEvaluation(parseRunSettings(context));
    prepared.set(key, prep);
  }
  return prep;
}

export function setup(context: unknown): void {
  preparedFor(context);
}

export function handle(context: unknown, job: GenomeJob, stream?: JobStream): GenomeEvaluation {
  return evaluateGenomeWith(preparedFor(context), job, stream ? new EpisodeStreamer(stream) : null);
}

/** The behaviour vector moves to the pool instead of being copied (it owns its buffer). */
export function transferables(result: GenomeEvaluation): ArrayBuffer[] {
  return result.behaviour ? [result.behaviour.buffer as ArrayBuffer] : [];
}
