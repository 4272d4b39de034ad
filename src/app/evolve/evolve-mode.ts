/**
 * Evolve mode put together: the form and buttons, the run (RunDriver over Web Workers), the
 * plots, the champion replay in the 3D view, autosave to IndexedDB each generation with an offer
 * to resume after a reload, the genome views for the champion, and the picture exports. A run
 * until a walker shows the walk bar beside its champion's distances, the time so far and an
 * estimate; once one passes, it offers the walker to drive mode's walk slot.
 */
import type { AppCore } from '../app-core';
import type { CurrentGenome } from '../genome-io/current-genome';
import type { GenomePanel } from '../genome-io/genome-panel';
import { shareLinkHere } from '../genome-io/browser-io';
import { createGenomeViews } from '../genome-io/genome-views';
import { defaultBrowserPoolSize } from '../../evolution/browser-worker-endpoint';
import type { GenerationRecord } from '../../evolution/evolution-run';
import { recipeSeconds } from '../../evolution/recipes';
import { createEvolutionPlots } from '../plots/evolution-plots';
import { ChampionReplay, replaySubject } from '../replay/champion-replay';
import { createSandboxSession } from '../sandbox-session';
import type { SpiderScene } from '../scene/spider-scene';
import type { SimSession } from '../session';
import { RunStore } from '../storage/run-store';
import type { SavedRun } from '../storage/saved-run';
import type { EvolutionRequest, ExtraState } from '../test-hook';
import { parseGenomeFile } from '../../evolution/genome-files';
import type { WalkerCheck } from '../../evolution/walker-goal';
import type { EvolveRequest, EvolveStatus, GenerationEvent } from './evolve-backend';
import { createEvolveControls, evolveFormDefaults, type EvolveButton } from './evolve-controls';
import { createEvolveExports } from './evolve-exports';
import { createPopulationWatch } from './population-watch';
import { RunDriver } from './run-driver';
import { stageLabel, walkerProgress } from './walker-progress';

export interface EvolveModeDeps {
  core: AppCore;
  genome: CurrentGenome;
  genomePanel: GenomePanel;
  scene: SpiderScene;
  /** The mode's session changed (first champion): the app shows it if evolve mode is on. */
  onSession(): void;
  /** A run saved before the reload was found: the app shows the evolve view with the offer. */
  onResumeOffer(): void;
  /** Drive mode's walk slot: put the selected genome there, or the bundled walker back; each returns what happened. */
  walkSlot?: { useSelected(): string; bundled(): string };
}

export interface EvolveMode {
  readonly session: SimSession;
  setActive(on: boolean): void;
  update(wallDt: number): void;
  start(request: EvolutionRequest): Promise<void>;
  action(a: 'pause' | 'resume' | 'reset' | 'resume-saved' | 'dismiss-saved'): Promise<void>;
  state(): Pick<ExtraState, 'generation' | 'bestFitness' | 'evolution'>;
  championFile(): string | null;
  shareLink(): string | null;
  shownConnections(): string | null;
}

/** Substrate activations redraw at most this often (wall seconds): it is a full canvas redraw. */
const ACTIVATION_PERIOD = 1 / 15;

