/**
 * The evolve view's run: src/app/evolve's EvolutionSession (EvolutionRun over a Web Worker pool,
 * pause keeping finished evaluations, a checkpoint per generation, the champion file as
 * `cli train` writes it), made from the view's request. A session's worker count is fixed, so each
 * start or restore makes a fresh one with the requested workers.
 */
import { EvolutionSession, type EvolutionSessionOptions, type PopulationListener } from './evolution-session';
import { recipeOverrides, recipeStages } from '../../evolution/recipes';
import { defaultRunSettings, type RunSettings } from '../../evolution/run-settings';
import type { EvolveBackend, EvolveEvents, EvolveRequest, EvolveStatus } from './evolve-backend';

/**
 * The run settings `cli train --task T --recipe R --population P --seed S --seconds T [--method M]
 * [--search S] [--supg]` uses (a staged recipe's first stage: later stages set their own episode
 * length). SUPGs off leaves a recipe's own `supg` as it is, as leaving out --supg does.
 */
export function runSettingsFor(r: EvolveRequest): RunSettings {
  const o = recipeOverrides(r.task, r.recipe);
  return defaultRunSettings(r.task, {
    ...o,
    ...(r.method !== undefined ? { method: r.method } : {}),
    ...(r.search !== undefined ? { search: r.search } : {}),
    ...(r.supg ? { supg: typeof o.supg === 'object' ? o.supg : true } : {}),
    seed: r.seed,
    populationSize: r.population,
    task: { ...o.task, seconds: r.seconds },
  });
}

export class RunDriver implements EvolveBackend {
  private session: EvolutionSession | null = null;
  private req: EvolveRequest | null = null;
  private statusNow: EvolveStatus = 'idle';
  private population: PopulationListener | null = null;

  /** `session` options other than the worker count (tests pass an in-process evaluator). */
  constructor(
    private readonly events: EvolveEvents,
    private readonly sessionOptions: Omit<EvolutionSessionOptions, 'workers'> = {},
  ) {}

  get status(): EvolveStatus {
    return this.statusNow;
  }
  get request(): EvolveRequest | null {
    return this.req;
  }

  async start(request: EvolveRequest): Promise<void> {
    const settings = runSettingsFor(request); // throws on bad settings before anything changes
    const s = await this.fresh(request);
    await s.start(settings, request.generations, {
      stages: recipeStages(request.task, request.recipe),
      untilWalker: request.untilWalker ?? false,
    });
  }

  async restore(checkpointText: string, request: EvolveRequest): Promise<void> {
    const s = await this.fresh(request);
    await s.restore(checkpointText, request.generations, { untilWalker: request.untilWalker ?? false });
  }

  /** Live frames of the evaluations (the population view) for this and later runs; null: none. */
  watchPopulation(listener: PopulationListener | null): void {
    this.population = listener;
    this.session?.watchPopulation(listener);
  }

  async pause(): Promise<void> {
    await this.session?.pause();
  }

  async resume(): Promise<void> {
    this.session?.resume();
  }

  async reset(): Promise<void> {
    const s = this.session;
    this.session = null;
    await s?.reset();
    this.setStatus('idle');
  }

  private async fresh(request: EvolveRequest): Promise<EvolutionSession> {
    await this.reset();
    const s = new EvolutionSession({ ...this.sessionOptions, workers: Math.max(1, request.workers) });
    this.session = s;
    this.req = request;
    s.watchPopulation(this.population);
    s.on('generation-start', (e) => {
      if (this.session === s) this.events.generationStart?.(e.generation, e.species);
    });
    s.on('state', (e) => {
      if (this.session === s) this.setStatus(e.state, e.error);
    });
    s.on('progress', (e) => {
      if (this.session === s) this.events.progress(e.done, e.total);
    });
    s.on('walker-check', (e) => {
      if (this.session === s) this.events.walker?.(e.check, e.passed);
    });
    s.on('generation-end', (e) => {
      if (this.session !== s) return;
      this.events.generation({
        record: e.record,
        history: e.history,
        champion: e.champion,
        generationChampion: e.generationChampion,
        championText: e.championText,
        settings: s.settings!,
        checkpoint: e.checkpoint,
        generation: e.generation,
        target: e.target,
      });
    });
    return s;
  }

  private setStatus(s: EvolveStatus, error?: string): void {
    if (s === this.statusNow && error === undefined) return;
    this.statusNow = s;
    this.events.status(s, error);
  }
}
