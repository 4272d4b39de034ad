/**
 * A run until a walker, resumed from an autosave whose champion passes the walk bar: the page
 * judges that champion (a 60-s replay in a Web Worker), says so, and with one click puts the
 * walker into drive mode's walk slot; another click brings the bundled walker back. The autosave
 * (tests/e2e/walker-autosave.ts) holds a run whose champion so far is the bundled walker.
 */
import { execFile } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { promisify } from 'node:util';
import { expect, test } from '@playwright/test';
import { expectNoErrors, openApp, state, watchErrors } from './helpers';

const read = (path: string): string => readFileSync(new URL(`../../${path}`, import.meta.url), 'utf8');

async function passingAutosave(): Promise<unknown> {
  const { stdout } = await promisify(execFile)('npx', ['tsx', 'tests/e2e/walker-autosave.ts'], {
    cwd: process.cwd(),
    maxBuffer: 64 * 1024 * 1024,
  });
  return JSON.parse(stdout);
}

test('a resumed run whose champion passes the walk bar offers the walker to drive mode', async ({ page }, testInfo) => {
  test.setTimeout(600_000); // a 60-s replay in one worker on a loaded machine: a limit, not a timed assertion
  const errors = watchErrors(page);
  await openApp(page, '/?quality=low');
  const record = await passingAutosave();
  await page.evaluate(
    (rec) =>
      new Promise<void>((done, fail) => {
        const open = indexedDB.open('spider-evolution', 1);
        open.onupgradeneeded = () => {
          const db = open.result;
          if (!db.objectStoreNames.contains('run')) db.createObjectStore('run');
          if (!db.objectStoreNames.contains('genomes')) db.createObjectStore('genomes', { keyPath: 'name' });
        };
        open.onerror = () => fail(open.error);
        open.onsuccess = () => {
          const tx = open.result.transaction('run', 'readwrite');
          tx.objectStore('run').put(rec, 'current');
          tx.oncomplete = () => done();
          tx.onerror = () => fail(tx.error);
        };
      }),
    record,
  );
  await page.reload();
  await page.waitForFunction(() => window.__spider?.state().evolution?.resumeOffer != null, undefined, {
    timeout: 60_000,
  });
  // The 3D view is not looked at while the walker is judged: its CPU goes to the judging worker.
  await page.evaluate(() => window.__spider!.pause());
  await page.click('#resume-saved');
  await page.waitForFunction(() => window.__spider!.state().evolution!.walker?.passed === true, undefined, {
    timeout: 540_000,
    polling: 500,
  });
  const s = await state(page);
  expect(s.evolution!.status).toBe('done');
  expect(s.generation).toBe(0); // nothing evaluated: the champion so far was already the walker
  expect(s.evolution!.walker).toMatchObject({ passed: true, generation: 0, offered: true });
  const recorded = JSON.parse(read('training/runs/walk-r9.replay60.json'));
  expect(s.evolution!.walker!.distance_15s).toBeCloseTo(recorded.distance_z_at_15s, 6);
  expect(s.evolution!.walker!.distance_60s).toBeCloseTo(recorded.distance_z, 6);
  await expect(page.locator('#walker-progress')).toContainText('A walker!');
  await page.screenshot({ path: testInfo.outputPath('walker-offer.png') });
  await expect(page.locator('#evolve-status')).toContainText("a walker: generation 0's champion passes the walk bar");

  expect(s.drive!.slots.walk!.origin).toBe('bundled');
  await page.click('#drive-walker');
  const driven = await state(page);
  expect(driven.drive!.slots.walk).toMatchObject({ origin: 'loaded', label: 'walker of generation 0' });
  await page.click('#bundled-walker');
  expect((await state(page)).drive!.slots.walk!.origin).toBe('bundled');
  expectNoErrors(errors);
});
