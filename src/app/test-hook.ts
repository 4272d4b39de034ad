/**
 * `window.__spider`: a small typed handle for tests and scripts (Playwright, benchmarks), so they
 * assert on the simulation's state instead of on pixels. Every call goes through the same AppCore
 * the panel uses.
 */
import type { AppCore, AppMode, AppState, PerfState } from './app-core';
import type { Recipe } from '../evolution/recipes';
import type { ShownLane } from './evolve/population-watch';

/** What the rest of the app adds to AppCore's state (evolution, drive, the selected genome). */
export interface ExtraState {
  /** Generations the evolution run has finished (0 before any; null: no run). */
  generation: number | null;
  /** Best fitness so far in the evolution run (null: none yet). */
  bestFitness: number | null;
  /** The evolution run: 'idle' | 'running' | 'paused' | 'done' | 'error', progress of the generation under way. */
  evolution: {
    status: string;
    task: string | null;
    progress: { done: number; total: number };
    /** Points in the fitness plot and the species plot (one per finished generation). */
    plotPoints: { fitness: number; species: number };
    /** The champion replay's label and its simulated seconds, or null before a champion. */
    replay: { label: string; generation: number; time: number } | null;
    /** A saved run the app offers to resume (generation it was at), or null. */
    resumeOffer: { generation: number } | null;
    /**
     * The population view: whether it is shown (evolve mode, "show population" on) and the ghosts
     * of the evaluations streaming now, each with its label and its sternum (lane offset included).
     */
    population?: { shown: boolean; lanes: ShownLane[] };
    error: string | null;
    /** A run until a walker: the latest champion judged (or the walker) and whether the page offers it to drive mode; null otherwise. */
    walker?: {
      passed: boolean;
      generation: number | null;
      distance_15s: number | null;
      distance_60s: number | null;
      offered: boolean;
    } | null;
  };
  drive: {
    slots: Record<string, { origin: string; label: string; connections: number }>;
    distance: number;
    switches: number;
    notes: string[];
    /** The live switching experiment (null before one ran). */
    experiment: { running: boolean; progress: number; lines: string[] } | null;
    /** The live course (null before one ran): waypoints reached of all, and the HUD's lines. */
    course: { running: boolean; reached: number; waypoints: number; lines: string[] } | null;
  };
  /** The selected genome (substrate view, download, share), or null. */
  genome: { id: number; source: string; connections: number; shownConnections: string | null } | null;
  /** The last message shown to the user (a failed load, a note), or null. */
  message: string | null;
  /** The 3D view's rendering quality now, whether it adapts (false: forced by ?quality=), its pixel ratio. */
  render: { quality: string; adaptive: boolean; pixelRatio: number };
}

export type HookState = AppState & Partial<ExtraState>;

export interface EvolutionRequest {
  task: 'stand' | 'walk';
  population: number;
  generations: number;
  seed: number;
  /** Worker count (default: the app's). */
  workers?: number;
  /** Scored seconds per episode (short for tests; default: the recipe's for the task). */
  seconds?: number;
  /** 'ours' or 'thesis' (default: the form's). */
  recipe?: Recipe;
  /** Stop at the first walker (walk only; default false here, though the form's default is on). */
  untilWalker?: boolean;
  /** As the form's method, search and SUPG choices (default hyperneat, objective, off). */
  method?: 'hyperneat' | 'es-hyperneat';
  search?: 'objective' | 'novelty' | 'novelty+objective';
  supg?: boolean;
}

/** The parts of the app beyond AppCore the hook can drive (main.ts wires them). */
export interface HookExtras {
  state(): ExtraState;
  setMode(mode: AppMode): void;
  /** Loads genome text (or a parsed object); 'ok', or the error message (nothing changes then). */
  loadGenome(json: string | object): string;
  /** Starts a run in evolve mode; resolves once it has started. */
  startEvolution(request: EvolutionRequest): Promise<void>;
  /** Evolution controls: pause, resume, reset; resumeSaved takes the resume offer. */
  evolution(action: 'pause' | 'resume' | 'reset' | 'resume-saved' | 'dismiss-saved'): Promise<void>;
  /** The champion file text the page offers for download (null before a champion). */
  championFile(): string | null;
  /** Starts the live switching experiment in drive mode (cycles: walk+stand pairs). */
  runExperiment(cycles?: number): void;
  /** Starts the live course in drive mode (a built-in course's name, default the square). */
  runCourse(name?: string): void;
  /** The selected genome's canonical file text and share link (null when none). */
  genomeText(): string | null;
  shareLink(): string | null;
  /** Renders at this quality level from now on (adapting stops), or 'auto' to adapt from it. */
  setQuality(name: string): void;
  /** The genome panel's substrate view: the pinned node (−1: none) and where a node is drawn in page pixels. */
  substrateView(): SubstrateProbe | null;
}

