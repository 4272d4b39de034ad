/**
 * An evolution run in the browser, without the DOM: EvolutionRun over a pool of Web Workers
 * (createBrowserWorkerPool, hardwareConcurrency − 1 workers, at least 1), driven one generation at
 * a time, with events for the UI and a checkpoint after every generation for autosave.
 *
 * Pause aborts the generation under way at once (the workers stop, the CPU is free) but keeps every
 * evaluation that had finished; resume evaluates only the rest (ResumableEvaluator). Evaluations
 * are pure functions of (genome, settings, generation, genome id), so a paused run resumes exactly
 * as if it had never paused — at the cost of the evaluations that were running, not a generation.
 *
 * Watching the population (watchPopulation): the pool streams live frames of some evaluations
 * (every job with ≤ 8 workers, else every k-th of the batch, so that at most ~8 run at once; chosen
 * by the job's place in its batch, never by timing). Streaming only reads the episodes: the run
 * and its champion file are the same with it on or off.
 *
 * The champion file is made as `cli train` makes it (same EvolutionRun, same seeds, same
 * provenance), so the same settings give the same bytes in the browser and on the command line.
 */
import type { Checkpoint } from '../../evolution/checkpoint';
import { makeCheckpoint, restoreCheckpoint } from '../../evolution/checkpoint';
import { championFileText } from '../../evolution/champion-file';
import { createBrowserWorkerPool, defaultBrowserPoolSize } from '../../evolution/browser-worker-endpoint';
import type { GenomeEvaluation, GenomeJob } from '../../evolution/evaluate-genome';
import { DEFAULT_STREAM_REQUEST, type PoseFrame } from '../../evolution/evaluation-stream';
import { WorkerPool, type PoolWatcher } from '../../evolution/worker-pool';
import {
  EvolutionRun,
  type Champion,
  type GenerationRecord,
  type GenomeEvaluator,
} from '../../evolution/evolution-run';
import type { GenomeData } from '../../core/neat/genome-types';
import type { PopulationState } from '../../core/neat/population-state';
import type { RunSettings } from '../../evolution/run-settings';
import { ResumableEvaluator } from '../../evolution/resumable-evaluator';
import { StageEvaluator } from '../../evolution/stage-evaluator';
import type { StagePlan } from '../../evolution/stages';
import type { WalkerBarResult } from '../../evolution/walker-bar';
import type { WalkerBarJob } from '../../evolution/walker-bar-job';
import { WalkerGoal, poolBarChecker, type BarChecker, type WalkerCheck } from '../../evolution/walker-goal';

/** The provenance `cli train` writes into its champion files (src/cli/train-reporters.ts). */
export const TRAIN_CHAMPION_SOURCE = 'spider-evolution train';

export type SessionState = 'idle' | 'running' | 'paused' | 'done' | 'error';

export interface SessionEvents {
  state: { state: SessionState; error?: string };
  'generation-start': {
    generation: number;
    genomes: readonly GenomeData[];
    target: number;
    /** Each genome's species id (genome id → species id), for the population view's labels. */
    species: ReadonlyMap<number, number>;
  };
  progress: { generation: number; done: number; total: number };
  'generation-end': GenerationEnd;
  /** A champion judged against the walk bar (runs until a walker): after each generation, and a restored run's champion. */
  'walker-check': { check: WalkerCheck; passed: boolean };
  error: { message: string; error: unknown };
}

export interface GenerationEnd {
  record: GenerationRecord;
  history: readonly GenerationRecord[];
  /** The best genome of this generation (record.bestGenomeId) and its fitness. */
  generationChampion: { genome: GenomeData; fitness: number } | null;
  /** The best genome of the run so far. */
  champion: Champion | null;
  /** The run's champion as a genome file: what `cli train` writes for the same settings. */
  championText: string | null;
  /** The run between generations (plain JSON data): autosave it, restore() it. */
  checkpoint: Checkpoint;
  /** The generation to evaluate next, and the last one to evaluate. */
  generation: number;
  target: number;
}

