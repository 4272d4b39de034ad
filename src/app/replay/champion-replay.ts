/**
 * The evolve view's 3D replay: the champion of the last finished generation, run live on exactly
 * the episode it was scored on (same task settings, same evaluation seed, same physics options and
 * start-pose perturbation), so what one watches is what earned its fitness. When the episode ends
 * it starts again; a new champion replaces it at the next restart or at once (`replace`).
 */
import type { GenomeData } from '../../core/neat/genome-types';
import type { NetworkController } from '../../core/hyperneat/network-controller';
import { spiderControllerFromGenome } from '../../sim/spider-controller';
import type { Substrate } from '../../core/hyperneat/substrate';
import type { NetworkControllerSettings } from '../../core/hyperneat/network-controller';
import { evaluationSeed } from '../../core/rng/rng';
import { Episode, type EpisodeOptions, type EpisodeResult } from '../../sim/episode';
import { createSpider, type SpiderOptions } from '../../sim/physics/spider';
import type { TaskSettings } from '../../sim/tasks/registry';
import type { StoredSensorSettings } from '../../core/genome-io/genome-file';
import { EpisodeSession } from '../episode-session';
import type { SimSession } from '../session';

export interface ReplaySubject {
  genome: GenomeData;
  substrate: Substrate;
  controller: NetworkControllerSettings;
  task: TaskSettings;
  /** The run seed and the generation it was evaluated in (its episode seed derives from them). */
  runSeed: number;
  generation: number;
  fitness: number;
  spider?: SpiderOptions;
  sensors?: StoredSensorSettings;
  perturbation?: EpisodeOptions['perturbation'];
}

export class ChampionReplay extends EpisodeSession implements SimSession {
  private subject: ReplaySubject;
  protected episode!: Episode;
  private network!: NetworkController;
  /** Completed replays of the current subject (the label shows it). */
  laps = 0;
  /** Fitness the last completed replay scored (equals the subject's, the episode being the same). */
  lastLapFitness: number | null = null;

  constructor(subject: ReplaySubject) {
    super();
    this.subject = subject;
    this.build();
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
  /** Fitness the task has accumulated so far in this replay. */
  fitnessSoFar(): number {
    return this.episode.task.fitness();
  }
  /** "generation 3 · fitness 1.234" */
  label(): string {
    return `generation ${this.subject.generation} champion · fitness ${this.subject.fitness.toFixed(3)}`;
  }

  reset(): void {
    this.build();
  }
  /** Show another champion from its start. */
  replace(subject: ReplaySubject): void {
    this.subject = subject;
    this.laps = 0;
    this.lastLapFitness = null;
    this.build();
  }

  /** A failure stops the replay; any other end is a finished lap, and the replay loops. */
  protected override episodeEnded(result: EpisodeResult): void {
    if (result.end === 'unhealthy' || result.end === 'controller-error') {
      super.episodeEnded(result);
      return;
    }
    this.laps++;
    this.lastLapFitness = result.fitness;
    this.build();
  }

  private build(): void {
    const s = this.subject;
    const spider = createSpider(s.spider ?? {});
    this.network = spiderControllerFromGenome(s.genome, s.substrate, s.controller);
    // Trial 0's seed: the episode the champion's (first) fitness came from.
    const seed = evaluationSeed(s.runSeed, s.generation, s.genome.id, 0);
    this.episode = new Episode(this.network, s.task, seed, {
      spider: s.spider ?? {},
      ...(s.sensors ? { sensors: s.sensors } : {}),
      perturbation: s.perturbation ?? null,
      spiderFactory: () => spider,
    });
    this.failure = null;
  }
}
