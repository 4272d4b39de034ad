/**
 * The evolution loop over a batch evaluator. It only sees `BatchEvaluator.evaluate(jobs)`;
 * progress, logs, autosave and checkpoints are reporters it calls. It does no I/O, reads no clock
 * and draws every random number from the population's seeded generator, so a run is a pure
 * function of its settings — whatever evaluator (serial, 1 or N workers) ran its genomes.
 */
import { Rng } from '../core/rng/rng';
import type { GenomeData } from '../core/neat/genome-types';
import { Population, type PopulationStats } from '../core/neat/population';
import { createTask } from '../sim/tasks/registry';
import type { BatchEvaluator, Outcome } from './batch-evaluator';
import type { GenomeEvaluation, GenomeJob } from './evaluate-genome';
import { NoveltySearch, type NoveltyRecord } from './novelty-search';
import { cppnGenomeInit, parseRunSettings, type RunSettings } from './run-settings';
import {
  applyStageOverrides,
  checkStagesApply,
  restartDue,
  stageEnds,
  stageOverrides,
  type StageOverrides,
  type StageState,
} from './stages';

export type GenomeEvaluator = BatchEvaluator<GenomeJob, GenomeEvaluation>;

/** One generation's outcome: the run log's line. */
export interface GenerationRecord {
  generation: number;
  best: number;
  mean: number;
  median: number;
  bestGenomeId: number;
  speciesCount: number;
  compatThreshold: number;
  /** [species id, size] per species, in the population's order. */
  species: [number, number][];
  /** Episodes simulated this generation. */
  episodes: number;
  /** Genomes whose evaluation failed, with why (they got the task's worst fitness). */
  failures: { id: number; reason: string }[];
  /** The best genome's replay figures (first trial). */
  bestSummary: GenomeEvaluation['trials'][number]['summary'] | null;
  /** Staged runs only: the stage this generation was evaluated in, and why the run moved on after it. */
  stage?: { index: number; name: string; ended?: string; restarted?: string };
  /**
   * Novelty-search runs only: the archive and sparseness figures. best, mean, median and
   * bestGenomeId above stay the task's fitness; selection saw the search scores.
   */
  novelty?: NoveltyRecord;
}

export interface Champion {
  genome: GenomeData;
  fitness: number;
  generation: number;
}

export interface EvolutionReporter {
  onGenerationStart?(generation: number, genomes: readonly GenomeData[]): void;
  onProgress?(done: number, total: number): void;
  /** After the generation was scored and the next one bred; `run` is ready to checkpoint. */
  onGenerationEnd?(record: GenerationRecord, run: EvolutionRun): void | Promise<void>;
}

export type { StageOverrides } from './stages';

export class EvolutionRun {
  /** A staged run's plan and where it is in it (stages.ts); null for a run of one stage. */
  private staging: StageState | null = null;

  private constructor(
    /** The settings the next generation is evaluated under (a staged run changes them as it moves on). */
    private current: RunSettings,
    private readonly population: Population,
    private readonly records: GenerationRecord[],
    /** The novelty archive and the objective champion; null when the run searches on the objective. */
    private readonly novelty: NoveltySearch | null,
  ) {}

  static create(settings: RunSettings): EvolutionRun {
    const s = parseRunSettings(settings);
    const population = Population.create(s.neat, cppnGenomeInit(s.substrate, s), new Rng(s.seed));
    return new EvolutionRun(s, population, [], NoveltySearch.create(s));
  }

  /** Continues from saved state (see checkpoint.ts, which validates it). */
  static restore(
    settings: RunSettings,
    population: Population,
    records: readonly GenerationRecord[],
    novelty: NoveltySearch | null = null,
  ): EvolutionRun {
    return new EvolutionRun(settings, population, [...records], novelty);
  }

  /**
   * Makes this run follow a stage plan from the given point (a new run: stage 0 at generation 0;
   * a checkpoint: where it was). Every later stage is checked to apply now, so a run never fails
   * on moving on.
   */
  staged(state: StageState): this {
    if (state.enteredAt > this.generation) throw new Error('stages: the stage begins after the run');
    checkStagesApply(this.settings, state.plan, state.index);
    this.staging = { plan: state.plan, index: state.index, enteredAt: state.enteredAt };
    return this;
  }

  /** A staged run's plan and current stage (for checkpoints and displays), or null. */
  get stage(): Readonly<StageState> | null {
    return this.staging;
  }

  get settings(): RunSettings {
    return this.current;
  }

  /**
   * A new training stage: the same population goes on under changed task, evaluation, controller
   * or NEAT breeding settings (a curriculum: e.g. longer episodes once it walks; the yaw measured
   * from the takeover heading). The champion so far is forgotten, because
   * the new fitness does not compare with the old; everything else (NEAT state, generator, log)
   * carries on, so the stage is as reproducible as the run.
   */
  nextStage(overrides: StageOverrides): EvolutionRun {
    const settings = applyStageOverrides(this.settings, overrides);
    if (overrides.neat) this.population.changeSettings(settings.neat);
    this.population.forgetBestEver();
    this.novelty?.forgetChampion();
    return new EvolutionRun(settings, this.population, this.records, this.novelty);
  }

  /** The generation awaiting evaluation. */
  get generation(): number {
    return this.population.generation;
  }

  get genomes(): readonly GenomeData[] {
    return this.population.genomes;
  }

  get history(): readonly GenerationRecord[] {
    return this.records;
  }

  get populationState(): ReturnType<Population['toJSON']> {
    return this.population.toJSON();
  }

  /** The novelty archive and objective champion for a checkpoint; null when the run searches on the objective. */
  get noveltyState(): ReturnType<NoveltySearch['toJSON']> | null {
    return this.novelty ? this.novelty.toJSON() : null;
  }