export interface EvolutionSessionOptions {
  /** Makes the evaluator of a run (default: a browser worker pool over the 'genome' handler). */
  createEvaluator?: (settings: RunSettings, workers: number) => GenomeEvaluator;
  /** Workers for the default pool (default: hardwareConcurrency − 1, at least 1). */
  workers?: number;
  /** Per-evaluation time limit of the default pool, ms (default: the pool's). */
  timeLimitMs?: number;
  /** Judges champions against the walk bar (default: one Web Worker hosting 'walker-bar'). */
  createBarChecker?: () => { check: BarChecker; close(): Promise<void> };
}

/** How a run goes: a staged recipe's stages, and whether it stops at the first walker. */
export interface RunOptions {
  stages?: StagePlan | null;
  /** Judge every generation's champion against the walk bar and stop at the first that passes. */
  untilWalker?: boolean;
}

type Listener<K extends keyof SessionEvents> = (event: SessionEvents[K]) => void;

/** A live frame of genome `id`'s evaluation (see watchPopulation). */
export type PopulationListener = (id: number, frame: PoseFrame) => void;

/** At most this many evaluations stream at once (with more workers, every k-th job streams). */
export const MAX_STREAMS = 8;

/** Whether the job at `index` of its batch streams, with `workers` workers: by its place alone, never by timing. */
export function streamsJob(index: number, workers: number): boolean {
  return index % Math.ceil(workers / MAX_STREAMS) === 0;
}

/** Genome id → species id, from a population's species records. */
function speciesOf(species: readonly { id: number; members: readonly number[] }[]): Map<number, number> {
  const out = new Map<number, number>();
  for (const sp of species) for (const id of sp.members) out.set(id, sp.id);
  return out;
}

export class EvolutionSession {
  private run: EvolutionRun | null = null;
  private evaluator: ResumableEvaluator | null = null;
  private goal: WalkerGoal | null = null;
  private barChecker: { check: BarChecker; close(): Promise<void> } | null = null;
  private target = 0;
  private current: SessionState = 'idle';
  private abort: AbortController | null = null;
  private loop: Promise<void> | null = null;
  private readonly listeners = new Map<keyof SessionEvents, Set<(e: never) => void>>();
  private readonly workers: number;
  /** The pool evaluating now (a staged run makes one per stage), if it is a WorkerPool. */
  private pool: WorkerPool<GenomeJob, GenomeEvaluation> | null = null;
  private watcher: PoolWatcher<GenomeJob> | null = null;
  /** The species of the generation about to be evaluated, taken from the last generation's checkpoint. */
  private nextSpecies: { generation: number; byId: Map<number, number> } | null = null;

  constructor(private readonly opts: EvolutionSessionOptions = {}) {
    this.workers = Math.max(1, Math.floor(opts.workers ?? defaultBrowserPoolSize()));
  }

  get state(): SessionState {
    return this.current;
  }

  /** The generation to evaluate next (0 before the first), or null without a run. */
  get generation(): number | null {
    return this.run?.generation ?? null;
  }

  get settings(): RunSettings | null {
    return this.run?.settings ?? null;
  }

  get history(): readonly GenerationRecord[] {
    return this.run?.history ?? [];
  }

  /** The first champion that passed the walk bar (a run until a walker), or null. */
  get walker(): WalkerCheck | null {
    return this.goal?.walker ?? null;
  }

  /**
   * Streams live frames of the evaluations (see the class comment) to `listener` from the next job
   * on, for this and later runs of the session; null stops streaming (the workers send nothing).
   */
  watchPopulation(listener: PopulationListener | null): void {
    this.watcher = listener
      ? {
          select: (_job, index) => streamsJob(index, this.workers),
          request: DEFAULT_STREAM_REQUEST,
          onFrame: (id, frame) => listener(id, frame as PoseFrame),
        }
      : null;
    this.pool?.watch(this.watcher);
  }

  /** Subscribes to an event; returns the unsubscribe function. */
  on<K extends keyof SessionEvents>(type: K, listener: Listener<K>): () => void {
    let set = this.listeners.get(type);
    if (!set) {
      set = new Set();
      this.listeners.set(type, set);
    }
    set.add(listener as (e: never) => void);
    return () => set.delete(listener as (e: never) => void);
  }

