/**
 * `window.__spider`: a small typed handle for tests and scripts (Playwright, benchmarks), so they
 * assert on the simulation's state instead of on pixels. Every call goes through the same AppCore
 * the panel uses.
 */
import type { AppCore, AppState, PerfState } from './app-core';

export interface SpiderHook {
  /** Snapshot: { mode, controller, simTime, sternum: { x, y, z }, speed, ... } (plain JSON). */
  state(): AppState;
  /** Frame work time and frame interval statistics (last ≤ 600 frames) and the real-time factor. */
  perf(): PerfState;
  /** Names setController accepts in the current mode. */
  controllers(): string[];
  setController(name: string): AppState;
  play(): AppState;
  pause(): AppState;
  /** Pauses, then runs n control steps synchronously (default 1). */
  step(n?: number): AppState;
  /** Fresh spider, same controller; keeps playing if it was. */
  reset(): AppState;
  /** Play speed, clamped to 0.25..8. */
  setSpeed(factor: number): AppState;
  /** Resolves after the next n rendered frames (so a test can wait for drawing, not for time). */
  frames(n?: number): Promise<AppState>;
}

declare global {
  interface Window {
    __spider?: SpiderHook;
  }
}

/** `onFrame` registers a callback run once after each rendered frame. */
export function createTestHook(core: AppCore, onFrame: (callback: () => void) => void): SpiderHook {
  const waiting: { left: number; resolve: (s: AppState) => void }[] = [];
  onFrame(() => {
    for (let i = waiting.length - 1; i >= 0; i--) {
      const w = waiting[i]!;
      if (--w.left <= 0) {
        waiting.splice(i, 1);
        w.resolve(core.state());
      }
    }
  });
  return {
    state: () => core.state(),
    perf: () => core.perf(),
    controllers: () => [...core.controllerNames],
    setController(name) {
      core.setController(name);
      return core.state();
    },
    play() {
      core.play();
      return core.state();
    },
    pause() {
      core.pause();
      return core.state();
    },
    step(n = 1) {
      core.step(n);
      return core.state();
    },
    reset() {
      core.reset();
      return core.state();
    },
    setSpeed(factor) {
      core.setSpeed(factor);
      return core.state();
    },
    frames(n = 1) {
      return new Promise((resolve) => waiting.push({ left: Math.max(1, Math.floor(n)), resolve }));
    },
  };
}

export function installTestHook(hook: SpiderHook): void {
  window.__spider = hook;
}