export interface SubstrateProbe {
  selected: number;
  /** Page (client) coordinates of a node's centre, or null (no layout yet, or hidden). */
  nodeAt(node: number): { x: number; y: number } | null;
}

export interface SpiderHook {
  /** Snapshot: { mode, generation, bestFitness, controller, simTime, sternum: { x, y, z }, speed, ... } (plain JSON). */
  state(): HookState;
  setMode(mode: AppMode): HookState;
  loadGenome(json: string | object): string;
  startEvolution(request: EvolutionRequest): Promise<HookState>;
  evolution(action: 'pause' | 'resume' | 'reset' | 'resume-saved' | 'dismiss-saved'): Promise<HookState>;
  championFile(): string | null;
  genomeText(): string | null;
  shareLink(): string | null;
  /** A quality level name ('high' … 'minimal') forces it; 'auto' adapts again. Throws on an unknown name. */
  setQuality(name: string): HookState;
  substrateView(): SubstrateProbe | null;
  runExperiment(cycles?: number): HookState;
  runCourse(name?: string): HookState;
  /** Frame work time and frame interval statistics (last ≤ 600 frames) and the real-time factor. */
  perf(): PerfState;
  /** Forgets the frame statistics so far (a benchmark's window starts now). */
  resetPerf(): void;
  /** Names setController accepts in the current mode. */
  controllers(): string[];
  setController(name: string): HookState;
  play(): HookState;
  pause(): HookState;
  /** Pauses, then runs n control steps synchronously (default 1). */
  step(n?: number): HookState;
  /** Fresh spider, same controller; keeps playing if it was. */
  reset(): HookState;
  /** Play speed, clamped to 0.25..8. */
  setSpeed(factor: number): HookState;
  /** Resolves after the next n rendered frames (so a test can wait for drawing, not for time). */
  frames(n?: number): Promise<HookState>;
}

declare global {
  interface Window {
    __spider?: SpiderHook;
  }
}

function missing(what: string): never {
  throw new Error(`${what} is not available in this app`);
}

/** `onFrame` registers a callback run once after each rendered frame. */
export function createTestHook(
  core: AppCore,
  onFrame: (callback: () => void) => void,
  extras?: HookExtras,
): SpiderHook {
  const state = (): HookState => (extras ? { ...core.state(), ...extras.state() } : core.state());
  const waiting: { left: number; resolve: (s: HookState) => void }[] = [];
  onFrame(() => {
    for (let i = waiting.length - 1; i >= 0; i--) {
      const w = waiting[i]!;
      if (--w.left <= 0) {
        waiting.splice(i, 1);
        w.resolve(state());
      }
    }
  });
  return {
    state,
    setMode(mode) {
      if (!extras) missing('setMode');
      extras.setMode(mode);
      return state();
    },
    loadGenome: (json) => (extras ? extras.loadGenome(json) : missing('loadGenome')),
    async startEvolution(request) {
      if (!extras) missing('startEvolution');
      await extras.startEvolution(request);
      return state();
    },
    async evolution(action) {
      if (!extras) missing('evolution');
      await extras.evolution(action);
      return state();
    },
    championFile: () => (extras ? extras.championFile() : null),
    runExperiment(cycles) {
      if (!extras) missing('runExperiment');
      extras.runExperiment(cycles);
      return state();
    },
    runCourse(name) {
      if (!extras) missing('runCourse');
      extras.runCourse(name);
      return state();
    },
    genomeText: () => (extras ? extras.genomeText() : null),
    shareLink: () => (extras ? extras.shareLink() : null),
    setQuality(name) {
      if (!extras) missing('setQuality');
      extras.setQuality(name);
      return state();
    },
    substrateView: () => (extras ? extras.substrateView() : null),
    perf: () => core.perf(),
    resetPerf: () => core.resetPerf(),
    controllers: () => [...core.controllerNames],
    setController(name) {
      core.setController(name);
      return state();
    },
    play() {
      core.play();
      return state();
    },
    pause() {
      core.pause();
      return state();
    },
    step(n = 1) {
      core.step(n);
      return state();
    },
    reset() {
      core.reset();
      return state();
    },
    setSpeed(factor) {
      core.setSpeed(factor);
      return state();
    },
    frames(n = 1) {
      return new Promise((resolve) => waiting.push({ left: Math.max(1, Math.floor(n)), resolve }));
    },
  };
}

export function installTestHook(hook: SpiderHook): void {
  window.__spider = hook;
}
