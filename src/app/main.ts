/**
 * Browser entry point: builds the sessions (drive, evolve's champion replay, sandbox), the 3D
 * scene, the panel, the mode views and the test hook, and runs two loops: the simulation clock
 * (sim-timer.ts: fixed steps in real time on a timer of its own) and the frame loop, which draws
 * the body poses blended between the two latest steps at the frame's instant and refreshes the
 * mode's views.
 */
import './style.css';
import { AppCore, type AppMode } from './app-core';
import { loadBundledChampions, SLOT_NAMES } from './drive/champion-slots';
import { createDriveMode } from './drive/drive-mode';
import { createEvolveMode } from './evolve/evolve-mode';
import { startFrameLoop } from './frame-loop';
import { startSimTimer } from './sim-timer';
import { CurrentGenome } from './genome-io/current-genome';
import { createGenomePanel } from './genome-io/genome-panel';
import { genomeFromLocation } from './genome-io/browser-io';
import { substrateViewOf } from './genome-io/genome-views';
import { loadGenomeText } from './genome-io/genome-load';
import { makeCollapsible } from './collapsible';
import { ModeSwitch } from './modes';
import { createPanel } from './panel';
import { effectiveLadder, isQualityName, QUALITIES, readQuality } from './quality';
import { QualityGovernor } from './quality-governor';
import { renderedInSoftware } from './scene/gpu-probe';
import { createSandboxSession } from './sandbox-session';
import { createSpiderScene } from './scene/spider-scene';
import { RunStore } from './storage/run-store';
import { createTestHook, installTestHook, type ExtraState } from './test-hook';

