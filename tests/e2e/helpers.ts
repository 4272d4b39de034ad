/** Shared by the e2e specs: open the built app, collect errors, read the hook's state. */
import { expect, type Page } from '@playwright/test';
import type { HookState } from '../../src/app/test-hook';

/** Collects console errors and uncaught exceptions from the moment the page opens. */
export function watchErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  return errors;
}

export async function openApp(page: Page, path = '/'): Promise<void> {
  await page.goto(path);
  await page.waitForFunction(() => window.__spider !== undefined, undefined, { timeout: 60_000 });
  await page.evaluate(() => window.__spider!.frames(3));
}

export const state = (page: Page): Promise<HookState> => page.evaluate(() => window.__spider!.state());

/** Waits (frame by frame, in the page) until the simulation clock has passed `t`; returns that state. */
export function untilSimTime(page: Page, t: number, timeoutMs = 90_000): Promise<HookState> {
  return page.evaluate(
    async ({ t, timeoutMs }) => {
      const h = window.__spider!;
      const end = performance.now() + timeoutMs;
      for (;;) {
        const s = await h.frames(1);
        if (s.simTime >= t) return s;
        if (performance.now() > end) throw new Error(`simulation time stuck at ${s.simTime} (waiting for ${t})`);
      }
    },
    { t, timeoutMs },
  );
}

/**
 * A record of the app's IndexedDB database ('spider-evolution', src/app/storage/run-store.ts), or
 * undefined while there is none; never creates the database (that would skip the app's upgrade).
 */
export function storedRecord(page: Page, store: 'run' | 'genomes', key: string): Promise<unknown> {
  return page.evaluate(
    ({ store, key }) =>
      new Promise<unknown>((resolve, reject) => {
        const open = indexedDB.open('spider-evolution');
        open.onupgradeneeded = () => open.transaction!.abort(); // not made yet: leave it to the app
        open.onerror = () => resolve(undefined);
        open.onsuccess = () => {
          const db = open.result;
          if (!db.objectStoreNames.contains(store)) {
            db.close();
            resolve(undefined);
            return;
          }
          const get = db.transaction(store, 'readonly').objectStore(store).get(key);
          get.onsuccess = () => {
            db.close();
            resolve(get.result);
          };
          get.onerror = () => {
            db.close();
            reject(get.error);
          };
        };
      }),
    { store, key },
  );
}

export function expectNoErrors(errors: string[]): void {
  expect(errors).toEqual([]);
}

/**
 * The canvas read back once through a small 2D canvas: its size, the spread of its brightness and
 * how many colours it has (a blank or single-colour canvas has std ≈ 0 and a handful); null if absent.
 */
export function canvasPixels(
  page: Page,
  selector = '#stage canvas',
): Promise<{ width: number; height: number; std: number; colours: number } | null> {
  return page.evaluate((sel) => {
    const gl = document.querySelector<HTMLCanvasElement>(sel);
    if (!gl) return null;
    const c = document.createElement('canvas');
    c.width = 160;
    c.height = 90;
    const g = c.getContext('2d')!;
    g.drawImage(gl, 0, 0, c.width, c.height);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let sum = 0;
    let sum2 = 0;
    const colours = new Set<number>();
    const n = d.length / 4;
    for (let i = 0; i < d.length; i += 4) {
      const y = 0.299 * d[i]! + 0.587 * d[i + 1]! + 0.114 * d[i + 2]!;
      sum += y;
      sum2 += y * y;
      colours.add((d[i]! >> 3) * 1024 + (d[i + 1]! >> 3) * 32 + (d[i + 2]! >> 3));
    }
    const mean = sum / n;
    return { width: gl.width, height: gl.height, std: Math.sqrt(sum2 / n - mean * mean), colours: colours.size };
  }, selector);
}