  /**
   * Starts a new run (a running one is reset first) and evaluates up to `untilGeneration`
   * generations; with `stages` (a staged recipe's), the run moves through them by itself; with
   * `untilWalker`, it stops at the first generation whose champion passes the walk bar.
   */
  async start(settings: RunSettings, untilGeneration: number, opts: RunOptions = {}): Promise<void> {
    const run = EvolutionRun.create(settings); // validates before anything is torn down
    if (opts.stages) run.staged({ plan: opts.stages, index: 0, enteredAt: 0 });
    await this.reset();
    this.begin(run, untilGeneration, opts.untilWalker ?? false);
  }

  /**
   * Continues a checkpointed run (an autosave, a file) up to `untilGeneration` generations (its
   * stages are in the checkpoint). Until a walker, its champion so far is judged first.
   */
  async restore(
    checkpoint: Checkpoint | string,
    untilGeneration: number,
    opts: Pick<RunOptions, 'untilWalker'> = {},
  ): Promise<void> {
    const text = typeof checkpoint === 'string' ? checkpoint : JSON.stringify(checkpoint);
    const run = restoreCheckpoint(text, 'checkpoint'); // throws, naming the problem, before any change
    await this.reset();
    this.begin(run, untilGeneration, opts.untilWalker ?? false);
  }

  /** Stops the generation under way at once, keeping its finished evaluations. */
  async pause(): Promise<void> {
    if (this.current !== 'running') return;
    this.setState('paused');
    this.abort?.abort(new Error('paused'));
    await this.loop;
  }

  /** Goes on from where pause() stopped, evaluating only what had not finished. */
  resume(): void {
    if (this.current !== 'paused' || !this.run) return;
    this.setState('running');
    this.loop = this.generations();
  }

  /** Changes how many generations to evaluate in all (a done run can then be resumed). */
  extend(untilGeneration: number): void {
    this.target = untilGeneration;
    if (this.current === 'done' && this.run && this.run.generation < untilGeneration && !this.goal?.passed)
      this.setState('paused');
  }

  /** Drops the run and its workers. */
  async reset(): Promise<void> {
    this.abort?.abort(new Error('reset'));
    const loop = this.loop;
    const evaluator = this.evaluator;
    const barChecker = this.barChecker;
    this.loop = null;
    this.evaluator = null;
    this.run = null;
    this.goal = null;
    this.barChecker = null;
    this.pool = null;
    this.nextSpecies = null;
    await loop;
    await evaluator?.close();
    await barChecker?.close();
    if (this.current !== 'idle') this.setState('idle');
  }

  /** The checkpoint of the run between generations, or null without a run. */
  checkpoint(): Checkpoint | null {
    return this.run ? makeCheckpoint(this.run) : null;
  }

  /** The champion so far as a genome file (byte for byte what `cli train` writes), or null. */
  championFileText(): string | null {
    const champion = this.run?.champion();
    return this.run && champion
      ? championFileText(champion, this.run.settings, { source: TRAIN_CHAMPION_SOURCE })
      : null;
  }

  /** Resolves when the run stops (done, paused, reset or failed). */
  async settled(): Promise<void> {
    await this.loop;
  }

  private begin(run: EvolutionRun, untilGeneration: number, untilWalker: boolean): void {
    const make = this.opts.createEvaluator ?? ((s: RunSettings, n: number) => this.defaultPool(s, n));
    const create = (s: RunSettings, n: number): GenomeEvaluator => this.watched(make(s, n));
    this.run = run;
    this.target = untilGeneration;
    if (untilWalker) {
      const checker = (this.opts.createBarChecker ?? defaultBarChecker)();
      this.barChecker = checker;
      this.goal = new WalkerGoal(() => run, checker.check, TRAIN_CHAMPION_SOURCE);
    }
    // A staged run's pool is made again for each stage's settings (its workers get them as context).
    this.evaluator = new ResumableEvaluator(
      run.stage
        ? new StageEvaluator(
            () => run.settings,
            (s) => create(s, this.workers),
          )
        : create(run.settings, this.workers),
    );
    this.setState('running');
    this.loop = this.generations();
  }

