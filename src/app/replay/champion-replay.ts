/**
 * The evolve view's 3D replay: the champion of the last finished generation, run live on exactly
 * the episode it was scored on (same task settings, same evaluation seed, same physics options and
 * start-pose perturbation), so what one watches is what earned its fitness. When the episode ends
 * it starts again; a new champion replaces it at the next restart or at once (`replace`).
 */
import type { GenomeData } from '../../core/neat/genome-types';
import { controllerFromGenome, type NetworkController } from '../../core/hyperneat/network-controller';
import type { Substrate } from '../../core/hyperneat/substrate';
import type { NetworkControllerSettings } from '../../core/hyperneat/network-controller';
import { evaluationSeed } from '../../core/rng/rng';
import { Episode, type EpisodeOptions } from '../../sim/episode';
import { createSpider, type SpiderOptions, type SpiderPhysics } from '../../sim/physics/spider';
import type { Vec3Out } from '../../sim/spider-api';
import type { TaskSettings } from '../../sim/tasks/registry';
import type { StoredSensorSettings } from '../../core/genome-io/genome-file';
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

export class ChampionReplay implements SimSession {
  private subject: ReplaySubject;
  private episode!: Episode;
  private spider!: SpiderPhysics;
  private network!: NetworkController;
  private failure: string | null = null;
  /** Completed replays of the current subject (the label shows it). */
  laps = 0;
  /** Fitness the last completed replay scored (equals the subject's, the episode being the same). */
  lastLapFitness: number | null = null;

  constructor(subject: ReplaySubject) {
    this.subject = subject;
    this.build();
  }

  get controlDt(): number {
    return this.episode.dt;
  }
  get time(): number {
    return this.spider.time;
  }
  get controllerName(): string {
    return `champion g${this.subject.generation}`;
  }
  get bodyCount(): number {
    return this.spider.bodyCount;
  }
  get phase(): string {
    return this.episode.phase;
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

  step(): void {
    if (this.failure !== null) return;
    if (!this.episode.step()) {
      const r = this.episode.result();
      if (r.end === 'unhealthy' || r.end === 'controller-error') {
        this.failure = `${r.end}${r.reason ? `: ${r.reason}` : ''}`;
        return;
      }
      this.laps++;
      this.lastLapFitness = r.fitness;
      this.build(); // the replay loops
    }
  }
  readBodyPoses(out: Float64Array): void {
    this.spider.readBodyPoses(out);
  }
  sternumPosition(out: Vec3Out): Vec3Out {
    return this.spider.sternumPosition(out);
  }
  health(): string | null {
    return this.failure;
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

  private build(): void {
    const s = this.subject;
    const spider = createSpider(s.spider ?? {});
    this.spider = spider;
    this.network = controllerFromGenome(s.genome, s.substrate, s.controller);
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