  /** The fittest genome over all generations so far (by task fitness, whatever the search rewarded). */
  champion(): Champion | null {
    const best = this.novelty ? this.novelty.champion : this.population.bestEver;
    return best ? { genome: best.genome, fitness: best.fitness, generation: best.generation } : null;
  }

  /** Evaluates the current generation, breeds the next, and tells the reporters. */
  async step(
    evaluator: GenomeEvaluator,
    reporters: readonly EvolutionReporter[] = [],
    signal?: AbortSignal,
  ): Promise<GenerationRecord> {
    const generation = this.population.generation;
    const genomes = this.population.genomes;
    for (const r of reporters) r.onGenerationStart?.(generation, genomes);
    const jobs: GenomeJob[] = genomes.map((genome) => ({ id: genome.id, generation, genome }));
    const outcomes = await evaluator.evaluate(jobs, {
      signal,
      onProgress: (done, total) => {
        for (const r of reporters) r.onProgress?.(done, total);
      },
    });
    const record = this.score(generation, outcomes);
    this.population.epoch();
    const moveOn = this.staging ? this.markStage(record) : false;
    const restart = this.staging && !moveOn ? this.markRestart(record) : false;
    this.records.push(record);
    if (moveOn) this.enterNextStage();
    if (restart) this.restartSearch();
    for (const r of reporters) await r.onGenerationEnd?.(record, this);
    return record;
  }

  /** Notes the stage in the generation's record; true when its rule ends the stage now. */
  private markStage(record: GenerationRecord): boolean {
    const s = this.staging!;
    const stage = s.plan[s.index]!;
    const ended = stage.until ? stageEnds(stage.until, [...this.records.slice(s.enteredAt), record]) : null;
    record.stage = { index: s.index, name: stage.name, ...(ended !== null ? { ended } : {}) };
    return ended !== null;
  }

  /** Notes in the generation's record that its stage's restart rule fires now; true when it does. */
  private markRestart(record: GenerationRecord): boolean {
    const s = this.staging!;
    const rule = s.plan[s.index]!.restart;
    const why = rule ? restartDue(rule, [...this.records.slice(s.enteredAt), record]) : null;
    if (why === null) return false;
    record.stage = { ...record.stage!, restarted: why };
    return true;
  }

  /** A fresh first generation in the same stage, counted from now (Population.restart). */
  private restartSearch(): void {
    this.population.restart();
    this.staging = { ...this.staging!, enteredAt: this.population.generation };
  }

  /** Moves on to the next stage between generations, as nextStage does (its run is this one's state). */
  private enterNextStage(): void {
    const s = this.staging!;
    const index = s.index + 1;
    this.current = this.nextStage(stageOverrides(s.plan[index]!)).settings;
    this.staging = { plan: s.plan, index, enteredAt: this.population.generation };
  }

  private score(generation: number, outcomes: ReadonlyMap<number, Outcome<GenomeEvaluation>>): GenerationRecord {
    const worst = createTask(this.settings.task).worstFitness;
    const fitness = new Map<number, number>();
    const failures: { id: number; reason: string }[] = [];
    let episodes = 0;
    for (const g of this.population.genomes) {
      const o = outcomes.get(g.id);
      if (!o?.ok) {
        failures.push({ id: g.id, reason: o ? o.reason : 'no outcome' });
        fitness.set(g.id, worst);
        continue;
      }
      episodes += o.result.trials.length;
      const f = o.result.fitness;
      if (Number.isFinite(f)) fitness.set(g.id, f);
      else {
        failures.push({ id: g.id, reason: `fitness ${f}` });
        fitness.set(g.id, worst);
      }
    }
    const search = this.novelty ? this.assessNovelty(generation, outcomes, fitness) : null;
    this.population.tell(search ? search.scores : fitness);
    const told: PopulationStats = this.population.stats();
    const stats = search ? search.objective : told;
    const best = outcomes.get(stats.bestGenomeId);
    return {
      generation,
      best: stats.best,
      mean: stats.mean,
      median: stats.median,
      bestGenomeId: stats.bestGenomeId,
      speciesCount: told.speciesCount,
      compatThreshold: told.compatThreshold,
      species: told.species.map((s) => [s.id, s.size]),
      episodes,
      failures,
      bestSummary: best?.ok ? (best.result.trials[0]?.summary ?? null) : null,
      ...(search ? { novelty: search.record } : {}),
    };
  }

  /** The search scores of a novelty run's generation (the behaviours of the evaluations that gave one). */
  private assessNovelty(
    generation: number,
    outcomes: ReadonlyMap<number, Outcome<GenomeEvaluation>>,
    fitness: ReadonlyMap<number, number>,
  ): ReturnType<NoveltySearch['assess']> {
    const behaviours = new Map<number, ArrayLike<number>>();
    for (const [id, o] of outcomes) if (o.ok && o.result.behaviour) behaviours.set(id, o.result.behaviour);
    return this.novelty!.assess(generation, this.population.genomes, fitness, behaviours);
  }
}

/**
 * Runs generations until `untilGeneration` generations have been evaluated, the signal aborts
 * between them, or `stop` (asked before each generation; e.g. a goal reached) says so.
 */
export async function evolve(
  run: EvolutionRun,
  evaluator: GenomeEvaluator,
  opts: {
    untilGeneration: number;
    reporters?: readonly EvolutionReporter[];
    signal?: AbortSignal;
    stop?: () => boolean;
  },
): Promise<void> {
  while (run.generation < opts.untilGeneration && !opts.signal?.aborted && !opts.stop?.()) {
    await run.step(evaluator, opts.reporters ?? [], opts.signal);
  }
}