  /** A worker pool gets the population watcher (any other evaluator cannot stream). */
  private watched(evaluator: GenomeEvaluator): GenomeEvaluator {
    if (evaluator instanceof WorkerPool) {
      this.pool = evaluator as WorkerPool<GenomeJob, GenomeEvaluation>;
      this.pool.watch(this.watcher);
    }
    return evaluator;
  }

  private defaultPool(settings: RunSettings, workers: number): GenomeEvaluator {
    return createBrowserWorkerPool<GenomeJob, GenomeEvaluation, RunSettings>({
      handler: 'genome',
      context: settings,
      size: workers,
      ...(this.opts.timeLimitMs !== undefined ? { timeLimitMs: this.opts.timeLimitMs } : {}),
    });
  }

  private async generations(): Promise<void> {
    const run = this.run!;
    const evaluator = this.evaluator!;
    const goal = this.goal;
    // A restored run's champion so far may already be the walker (judged once, before going on).
    if (goal && goal.last === null && run.champion()) {
      try {
        const check = await goal.judgeChampion(run);
        if (this.run !== run) return;
        if (check) this.emit('walker-check', { check, passed: check.result.passed });
      } catch (err) {
        return this.fail(err);
      }
    }
    while (this.current === 'running' && this.run === run && run.generation < this.target && !goal?.passed) {
      const abort = new AbortController();
      this.abort = abort;
      let genomes: readonly GenomeData[] = [];
      try {
        const record = await run.step(
          evaluator,
          [
            {
              onGenerationStart: (generation, g) => {
                genomes = g;
                const species =
                  this.nextSpecies?.generation === generation
                    ? this.nextSpecies.byId
                    : speciesOf(run.populationState.species);
                this.emit('generation-start', { generation, genomes: g, target: this.target, species });
              },
              onProgress: (done, total) => this.emit('progress', { generation: run.generation, done, total }),
            },
            ...(goal ? [goal] : []),
          ],
          abort.signal,
        );
        this.emitGenerationEnd(run, record, genomes);
        const check = goal?.last;
        if (check && check.generation === record.generation)
          this.emit('walker-check', { check, passed: check.result.passed });
      } catch (err) {
        if (abort.signal.aborted) return; // paused or reset: the generation is finished on resume
        return this.fail(err);
      } finally {
        if (this.abort === abort) this.abort = null;
      }
    }
    if (this.current === 'running' && this.run === run) this.setState('done');
  }

  private fail(err: unknown): void {
    const message = err instanceof Error ? err.message : String(err);
    this.setState('error', message);
    this.emit('error', { message, error: err });
  }

  private emitGenerationEnd(run: EvolutionRun, record: GenerationRecord, genomes: readonly GenomeData[]): void {
    const best = genomes.find((g) => g.id === record.bestGenomeId);
    const checkpoint = makeCheckpoint(run);
    // The checkpoint's population is run.populationState (typed unknown for the file's sake).
    const next = (checkpoint.population as PopulationState).species;
    this.nextSpecies = { generation: run.generation, byId: speciesOf(next) };
    this.emit('generation-end', {
      record,
      history: run.history,
      generationChampion: best ? { genome: best, fitness: record.best } : null,
      champion: run.champion(),
      championText: this.championFileText(),
      checkpoint,
      generation: run.generation,
      target: this.target,
    });
  }

  private setState(state: SessionState, error?: string): void {
    this.current = state;
    this.emit('state', error === undefined ? { state } : { state, error });
  }

  private emit<K extends keyof SessionEvents>(type: K, event: SessionEvents[K]): void {
    for (const listener of [...(this.listeners.get(type) ?? [])]) {
      try {
        (listener as Listener<K>)(event);
      } catch (err) {
        // A failing listener must not stop the run; report it once (not from the error event itself).
        if (type !== 'error')
          this.emit('error', {
            message: `a '${type}' listener threw: ${err instanceof Error ? err.message : String(err)}`,
            error: err,
          });
      }
    }
  }
}

/** One Web Worker judging champions against the walk bar (off the main thread: a 60-s replay). */
function defaultBarChecker(): { check: BarChecker; close(): Promise<void> } {
  return poolBarChecker(
    createBrowserWorkerPool<WalkerBarJob, WalkerBarResult, null>({ handler: 'walker-bar', context: null, size: 1 }),
  );
}
