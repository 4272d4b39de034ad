/**
 * Genomes in and out of the built app: a genome file chosen in the file input shows its
 * connection count in the substrate view; a corrupt file shows an error and changes nothing; a
 * share link opened in a new page yields the same genome file, byte for byte.
 */
import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { expectNoErrors, openApp, state, storedRecord, watchErrors } from './helpers';

const fixture = (name: string): string => new URL(`../fixtures/thesis/${name}`, import.meta.url).pathname;
const INPUT = 'input[data-role="genome-file-input"]';
const SUBSTRATE = '#substrate-view canvas[data-view="substrate"]';

test('a loaded genome shows its connection count; a corrupt file shows an error and changes nothing', async ({
  page,
}) => {
  const errors = watchErrors(page);
  await openApp(page, '/?quality=low');
  await page.evaluate(() => window.__spider!.pause()); // the spider is not looked at here: no physics, no redraws
  await page.evaluate(() => window.__spider!.setMode('evolve'));
  await expect(page.locator('#genome-panel')).toBeVisible();

  // The thesis's walking champion: MultiNEAT genome text with its substrate file.
  await page.setInputFiles(INPUT, [fixture('WalkingChampion.genome'), fixture('WalkingChampion.substrate')]);
  await expect(page.locator('#genome-message')).toContainText('Loaded WalkingChampion.genome');
  const loaded = await state(page);
  expect(loaded.genome).not.toBeNull();
  const connections = loaded.genome!.connections;
  expect(connections).toBeGreaterThan(1000);
  await expect(page.locator(SUBSTRATE)).toHaveAttribute('data-connections', String(connections));
  await expect(page.locator('#genome-summary')).toContainText(`${connections} connections`);
  const text = await page.evaluate(() => window.__spider!.genomeText());

  // A truncated genome file: an error naming the file, and the selection stays as it was.
  const good = await page.evaluate(() => window.__spider!.genomeText()!);
  await page.setInputFiles(INPUT, {
    name: 'broken.json',
    mimeType: 'application/json',
    buffer: Buffer.from(good.slice(0, Math.floor(good.length / 2))),
  });
  await expect(page.locator('#genome-message')).toHaveClass(/error/);
  await expect(page.locator('#genome-message')).toContainText('broken.json');
  const after = await state(page);
  expect(after.genome).toEqual(loaded.genome);
  expect(await page.evaluate(() => window.__spider!.genomeText())).toBe(text);
  await expect(page.locator(SUBSTRATE)).toHaveAttribute('data-connections', String(connections));

  // Through the hook: a bad genome returns the message and changes nothing; a good one 'ok'.
  const bad = await page.evaluate(() =>
    window.__spider!.loadGenome('{"format":"spider-evolution/genome","version":1}'),
  );
  expect(bad).not.toBe('ok');
  expect(bad).toMatch(/genome/);
  expect((await state(page)).genome).toEqual(loaded.genome);
  expect(await page.evaluate((t) => window.__spider!.loadGenome(t), text!)).toBe('ok');
  expectNoErrors(errors);
});

test('a share link opened in a new page yields the same genome', async ({ page, context }) => {
  const errors = watchErrors(page);
  await openApp(page, '/?quality=low');
  await page.evaluate(() => window.__spider!.pause()); // the spider is not looked at here: no physics, no redraws
  const text = readFileSync(fixture('StandingChampion.genome'), 'utf8');
  await page.setInputFiles(INPUT, [fixture('StandingChampion.genome'), fixture('StandingChampion.substrate')]);
  await page.waitForFunction(() => window.__spider!.state().genome != null);
  expect(text.length).toBeGreaterThan(0);
  const original = await page.evaluate(() => window.__spider!.genomeText());
  const link = await page.evaluate(() => window.__spider!.shareLink());
  expect(link).toMatch(/#g1=/);
  const a = await state(page);
  await page.close(); // one app page at a time on this shared machine

  const other = await context.newPage();
  const otherErrors = watchErrors(other);
  await other.goto(link!);
  await other.waitForFunction(() => window.__spider?.state().genome != null, undefined, { timeout: 60_000 });
  expect(await other.evaluate(() => window.__spider!.genomeText())).toBe(original);
  const b = await other.evaluate(() => window.__spider!.state());
  expect(b.genome!.connections).toBe(a.genome!.connections);
  expect(b.genome!.source).toBe('share link');
  expectNoErrors(errors);
  expectNoErrors(otherErrors);
});

test('a loaded genome can drive a slot, is kept for the next visit, and the bundled one comes back on request', async ({
  page,
}) => {
  const errors = watchErrors(page);
  await openApp(page, '/?quality=low');
  await page.evaluate(() => window.__spider!.pause()); // the spider is not looked at here: no physics, no redraws
  const bundledLabel = (await state(page)).drive!.slots.stand!.label;
  await page.setInputFiles(INPUT, [fixture('StandingChampion.genome'), fixture('StandingChampion.substrate')]);
  await page.waitForFunction(() => window.__spider!.state().genome != null);
  await page.click('#assign-stand');
  const s = await state(page);
  expect(s.drive!.slots.stand).toMatchObject({ origin: 'loaded', label: 'StandingChampion.genome' });
  expect(s.drive!.slots.stand!.connections).toBe(s.genome!.connections);
  await expect(page.locator('#hud-flash')).toContainText('now drives the stand slot');

  // the slot is kept in IndexedDB: wait until that write has committed
  await expect
    .poll(async () => ((await storedRecord(page, 'genomes', 'stand')) as { name?: string } | undefined)?.name, {
      timeout: 60_000,
    })
    .toBe('stand');
  await page.reload();
  await page.waitForFunction(() => window.__spider?.state().drive?.slots.stand?.origin === 'loaded', undefined, {
    timeout: 60_000,
  });
  expect((await state(page)).drive!.slots.stand!.label).toMatch(/^saved stand genome/);

  await page.click('#assign-bundled');
  expect((await state(page)).drive!.slots.stand!.label).toBe(bundledLabel);
  expectNoErrors(errors);
});
