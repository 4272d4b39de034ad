/**
 * The evolve view's 3D replay: the champion of the last finished generation, run live on exactly
 * the episodes it was scored on (episode-setup.ts builds them as the evaluator does: the run's
 * task, physics, sensors, start-pose perturbation and lead-in, each trial's seed). One lap is one
 * trial; after the last trial the trials' fitnesses aggregate as the evaluator's did, so a round
 * of laps scores the champion's recorded fitness. Then it starts again from trial 0; a new
 * champion replaces it at once (`replace`).
 */
import { decoderFor } from '../../core/hyperneat/network-decoder';
import type { GenomeData } from '../../core/neat/genome-types';
import type { NetworkController } from '../../controllers/network-controller';
import { decodedController } from '../../controllers/genome-controller';
import { Episode, type EpisodeResult } from '../../sim/episode';
import { resolveSpiderOptions } from '../../sim/physics/options';
import { createTask } from '../../sim/tasks/registry';
import { episodeSetup, prepareEpisodes, type PreparedEpisodes } from '../../evolution/episode-setup';
import { aggregateFitness } from '../../evolution/evaluate-genome';
import type { RunSettings } from '../../evolution/run-settings';
import type { GenerationEvent } from '../evolve/evolve-backend';
import { EpisodeSession } from '../episode-session';
import type { SimSession } from '../session';

export interface ReplaySubject {
  genome: GenomeData;
  /** The run's settings: the substrate, controller and episodes the genome was scored with. */
  settings: RunSettings;
  /** The generation it was evaluated in (its trials' seeds derive from it). */
  generation: number;
  fitness: number;
}

/** What the evolve view replays after a generation: its best genome, on that generation's episodes. */
export function replaySubject(e: GenerationEvent): ReplaySubject | null {
  const best = e.generationChampion;
  return best
    ? { genome: best.genome, settings: e.settings, generation: e.record.generation, fitness: best.fitness }
    : null;
}

export class ChampionReplay extends EpisodeSession implements SimSession {
  private subject: ReplaySubject;
  private episodes!: PreparedEpisodes;
  private worstFitness = 0;
  protected episode!: Episode;
  private network!: NetworkController;
  /** Completed laps (trials) of the current subject. */
  laps = 0;
  /** Fitness the last completed lap (one trial) scored. */
  lastLapFitness: number | null = null;
  /** Fitness the last complete round of trials aggregated to (equals the subject's). */
  lastRoundFitness: number | null = null;
  private roundFitness: number[] = [];

  constructor(subject: ReplaySubject) {
    super();
    this.subject = subject;
    this.prepare();
  }

  get controllerName(): string {
    return `champion g${this.subject.generation}`;
  }
  get current(): ReplaySubject {
    return this.subject;
  }
  /** The running network (for live activations in the substrate view). */
  get controller(): NetworkController {
    return this.network;
  }
  /** The trial the lap under way replays (0-based). */
  get trial(): number {
    return this.laps % this.subject.settings.evaluation.trials;
  }
  /** Fitness the task has accumulated so far in this lap. */
  fitnessSoFar(): number {
    return this.episode.task.fitness();
  }
  /** "generation 3 champion · fitness 1.234", with "· trial 2/3" when it was scored on several. */
  label(): string {
    const trials = this.subject.settings.evaluation.trials;
    const trial = trials > 1 ? ` · trial ${this.trial + 1}/${trials}` : '';
    return `generation ${this.subject.generation} champion · fitness ${this.subject.fitness.toFixed(3)}${trial}`;
  }

  /** Back to the start of the current round's first trial. */
  reset(): void {
    this.laps -= this.trial;
    this.roundFitness = [];
    this.build();
  }
  /** Show another champion from its start. */
  replace(subject: ReplaySubject): void {
    this.subject = subject;
    this.prepare();
  }

  /** A failure stops the replay; any other end is a finished lap, and the replay goes on. */
  protected override episodeEnded(result: EpisodeResult): void {
    if (result.end === 'unhealthy' || result.end === 'controller-error') {
      super.episodeEnded(result);
      return;
    }
    this.laps++;
    this.lastLapFitness = result.fitness;
    this.roundFitness.push(result.fitness);
    const evaluation = this.subject.settings.evaluation;
    if (this.roundFitness.length === evaluation.trials) {
      this.lastRoundFitness = aggregateFitness(this.roundFitness, evaluation.aggregate, this.worstFitness);
      this.roundFitness = [];
    }
    this.build();
  }

  private prepare(): void {
    const s = this.subject.settings;
    this.episodes = prepareEpisodes(s);
    this.worstFitness = createTask(s.task).worstFitness;
    // As the evaluator builds it: the run's decoder, and its SUPGs at the run's control step.
    const dt = resolveSpiderOptions(s.spider).controlDt;
    this.network = decodedController(decoderFor(s.substrate, s), this.subject.genome, s, s.controller, dt).create();
    this.laps = 0;
    this.lastLapFitness = null;
    this.lastRoundFitness = null;
    this.roundFitness = [];
    this.build();
  }

  private build(): void {
    const job = { id: this.subject.genome.id, generation: this.subject.generation };
    const { task, seed, options } = episodeSetup(this.episodes, { job, trial: this.trial });
    this.episode = new Episode(this.network, task, seed, options);
    this.failure = null;
  }
}