export function createEvolveMode(parent: HTMLElement, deps: EvolveModeDeps): EvolveMode {
  const { core, genome, genomePanel, scene } = deps;
  const idleSandbox = createSandboxSession({ controller: 'rest-pose' });
  const idle = idleSandbox.session;
  let replay: ChampionReplay | null = null;
  let history: readonly GenerationRecord[] = [];
  let championText: string | null = null;
  let status: EvolveStatus = 'idle';
  let error: string | null = null;
  let progress = { done: 0, total: 0 };
  let active = false;
  let saved: SavedRun | null = null;
  let store: RunStore | null = null;
  let sinceActivations = 0;
  let shownChampion = -1;
  let shownGeneration = -1;
  // A run until a walker: the latest check, the walker, and the run's wall time (pauses left out).
  let check: WalkerCheck | null = null;
  let walker: WalkerCheck | null = null;
  let stage: string | null = null;
  let elapsedBefore = 0;
  let runningSince: number | null = null;
  let lastGenerationAt: number | null = null;
  let generationSeconds: number[] = [];
  let sinceWalkerRefresh = 0;

  const workersDefault = defaultBrowserPoolSize();
  const controls = createEvolveControls(
    parent,
    evolveFormDefaults(workersDefault),
    (b) => void action(b),
    (s) => core.setSpeed(s),
  );
  const plots = createEvolutionPlots(controls.plotSlot);
  // The ghosts of the evaluations running now (the toggle sits above the plots).
  const population = createPopulationWatch({
    scene,
    bodies: idleSandbox.bodies,
    before: controls.plotSlot,
    watch: (listener) => driver.watchPopulation(listener),
  });
  const views = createGenomeViews(genomePanel.substrateSlot, genomePanel.cppnSlot, genome);

  const describe = (): string => {
    const req = driver.request;
    const best = history.length > 0 ? Math.max(...history.map((r) => r.best)) : null;
    const of = req ? ` of ${req.generations}` : '';
    const bestText = best === null ? '' : ` · best fitness ${best.toFixed(3)}`;
    if (status === 'error') return `Stopped: ${error}`;
    if (status === 'idle') return history.length > 0 ? `Reset.` : 'Choose settings and press Start.';
    if (status === 'done' && walker)
      return `done · a walker: generation ${walker.generation}'s champion passes the walk bar${bestText}`;
    // Until the workers report the batch's size there is nothing to count yet.
    const counts = progress.total > 0 ? `${progress.done}/${progress.total}` : 'starting';
    const under = status === 'running' ? ` · evaluating generation ${history.length} (${counts})` : '';
    return `${status} · ${history.length}${of} generations done${bestText}${under}`;
  };
  const elapsed = (): number => elapsedBefore + (runningSince === null ? 0 : (performance.now() - runningSince) / 1000);
  const refreshWalker = (): void => {
    const req = driver.request;
    if (!req?.untilWalker) {
      controls.setWalker(null);
      return;
    }
    controls.setWalker(
      walkerProgress({
        check,
        walker,
        generations: history.length,
        cap: req.generations,
        elapsedSeconds: elapsed(),
        recentGenerationSeconds: generationSeconds,
        stage,
      }),
    );
  };
  const refreshStatus = (): void => {
    controls.setStatus(describe(), status === 'error');
    controls.setRunning(status);
    refreshWalker();
  };

  const onGeneration = (e: GenerationEvent): void => {
    population.clear();
    history = e.history;
    championText = walker ? walker.fileText : e.championText;
    const now = performance.now();
    if (lastGenerationAt !== null)
      generationSeconds = [...generationSeconds.slice(-9), (now - lastGenerationAt) / 1000];
    lastGenerationAt = now;
    stage = stageLabel(e.checkpoint.stages, e.history);
    plots.update(history);
    // The replay shows this generation's best, on the very episodes that scored it.
    const subject = replaySubject(e);
    if (subject) {
      if (!replay) {
        replay = new ChampionReplay(subject);
        deps.onSession();
      } else {
        replay.replace(subject);
        if (core.current === replay) core.reset(); // the clock restarts with the new champion
      }
      controls.setReplayLabel(`replay: ${replay.label()}`);
    }
    // The genome views show the run's champion (best so far), as the download gives it.
    const c = e.champion;
    if (c && e.championText && (shownChampion !== c.genome.id || shownGeneration !== c.generation)) {
      shownChampion = c.genome.id;
      shownGeneration = c.generation;
      genome.set(parseGenomeFile(e.championText, 'champion'), e.championText, `champion of generation ${c.generation}`);
    }
    if (store && driver.request) {
      void store
        .save({ generation: e.generation, checkpoint: e.checkpoint, log: e.history, settings: driver.request })
        .catch((err: unknown) => genomePanel.say(`Autosave failed: ${(err as Error).message}`, true));
    }
    refreshStatus();
  };

  const driver = new RunDriver({
    status(s, err) {
      const now = performance.now();
      if (s === 'running' && runningSince === null) {
        runningSince = now;
        lastGenerationAt = now;
      } else if (s !== 'running' && runningSince !== null) {
        elapsedBefore += (now - runningSince) / 1000;
        runningSince = null;
      }
      status = s;
      error = err ?? null;
      if (s !== 'running') progress = { done: 0, total: progress.total };
      refreshStatus();
    },
    progress(done, total) {
      progress = { done, total };
      controls.setProgress(done, total);
    },
    generation: onGeneration,
    generationStart: (_generation, species) => population.generationStart(species),
    walker(c, passed) {
      check = c;
      if (passed && !walker) {
        walker = c;
        championText = c.fileText; // the download, too, is the walker
        genome.set(parseGenomeFile(c.fileText, 'walker'), c.fileText, `walker of generation ${c.generation}`);
      }
      refreshStatus();
    },
  });

  const clear = (): void => {
    population.clear();
    shownChampion = shownGeneration = -1;
    check = walker = null;
    stage = null;
    elapsedBefore = 0;
    runningSince = lastGenerationAt = null;
    generationSeconds = [];
    history = [];
    championText = null;
    progress = { done: 0, total: 0 };
    controls.setProgress(0, 1);
    plots.update([]);
  };

  const start = async (request: EvolveRequest): Promise<void> => {
    clear();
    controls.write(request);
    saved = null;
    controls.offerResume(null);
    await store?.clear();
    await driver.start(request);
  };

  const action = async (b: EvolveButton): Promise<void> => {
    try {
      switch (b) {
        case 'start':
          return await start(controls.read());
        case 'pause':
          return await driver.pause();
        case 'resume':
          return await driver.resume();
        case 'reset':
          await driver.reset();
          clear();
          await store?.clear();
          return refreshStatus();
        case 'resume-saved': {
          if (!saved) return;
          const s = saved;
          // Autosaves from before recipes were thesis runs (the checkpoint holds the settings anyway).
          const old = s.settings as Partial<EvolveRequest>;
          const request = {
            ...old,
            recipe: old.recipe ?? 'thesis',
            untilWalker: old.untilWalker ?? false,
          } as EvolveRequest;
          saved = null;
          controls.offerResume(null);
          clear();
          controls.write(request);
          history = s.log;
          plots.update(history);
          await driver.restore(JSON.stringify(s.checkpoint), request);
          return;
        }
        case 'drive-walker': {
          if (!walker) return;
          // Selected first (the genome views show it), then into the slot as any selected genome goes.
          genome.set(
            parseGenomeFile(walker.fileText, 'walker'),
            walker.fileText,
            `walker of generation ${walker.generation}`,
          );
          genomePanel.say(deps.walkSlot ? deps.walkSlot.useSelected() : 'Drive mode is not available here.');
          return;
        }
        case 'bundled-walker':
          genomePanel.say(deps.walkSlot ? deps.walkSlot.bundled() : 'Drive mode is not available here.');
          return;
        case 'dismiss-saved':
          saved = null;
          controls.offerResume(null);
          await store?.clear();
          return;
      }
    } catch (e) {
      status = 'error';
      error = (e as Error).message;
      refreshStatus();
    }
  };

  createEvolveExports(controls.exportSlot, {
    core,
    scene,
    replay: () => replay,
    championText: () => championText,
    history: () => history,
    plots,
    say: (text, isError) => genomePanel.say(text, isError),
  });

  // The autosave: open the store, and offer to resume a run saved before the reload.
  void RunStore.open()
    .then(async (s) => {
      store = s;
      try {
        saved = await s.load();
      } catch (e) {
        genomePanel.say((e as Error).message, true);
      }
      if (saved && status === 'idle') {
        const req = saved.settings as Partial<EvolveRequest>;
        controls.offerResume(
          saved.generation,
          req.task
            ? ` (${req.task}, ${req.recipe ?? 'thesis'} recipe, population ${req.population}, seed ${req.seed})`
            : '',
        );
        deps.onResumeOffer();
      } else saved = null;
    })
    .catch((e: unknown) => genomePanel.say(`No autosave: ${(e as Error).message}`, true));

  return {
    get session(): SimSession {
      return replay ?? idle;
    },
    setActive(on) {
      active = on;
      controls.element.hidden = !on;
      population.setActive(on);
      if (on) scene.camera.follow = true;
    },
    update(wallDt) {
      if (!active) return;
      population.update();
      sinceWalkerRefresh += wallDt;
      if (sinceWalkerRefresh >= 1 && status === 'running') {
        sinceWalkerRefresh = 0;
        refreshWalker(); // the clock
      }
      sinceActivations += wallDt;
      if (sinceActivations < ACTIVATION_PERIOD) return;
      sinceActivations = 0;
      const g = genome.value;
      const running = replay && core.current === replay && g && replay.current.genome.id === g.file.genome.id;
      views.setActivations(running ? replay!.controller.network.values : null);
      if (replay) controls.setReplayLabel(`replay: ${replay.label()} · t = ${replay.time.toFixed(1)} s`);
    },
    start: (r) => {
      const recipe = r.recipe ?? controls.read().recipe;
      return start({
        task: r.task,
        recipe,
        population: r.population,
        generations: r.generations,
        seed: r.seed,
        workers: r.workers ?? workersDefault,
        seconds: r.seconds ?? recipeSeconds(r.task, recipe),
        untilWalker: r.task === 'walk' && (r.untilWalker ?? false),
        method: r.method ?? 'hyperneat',
        search: r.search ?? 'objective',
        supg: r.supg ?? false,
      });
    },
    action: (a) => action(a),
    state() {
      const best = history.length > 0 ? Math.max(...history.map((r) => r.best)) : null;
      return {
        generation: status === 'idle' && history.length === 0 ? null : history.length,
        bestFitness: best,
        evolution: {
          status,
          task: driver.request?.task ?? null,
          progress: { ...progress },
          plotPoints: { ...plots.points },
          replay: replay ? { label: replay.label(), generation: replay.current.generation, time: replay.time } : null,
          resumeOffer: saved ? { generation: saved.generation } : null,
          population: population.state(),
          error,
          walker: driver.request?.untilWalker
            ? {
                passed: walker !== null,
                generation: (walker ?? check)?.generation ?? null,
                distance_15s: (walker ?? check)?.result.distance_15s ?? null,
                distance_60s: (walker ?? check)?.result.distance_60s ?? null,
                offered: walker !== null,
              }
            : null,
        },
      };
    },
    championFile: () => championText,
    shareLink: () => (genome.value ? shareLinkHere(genome.value.text) : null),
    shownConnections: () => views.shownConnections(),
  };
}
