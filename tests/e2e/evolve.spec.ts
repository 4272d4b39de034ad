/**
 * Evolve mode against the built site: a tiny run (population 8, 1 s episodes, one worker, the
 * form's default recipe 'ours', named explicitly so that `cli train --recipe` can match it) advances
 * generations, the plots gain points, the champion replay runs; the champion file the page offers
 * for download is byte for byte what `cli train` writes for the same settings; a reload during a
 * run offers to resume and resumes at the saved generation.
 *
 * Byte for byte across engines needs core and sim to compute every transcendental function with
 * src/core/math/det-math.ts (the page's own Math.* differs from Node's on a few per cent of
 * arguments: Chromium 156 vs Node 20); the annotation counts those differences. One run serves
 * both the page checks and the byte-for-byte comparison (a second, identical run only repeated it).
 */
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { expect, test, type Download, type Page } from '@playwright/test';
import type { EvolutionRequest } from '../../src/app/test-hook';
import { expectNoErrors, openApp, state, storedRecord, watchErrors } from './helpers';

const run = promisify(execFile);

/** Math results that differ between this Node and the page's engine (out of a fixed probe set). */
const mathProbe = (): number[] => {
  const out: number[] = [];
  for (let i = 1; i <= 400; i++) {
    const x = i * 0.0173 - 3.1;
    out.push(Math.exp(x), Math.sin(x * 7), Math.cos(x * 7), Math.atan2(x, 0.7), Math.log(i * 0.37), (i * 0.01) ** 2.7);
  }
  return out;
};
async function mathDifferences(page: Page): Promise<number> {
  const theirs = await page.evaluate(mathProbe);
  return mathProbe().filter((v, i) => v !== theirs[i]).length;
}

function cliTrain(out: string): Promise<unknown> {
  return run(
    'npx',
    [
      'tsx',
      'src/cli/main.ts',
      'train',
      '--task',
      RUN.task,
      '--recipe',
      RUN.recipe!,
      '--population',
      String(RUN.population),
      '--generations',
      String(RUN.generations),
      '--seed',
      String(RUN.seed),
      '--seconds',
      String(RUN.seconds),
      '--workers',
      '0',
      '--out',
      out,
    ],
    { cwd: process.cwd(), timeout: 200_000 },
  );
}
const RUN: EvolutionRequest = {
  task: 'walk',
  recipe: 'ours',
  population: 8,
  generations: 3,
  seed: 7,
  workers: 1,
  seconds: 1,
};

/** Waits until the hook reports at least `n` finished generations. */
async function untilGeneration(page: Page, n: number, timeout = 150_000): Promise<void> {
  await page.waitForFunction((n) => (window.__spider!.state().generation ?? -1) >= n, n, { timeout, polling: 250 });
}