async function start(): Promise<void> {
  const container = document.getElementById('stage');
  const overlay = document.getElementById('app');
  if (!container || !overlay) throw new Error('index.html has no #stage or #app element');
  const quality = readQuality(window.location.search);
  // Adapting from 'high' would cost a software rasteriser seconds per frame on the way down.
  if (quality.adaptive && renderedInSoftware()) quality.initial = QUALITIES.low;

  const sandbox = createSandboxSession();
  const scene = createSpiderScene(container, sandbox.bodies, quality.initial);
  // Adaptive quality (unless the URL forced a level): down the ladder when frames are slow.
  const ladder = effectiveLadder(window.devicePixelRatio);
  let adaptive = quality.adaptive;
  let governor: QualityGovernor | null = null;
  const qualityText = (): string =>
    `${scene.quality.name} (${adaptive ? 'auto' : 'forced'}) · pixel ratio ${scene.pixelRatio}`;
  // The clock keeps what it owes between ticks (20 ms of stepping per tick, then other tasks get a
  // turn) and gives up only a stall of more than half a second.
  const core = new AppCore('sandbox', sandbox.session, {
    now: () => performance.now(),
    keepDebt: true,
    maxFrameDt: 0.5,
    maxStepsPerFrame: 240,
    stepBudgetMs: 20,
    stepBudgetFraction: 0,
  });
  const genome = new CurrentGenome();
  // The panels' layout (style.css): a left column (the drive HUD, the evolve and genome panels)
  // and a right one (the control panel), side by side on a wide screen, stacked on a phone.
  const ui = document.createElement('div');
  ui.id = 'ui';
  const side = document.createElement('div');
  side.id = 'side';
  const right = document.createElement('div');
  right.id = 'right';
  ui.append(side, right);
  overlay.appendChild(ui);
  const narrow = window.matchMedia('(max-width: 700px)').matches;
  const genomePanel = createGenomePanel(side, overlay, genome);

  const champions = await loadBundledChampions(import.meta.env.BASE_URL);
  const drive = createDriveMode(side, core, champions, genome, overlay);
  // Genomes the user put into the slots on an earlier visit (IndexedDB; none if it is unavailable).
  void RunStore.open()
    .then((store) => drive.restoreSlots(store))
    .catch(() => {});
  const evolve = createEvolveMode(side, {
    core,
    genome,
    genomePanel,
    scene,
    onSession: () => modes.refresh('evolve'),
    onResumeOffer: () => modes.set('evolve'),
    walkSlot: {
      useSelected: () => drive.assignSelected('walk'),
      bundled: () => {
        drive.session.assign('walk', champions.fills.walk);
        void RunStore.open()
          .then((store) => store.deleteGenome('walk'))
          .catch(() => {});
        return `The ${champions.fills.walk.label} drives the walk slot again.`;
      },
    },
  });

  const modes: ModeSwitch = new ModeSwitch(core, {
    session: (mode: AppMode) =>
      mode === 'drive' ? drive.session : mode === 'evolve' ? evolve.session : sandbox.session,
    entered: (mode: AppMode) => {
      drive.setActive(mode === 'drive');
      evolve.setActive(mode === 'evolve');
      genomePanel.show(mode === 'evolve');
    },
  });
  modes.set('drive');

  const panel = createPanel(
    core,
    {
      getFollow: () => scene.camera.follow,
      setFollow: (on) => {
        scene.camera.follow = on;
      },
      setMode: (mode) => modes.set(mode),
      quality: qualityText,
    },
    right,
  );
  // On a phone everything starts folded but the drive HUD and the evolve form: the spider stays in view.
  if (narrow) panel.setOpen(false);
  makeCollapsible(drive.hud.element, true);
  const evolvePanel = document.getElementById('evolve-panel');
  if (evolvePanel) makeCollapsible(evolvePanel, true);
  makeCollapsible(genomePanel.element, !narrow);
  const about = document.getElementById('about');
  if (about instanceof HTMLDetailsElement) about.open = !narrow;

  // A share link opens on its genome.
  const shared = genomeFromLocation();
  if (shared) genomePanel.apply(shared);

  const extraState = (): ExtraState => {
    const g = genome.value;
    const e = evolve.state();
    return {
      generation: e.generation,
      bestFitness: e.bestFitness,
      evolution: e.evolution,
      drive: {
        slots: Object.fromEntries(
          SLOT_NAMES.map((slot) => {
            const f = drive.session.fill(slot);
            return [slot, { origin: f.origin, label: f.label, connections: f.connections }];
          }),
        ),
        distance: drive.session.distance(),
        switches: drive.session.switches.length,
        notes: [...drive.notes],
        experiment: drive.experiment(),
        course: drive.course(),
      },
      genome: g
        ? {
            id: g.file.genome.id,
            source: g.source,
            connections: g.connections,
            shownConnections: evolve.shownConnections(),
          }
        : null,
      message: drive.message ?? genomePanel.message,
      render: { quality: scene.quality.name, adaptive, pixelRatio: scene.pixelRatio },
    };
  };
  const frameCallbacks: (() => void)[] = [];
  installTestHook(
    createTestHook(core, (cb) => frameCallbacks.push(cb), {
      state: extraState,
      setMode: (mode) => modes.set(mode),
      loadGenome: (json) =>
        genomePanel.apply(loadGenomeText(typeof json === 'string' ? json : JSON.stringify(json), 'test hook')),
      startEvolution: async (request) => {
        modes.set('evolve');
        await evolve.start(request);
      },
      evolution: (action) => evolve.action(action),
      championFile: () => evolve.championFile(),
      runExperiment: (cycles) => {
        modes.set('drive');
        drive.runExperiment(cycles);
      },
      runCourse: (name) => {
        modes.set('drive');
        drive.runCourse(name);
      },
      genomeText: () => genome.value?.text ?? null,
      shareLink: () => evolve.shareLink(),
      substrateView: () => {
        const canvas = document.querySelector<HTMLCanvasElement>('#substrate-view canvas');
        const view = substrateViewOf(canvas);
        if (!canvas || !view) return null;
        return {
          selected: view.selectedNode,
          nodeAt: (node) => {
            const p = view.nodePosition(node);
            const r = canvas.getBoundingClientRect();
            return p && r.width > 0 ? { x: r.left + p.x, y: r.top + p.y } : null;
          },
        };
      },
      setQuality: (name) => {
        if (name === 'auto') {
          adaptive = true;
          return;
        }
        if (!isQualityName(name))
          throw new Error(`unknown quality '${name}'; known: auto, ${Object.keys(QUALITIES).join(', ')}`);
        adaptive = false;
        scene.setQuality(QUALITIES[name]);
      },
    }),
  );

  const poses = new Float64Array(core.current.bodyCount * 7);
  let restarts = -1;
  let renderedLast = false;
  const frame = (wallTime: number, wallDt: number): void => {
    const t0 = performance.now();
    core.frameInterval(wallDt);
    const restarted = core.restarts !== restarts;
    if (restarted) {
      restarts = core.restarts; // reset or a new session: snap the camera back to the spider
      scene.jumpTo(core.sternum);
    }
    // The pose at this instant, between the two latest steps; false when nothing moved since.
    const simChanged = core.posesAt(poses, t0 / 1000) || restarted;
    const rendered = scene.draw(poses, core.sternum, wallDt, simChanged);
    // The interval after a rendered frame is what that frame cost (idle frames say nothing).
    if (!adaptive) governor = null;
    else if (governor === null)
      governor = new QualityGovernor(ladder.length, Math.max(0, ladder.indexOf(scene.quality)));
    else if (renderedLast) {
      const level = governor.sample(wallTime, wallDt * 1000);
      if (level !== null) scene.setQuality(ladder[level]!);
    }
    renderedLast = rendered;
    const speed = core.state().speed;
    if (core.mode === 'drive') drive.update(speed, wallDt);
    evolve.update(wallDt);
    panel.update(wallDt);
    const t2 = performance.now();
    core.frames.record(t2 - t0);
    core.viewWork.record(t2 - t0);
    for (const cb of frameCallbacks) cb();
  };
  const loop = startFrameLoop((wallTime, wallDt) => {
    try {
      frame(wallTime, wallDt);
    } catch (error) {
      loop.stop(); // one clear message, not an error per frame
      showError(error);
    }
  });

  startSimTimer(core, (error) => {
    loop.stop();
    showError(error);
  });
  core.play();
}

function showError(error: unknown): void {
  const el = document.getElementById('error');
  const message = error instanceof Error ? error.message : String(error);
  if (el) {
    el.textContent = `The app stopped:\n${message}`;
    el.hidden = false;
  }
  console.error(error);
}

start().catch(showError);
