/**
 * The sandbox: one spider under a scripted controller (rest pose or sine gait), running for as
 * long as the user watches. It is an open-ended live Episode (src/sim/episode.ts): the episode's
 * preparation second first, then the controller, scored by the walk task only for read-outs.
 * Switching controller keeps the spider where it is; reset builds a fresh spider.
 */
import type { Controller } from '../core/controller';
import { Episode } from '../sim/episode';
import { RestPoseController } from '../sim/gaits/rest-pose';
import { SineGaitController } from '../sim/gaits/sine-gait';
import { createSpider, type SpiderOptions, type SpiderPhysics } from '../sim/physics/spider';
import type { JointRanges } from '../sim/actuators';
import type { BodyVisual } from './scene/body-visual';
import { visualsFromMorphology } from './scene/morphology-visuals';
import { EpisodeSession } from './episode-session';
import type { SimSession } from './session';

/** The scripted controllers the sandbox offers, by id (the panel shows friendlier labels). */
const CONTROLLERS: Record<string, (joints: JointRanges) => Controller> = {
  rest: (joints) => new RestPoseController(joints),
  sine: (joints) => new SineGaitController(joints),
};
export const SANDBOX_CONTROLLERS: readonly string[] = Object.keys(CONTROLLERS);

/** Fixed: the sandbox is deterministic, so a reset replays the same run. */
const SANDBOX_SEED = 1;

export interface SandboxOptions {
  /** Which controller starts (default 'sine', so the first thing one sees is the spider moving). */
  controller?: string;
  spider?: SpiderOptions;
}

function controllerFor(name: string, joints: JointRanges): Controller {
  const make = CONTROLLERS[name];
  if (!make) throw new Error(`unknown controller '${name}'; known: ${SANDBOX_CONTROLLERS.join(', ')}`);
  return make(joints);
}

class SandboxSession extends EpisodeSession implements SimSession {
  readonly controllerNames = SANDBOX_CONTROLLERS;
  protected episode!: Episode;
  private physics!: SpiderPhysics;
  private name: string;

  constructor(private readonly options: SandboxOptions) {
    super();
    this.name = options.controller ?? 'sine';
    this.build(); // throws on an unknown controller name
  }

  get controllerName(): string {
    return this.name;
  }
  /** The current spider's rig (shapes for the renderer). */
  get morphology(): SpiderPhysics['morphology'] {
    return this.physics.morphology;
  }

  setController(name: string): void {
    const controller = controllerFor(name, this.episode.spider);
    this.episode.setController(controller);
    this.name = name;
  }
  reset(): void {
    this.build();
  }

  private build(): void {
    const spider = createSpider(this.options.spider ?? {});
    this.physics = spider;
    this.episode = new Episode(controllerFor(this.name, spider), { task: 'walk' }, SANDBOX_SEED, {
      seconds: Infinity,
      ignoreTaskStop: true,
      spiderFactory: () => spider,
    });
    this.failure = null;
  }
}

export interface Sandbox {
  readonly session: SimSession;
  /** Shapes of the session's bodies, in the order readBodyPoses writes them. */
  readonly bodies: BodyVisual[];
}

export function createSandboxSession(options: SandboxOptions = {}): Sandbox {
  const session = new SandboxSession(options);
  return { session, bodies: visualsFromMorphology(session.morphology) };
}
