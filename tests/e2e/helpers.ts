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

export function expectNoErrors(errors: string[]): void {
  expect(errors).toEqual([]);
}
