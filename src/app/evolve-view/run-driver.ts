/**
 * Runs an EvolutionRun in the browser over a pool of Web Workers, one generation at a time.
 * Pause aborts the generation under way; resume evaluates it again from the start, which gives
 * the same results (every evaluation is a pure function of genome, settings and seeds), so a
 * paused run ends exactly where an uninterrupted one would. The champion file is made the way
 * `cli train` makes it, so both give the same bytes for the same settings.
 */
import { championFileText } from '../../evolution/champion-file';
import { makeCheckpoint, restoreCheckpoint } from '../../evolution/checkpoint';
import { EvolutionRun, type GenomeEvaluator } from '../../evolution/evolution-run';
import { createBrowserWorkerPool } from '../../evolution/browser-worker-endpoint';
import type { GenomeEvaluation, GenomeJob } from '../../evolution/evaluate-genome';
import { defaultRunSettings, type RunSettings } from '../../evolution/run-settings';
import type { EvolveBackend, EvolveEvents, EvolveRequest, EvolveStatus } from './evolve-backend';

/** The trainer's provenance: the same front-end-independent text `cli train` writes. */
export const CHAMPION_SOURCE = 'spider-evolution train';

export function runSettingsFor(r: EvolveRequest): RunSettings {
  return defaultRunSettings(r.task, { seed: r.seed, populationSize: r.population, task: { seconds: r.seconds } });
}

export class RunDriver implements EvolveBackend {
  private run: EvolutionRun | null = null;
  private pool: GenomeEvaluator | null = null;
  private abort: AbortController | null = null;
  private loop: Promise<void> | null = null;
  private statusNow: EvolveStatus = 'idle';
  private req: EvolveRequest | null = null;

  constructor(private readonly events: EvolveEvents) {}

  get status(): EvolveStatus {
    return this.statusNow;
  }
  get request(): EvolveRequest | null {
    return this.req;
  }

  async start(request: EvolveRequest): Promise<void> {
    await this.reset();
    this.begin(EvolutionRun.create(runSettingsFor(request)), request);
  }

  async restore(checkpointText: string, request: EvolveRequest): Promise<void> {
    await this.reset();
    this.begin(restoreCheckpoint(checkpointText, 'autosaved run'), request);
  }

  async pause(): Promise<void> {
    if (this.statusNow !== 'running') return;
    this.setStatus('paused');
    this.abort?.abort(new Error('paused'));
    await this.loop;
  }

  async resume(): Promise<void> {
    if (this.statusNow !== 'paused' || !this.run) return;
    this.setStatus('running');
    this.loop = this.generations();
  }

  async reset(): Promise<void> {
    this.abort?.abort(new Error('reset'));
    await this.loop;
    await this.pool?.close();
    this.pool = null;
    this.run = null;
    this.loop = null;
    if (this.statusNow !== 'idle') this.setStatus('idle');
  }

  private begin(run: EvolutionRun, request: EvolveRequest): void {
    this.run = run;
    this.req = request;
    this.pool = createBrowserWorkerPool<GenomeJob, GenomeEvaluation, RunSettings>({
      handler: 'genome',
      context: run.settings,
      size: Math.max(1, request.workers),
    });
    this.setStatus('running');
    this.loop = this.generations();
  }

  private async generations(): Promise<void> {
    const run = this.run!;
    const pool = this.pool!;
    const target = this.req!.generations;
    while (this.statusNow === 'running' && run.generation < target) {
      const abort = new AbortController();
      this.abort = abort;
      try {
        const record = await run.step(pool, [{ onProgress: (d, t) => this.events.progress(d, t) }], abort.signal);
        const champion = run.champion();
        this.events.generation({
          record,
          history: run.history,
          champion,
          championText: champion ? championFileText(champion, run.settings, { source: CHAMPION_SOURCE }) : null,
          settings: run.settings,
          checkpoint: makeCheckpoint(run),
          generation: run.generation,
          target,
        });
      } catch (e) {
        if (abort.signal.aborted) return; // paused or reset: the generation is evaluated again on resume
        this.setStatus('error', e instanceof Error ? e.message : String(e));
        return;
      }
    }
    if (this.statusNow === 'running') this.setStatus('done');
  }

  private setStatus(s: EvolveStatus, error?: string): void {
    this.statusNow = s;
    this.events.status(s, error);
  }
}