test('a small run advances, plots its generations, replays its champion, and gives the cli train champion file byte for byte', async ({
  page,
}, testInfo) => {
  test.setTimeout(240_000);
  const errors = watchErrors(page);
  // The CLI run (serial, in this process's machine) starts now and is compared at the end.
  const dir = mkdtempSync(join(tmpdir(), 'spider-e2e-'));
  const out = join(dir, 'champion.json');
  const cli = cliTrain(out);

  await openApp(page, '/?quality=low');
  // The form starts on our recipe and its first stage's walk episode length.
  await expect(page.locator('#evolve-recipe')).toHaveValue('ours');
  await expect(page.locator('#evolve-seconds')).toHaveValue('30');
  const started = await page.evaluate((r) => window.__spider!.startEvolution(r), RUN);
  expect(started.mode).toBe('evolve');
  expect(started.evolution!.status).toBe('running');
  await expect(page.locator('#evolve-panel')).toBeVisible();
  await expect(page.locator('#evolve-recipe')).toBeDisabled();

  await untilGeneration(page, 2);
  const s = await state(page);
  expect(s.bestFitness).not.toBeNull();
  expect(s.evolution!.plotPoints.fitness).toBeGreaterThanOrEqual(2);
  expect(s.evolution!.plotPoints.species).toBeGreaterThanOrEqual(2);
  // uPlot drew the series: its canvases exist and the legend lists best/mean/median.
  await expect(page.locator('#plot-fitness canvas')).toHaveCount(1);
  await expect(page.locator('#plot-fitness')).toContainText('median');
  await expect(page.locator('#plot-species canvas')).toHaveCount(1);

  // The champion replay runs in the 3D view: its clock moves.
  expect(s.evolution!.replay).not.toBeNull();
  expect(s.controller).toMatch(/^champion g\d+$/);
  const t0 = s.evolution!.replay!.time;
  await page.waitForFunction((t0) => window.__spider!.state().evolution!.replay!.time > t0 + 0.1, t0, {
    timeout: 60_000,
  });
  await expect(page.locator('#replay-label')).toContainText('fitness');
  // The substrate view shows the champion with its connection count.
  await expect(page.locator('#substrate-view canvas')).toHaveAttribute('data-connections', /^\d+$/);
  await page.screenshot({ path: testInfo.outputPath('evolve.png') });
  // Seen running: paused until the exports (the video plays it again, the strip steps it), so that
  // the CPU goes to the run's worker and the cli run rather than to software WebGL.
  await page.evaluate(() => window.__spider!.pause());

  await page.waitForFunction(() => window.__spider!.state().evolution!.status === 'done', undefined, {
    timeout: 150_000,
    polling: 250,
  });
  const done = await state(page);
  expect(done.generation).toBe(RUN.generations);

  // What the page offers for download.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-champion')]);
  const downloaded = readFileSync((await download.path())!, 'utf8');
  expect(downloaded).toBe(await page.evaluate(() => window.__spider!.championFile()));
  // The same champion file as cli train's, byte for byte (ids, genes, settings, generation,
  // provenance, numbers); checked before the exports, so that one of them failing cannot hide it.
  await cli;
  const cliText = readFileSync(out, 'utf8');
  const differs = await mathDifferences(page);
  testInfo.annotations.push({
    type: 'champion',
    description: `${cliText.length} bytes, best fitness ${done.bestFitness}; byte-identical to cli train: ${downloaded === cliText}; native Math.* differences between the engines: ${differs}/2400`,
  });
  expect(downloaded).toBe(cliText);

  // Pictures to keep: the plots as PNG and CSV, and an image strip of the champion's run.
  const grab = async (selector: string, count = 1): Promise<{ name: string; bytes: Buffer }[]> => {
    const got: { name: string; bytes: Buffer }[] = [];
    const listener = async (d: Download): Promise<void> => {
      got.push({ name: d.suggestedFilename(), bytes: readFileSync((await d.path())!) });
    };
    page.on('download', listener);
    await page.click(selector);
    await expect.poll(() => got.length, { timeout: 120_000 }).toBe(count);
    page.off('download', listener);
    return got;
  };
  const csv = await grab('#export-plots-csv', 2);
  expect(csv.map((d) => d.name).sort()).toEqual([
    expect.stringMatching(/-fitness\.csv$/),
    expect.stringMatching(/-species\.csv$/),
  ]);
  const fitnessCsv = csv
    .find((d) => d.name.endsWith('-fitness.csv'))!
    .bytes.toString('utf8')
    .trim()
    .split('\n');
  expect(fitnessCsv[0]).toBe('generation,best,mean,median');
  expect(fitnessCsv).toHaveLength(1 + RUN.generations);
  const PNG = Buffer.from([0x89, 0x50, 0x4e, 0x47]);
  const [plotsPng] = await grab('#export-plots-png');
  expect(plotsPng!.bytes.subarray(0, 4)).toEqual(PNG);
  const [strip] = await grab('#export-strip');
  expect(strip!.name).toMatch(/-strip\.png$/);
  expect(strip!.bytes.subarray(0, 4)).toEqual(PNG);
  expect(strip!.bytes.length).toBeGreaterThan(10_000);
  // A short WebM of the replay (canvas.captureStream + MediaRecorder): an EBML header.
  const [video] = await grab('#export-video');
  expect(video!.name).toMatch(/\.webm$/);
  expect(video!.bytes.subarray(0, 4)).toEqual(Buffer.from([0x1a, 0x45, 0xdf, 0xa3]));

  expectNoErrors(errors);
});

test('a reload during a run offers to resume, and resumes at the saved generation', async ({ page }) => {
  test.setTimeout(240_000);
  const errors = watchErrors(page);
  await openApp(page, '/?quality=low');
  await page.evaluate((r) => window.__spider!.startEvolution(r), { ...RUN, generations: 6, seed: 11 });
  await page.evaluate(() => window.__spider!.pause()); // the 3D view is not looked at here: the CPU goes to the run
  await untilGeneration(page, 1);
  const before = await state(page);
  const savedAt = before.generation!;
  // Autosave happens right after each generation: wait until that write has committed.
  await expect
    .poll(
      async () => ((await storedRecord(page, 'run', 'current')) as { generation?: number } | undefined)?.generation,
      {
        timeout: 60_000,
      },
    )
    .toBeGreaterThanOrEqual(savedAt);

  await page.reload();
  await page.waitForFunction(() => window.__spider?.state().evolution?.resumeOffer != null, undefined, {
    timeout: 60_000,
  });
  const offered = await state(page);
  expect(offered.mode).toBe('evolve');
  expect(offered.evolution!.status).toBe('idle');
  // The offer is for a generation that was saved (the run may have finished one more before the reload).
  const at = offered.evolution!.resumeOffer!.generation;
  expect(at).toBeGreaterThanOrEqual(savedAt);
  await expect(page.locator('#resume-offer')).toBeVisible();
  await expect(page.locator('#resume-offer')).toContainText(`generation ${at}`);

  await page.evaluate(() => window.__spider!.pause());
  await page.click('#resume-saved');
  await page.waitForFunction(() => window.__spider!.state().evolution!.status === 'running', undefined, {
    timeout: 30_000,
  });
  const resumed = await state(page);
  expect(resumed.generation).toBe(at);
  expect(resumed.evolution!.plotPoints.fitness).toBe(at);
  await untilGeneration(page, at + 1);
  expect((await state(page)).evolution!.error).toBeNull();
  await page.evaluate(() => window.__spider!.evolution('reset'));
  expectNoErrors(errors);
});
