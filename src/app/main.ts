/**
 * Browser entry point: builds the sandbox session, the 3D scene, the panel and the test hook, and
 * runs the frame loop. Each frame: the fixed-step loop catches the simulation up with wall time,
 * then the scene draws whatever poses the simulation has now.
 */
import './style.css';
import { AppCore } from './app-core';
import { startFrameLoop } from './frame-loop';
import { createPanel } from './panel';
import { createSandboxSession } from './sandbox-session';
import { createSpiderScene } from './scene/spider-scene';
import { createTestHook, installTestHook } from './test-hook';

function start(): void {
  const container = document.getElementById('stage');
  if (!container) throw new Error('index.html has no #stage element');

  const sandbox = createSandboxSession();
  const core = new AppCore('sandbox', sandbox.session, { now: () => performance.now() });
  const scene = createSpiderScene(container, sandbox.bodies);
  const panel = createPanel(core, {
    getFollow: () => scene.camera.follow,
    setFollow: (on) => {
      scene.camera.follow = on;
    },
  });

  const frameCallbacks: (() => void)[] = [];
  installTestHook(createTestHook(core, (cb) => frameCallbacks.push(cb)));

  const poses = new Float64Array(core.current.bodyCount * 7);
  let restarts = core.restarts;
  let lastDrawnTime = Number.NaN;
  const frame = (wallTime: number, wallDt: number): void => {
    const t0 = performance.now();
    core.frame(wallTime, wallDt);
    const restarted = core.restarts !== restarts;
    if (restarted) {
      restarts = core.restarts; // reset or a new session: snap the camera back to the spider
      scene.jumpTo(core.sternum);
    }
    // Any step (played, single-stepped, from the test hook) moves the clock: then redraw.
    const simTime = core.current.time;
    const simChanged = restarted || simTime !== lastDrawnTime;
    lastDrawnTime = simTime;
    if (simChanged) core.current.readBodyPoses(poses);
    scene.draw(poses, core.sternum, wallDt, simChanged);
    panel.update(wallDt);
    core.frames.record(performance.now() - t0);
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

try {
  start();
} catch (error) {
  showError(error);
}
