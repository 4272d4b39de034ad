/**
 * Evolve mode's population view against the built site: while a seeded short run evaluates its
 * generation, ghosts of the evaluations streamed from the Web Workers appear, move (their poses
 * change between two reads of the hook) and carry labels with genome id, species and running
 * score; "show population" off, and leaving evolve mode, take them away (and the stream stops).
 */
import { expect, test, type Page } from '@playwright/test';
import type { EvolutionRequest, HookState } from '../../src/app/test-hook';
import { expectNoErrors, openApp, state, watchErrors } from './helpers';

// 3-s episodes on 2 workers: each evaluation streams for a few wall seconds, long enough to watch.
const RUN: EvolutionRequest = {
  task: 'walk',
  recipe: 'thesis',
  population: 8,
  generations: 8,
  seed: 3,
  workers: 2,
  seconds: 3,
};

/** Clicks the toggle in the page (no wait for stable frames: on a loaded machine they are seconds apart). */
const toggle = (page: Page): Promise<void> =>
  page.evaluate(() => document.querySelector<HTMLInputElement>('#evolve-show-population')!.click());

type Lanes = NonNullable<NonNullable<HookState['evolution']>['population']>['lanes'];
const lanesOf = (s: HookState): Lanes => s.evolution?.population?.lanes ?? [];

/**
 * Two reads of the hook a moment apart (its state blends the latest streamed frames at the instant
 * it is read, whether or not a frame was drawn) until one ghost, the same genome still running,
 * has moved on. On a loaded machine frames may be seconds apart, so this polls instead of waiting for frames.
 */
async function aGhostMoves(page: Page): Promise<{ before: Lanes[number]; after: Lanes[number] }> {
  return page.evaluate(async () => {
    const h = window.__spider!;
    const pause = (ms: number) => new Promise((r) => setTimeout(r, ms));
    for (let tries = 0; tries < 300; tries++) {
      const a = h.state().evolution?.population?.lanes ?? [];
      await pause(400);
      const b = h.state().evolution?.population?.lanes ?? [];
      for (const before of a) {
        const after = b.find((l) => l.id === before.id && l.trial === before.trial);
        if (!after || before.done) continue;
        const moved =
          after.time > before.time &&
          (after.sternum.x !== before.sternum.x ||
            after.sternum.y !== before.sternum.y ||
            after.sternum.z !== before.sternum.z);
        if (moved) return { before, after };
      }
    }
    throw new Error('no ghost moved between two reads');
  });
}

test('a short run shows live population spiders moving, with their labels, and hides them on request', async ({
  page,
}, testInfo) => {
  test.setTimeout(300_000);
  const errors = watchErrors(page);
  await openApp(page, '/?quality=low');
  await expect(page.locator('#evolve-show-population')).toBeChecked();
  await page.evaluate((r) => window.__spider!.startEvolution(r), RUN);
  expect((await state(page)).evolution!.population!.shown).toBe(true);

  // Ghosts appear while generation 0 is evaluated, and move.
  await page.waitForFunction(() => (window.__spider!.state().evolution?.population?.lanes.length ?? 0) > 0, undefined, {
    timeout: 90_000,
    polling: 100,
  });
  const { before, after } = await aGhostMoves(page);
  expect(after.id).toBe(before.id);
  expect(after.label).toMatch(new RegExp(`^#${before.id} · sp \\d+ · `));
  // Up to 8 lanes, each a different genome, at its own place.
  const s = await state(page);
  const lanes = lanesOf(s);
  expect(lanes.length).toBeGreaterThan(0);
  expect(lanes.length).toBeLessThanOrEqual(8);
  expect(new Set(lanes.map((l) => l.id)).size).toBe(lanes.length);
  expect(lanes.every((l) => l.species !== null)).toBe(true);
  // The labels are on the page, over the 3D view.
  const label = page.locator('#population-labels .population-label:visible').first();
  await expect(label).toHaveText(/^#\d+ · sp \d+ · /, { timeout: 90_000 });
  await page.screenshot({ path: testInfo.outputPath('population.png') });

  // Off: the ghosts and labels go; on again: they come back while the run evaluates.
  expect((await state(page)).evolution!.status).toBe('running');
  await toggle(page);
  await expect(page.locator('#evolve-show-population')).not.toBeChecked();
  const off = await state(page);
  expect(off.evolution!.population).toEqual({ shown: false, lanes: [] });
  await expect(page.locator('#population-labels')).toHaveCount(0);
  await toggle(page);
  await expect(page.locator('#evolve-show-population')).toBeChecked();
  // (the next evaluation a worker starts streams again; the run has generations to go)
  await page.waitForFunction(() => (window.__spider!.state().evolution?.population?.lanes.length ?? 0) > 0, undefined, {
    timeout: 90_000,
    polling: 100,
  });

  // Leaving evolve mode disposes them (and stops the stream); then the run is dropped.
  await page.evaluate(() => window.__spider!.setMode('drive'));
  expect((await state(page)).evolution!.population!.shown).toBe(false);
  await expect(page.locator('#population-labels')).toHaveCount(0);
  await page.evaluate(() => window.__spider!.evolution('reset'));
  expectNoErrors(errors);
});
