/**
 * Drive mode with real key presses: Arrow Up walks, Arrow Down stands, R resets, Left/Right held
 * turn the heading command (the HUD's heading read-out and trail follow). Times are simulated seconds: between key presses the test pauses
 * the clock and steps the simulation through the hook, so the trajectory does not depend on how
 * fast this (loaded, software-rendered) machine draws frames.
 *
 * The walk and stand slots hold the bundled champions (public/genomes/*.json) when they exist,
 * otherwise the scripted stand-ins (sine gait, rest pose); the test reports which and holds both
 * to the same bar.
 */
import { expect, test } from '@playwright/test';
import { expectNoErrors, openApp, state, watchErrors } from './helpers';

test('Arrow Up walks ≥ 2 units along +z in 5 s; Arrow Down brings the speed below 0.1 within 2 s', async ({
  page,
}, testInfo) => {
  const errors = watchErrors(page);
  await openApp(page, '/?quality=low');
  const s = await state(page);
  expect(s.mode).toBe('drive');
  expect(s.controller).toBe('stand');
  const slots = s.drive!.slots;
  testInfo.annotations.push({ type: 'slots', description: `walk: ${slots.walk!.label}; stand: ${slots.stand!.label}` });

  // The 1 s preparation and half a second of standing, then real key presses.
  await page.evaluate(() => window.__spider!.step(90));
  await page.locator('#stage canvas').click(); // focus the page, as a user would
  await page.keyboard.press('ArrowUp');
  const atWalk = await state(page);
  expect(atWalk.controller).toBe('walk');
  const walked = await page.evaluate(() => window.__spider!.step(300)); // 5 simulated seconds
  const dz = walked.sternum.z - atWalk.sternum.z;
  testInfo.annotations.push({
    type: 'walk',
    description: `dz ${dz.toFixed(2)} in ${(walked.simTime - atWalk.simTime).toFixed(2)} s`,
  });
  expect(dz).toBeGreaterThanOrEqual(2);
  expect(walked.health).toBeNull();

  await page.keyboard.press('ArrowDown');
  const atStand = await state(page);
  expect(atStand.controller).toBe('stand');
  // Step by step: the first simulated time after the switch at which the speed read-out is < 0.1.
  const stopped = await page.evaluate((t0) => {
    const h = window.__spider!;
    for (;;) {
      const s = h.step(1);
      if (s.speed < 0.1 || s.simTime - t0 > 4) return { after: s.simTime - t0, speed: s.speed };
    }
  }, atStand.simTime);
  testInfo.annotations.push({
    type: 'stop',
    description: `speed ${stopped.speed.toFixed(3)} after ${stopped.after.toFixed(2)} s`,
  });
  expect(stopped.speed).toBeLessThan(0.1);
  expect(stopped.after).toBeLessThanOrEqual(2);

  const end = await state(page);
  expect(end.drive!.switches).toBe(2);
  await expect(page.locator('#hud-controller')).toContainText('stand');
  expectNoErrors(errors);
});

test('the HUD shows the keys; a tap of Left keeps standing; Space stands; R resets', async ({ page }) => {
  const errors = watchErrors(page);
  await openApp(page, '/?quality=low');
  await expect(page.locator('#drive-hud')).toBeVisible();
  await expect(page.locator('.hud-legend')).toContainText('walk');
  await expect(page.locator('.hud-legend')).toContainText('reset');
  await page.evaluate(() => window.__spider!.step(70));
  await page.evaluate(() => window.__spider!.play());

  await expect(page.locator('.hud-legend')).toContainText('turn while held');
  await page.keyboard.press('ArrowLeft');
  expect((await state(page)).controller).toBe('stand');

  await page.keyboard.press('ArrowUp');
  expect((await state(page)).controller).toBe('walk');
  await page.keyboard.press(' ');
  expect((await state(page)).controller).toBe('stand');

  const before = (await state(page)).simTime;
  expect(before).toBeGreaterThan(1);
  await page.keyboard.press('r');
  const after = await state(page);
  expect(after.simTime).toBeLessThan(before);
  expect(after.drive!.switches).toBe(0);
  await expect(page.locator('#hud-speed')).toContainText('/s');
  expectNoErrors(errors);
});

test('the switching experiment runs live in drive mode and reports response times beside the thesis', async ({
  page,
}) => {
  const errors = watchErrors(page);
  await openApp(page, '/?quality=low');
  await page.evaluate(() => window.__spider!.runExperiment(1)); // one walk→stand and one stand→walk switch
  let s = await state(page);
  expect(s.mode).toBe('drive');
  expect(s.drive!.experiment!.running).toBe(true);
  // 1 s preparation + walk, stand, walk phases of 5 s, stepped synchronously.
  s = await page.evaluate(() => window.__spider!.step(60 + 900));
  expect(s.drive!.experiment!.running).toBe(false);
  expect(s.drive!.experiment!.lines).toHaveLength(4);
  await page.evaluate(() => window.__spider!.frames(3));
  await expect(page.locator('#experiment-result')).toContainText('walk→stand at 1');
  await expect(page.locator('#experiment-result')).toContainText('thesis 0.65 s');
  // Any drive key goes back to driving.
  await page.locator('#stage canvas').click();
  await page.keyboard.press('ArrowUp');
  expect((await state(page)).controller).toMatch(/^(stand|walk)$/);
  expectNoErrors(errors);
});

test('the course button drives the square live: the pilot walks, the trail draws the course, any key ends it', async ({
  page,
}) => {
  const errors = watchErrors(page);
  await openApp(page, '/?quality=low');
  const trail0 = await page.locator('#hud-trail').evaluate((c: HTMLCanvasElement) => c.toDataURL());
  await page.locator('#run-course').click();
  let s = await state(page);
  expect(s.mode).toBe('drive');
  expect(s.drive!.course).toMatchObject({ running: true, reached: 0, waypoints: 4 });
  s = await page.evaluate(() => window.__spider!.step(60 + 300)); // the preparation second and 5 s of the course
  expect(s.controller).toMatch(/^(walk|steer|turn-left|turn-right)$/);
  expect(s.drive!.course!.lines[0]).toMatch(/^course square (running|finished|not finished)/);
  await page.evaluate(() => window.__spider!.frames(3));
  await expect(page.locator('#experiment-result')).toContainText('course square');
  expect(await page.locator('#hud-trail').evaluate((c: HTMLCanvasElement) => c.toDataURL())).not.toBe(trail0);
  await page.locator('#stage canvas').click();
  await page.keyboard.press('ArrowDown');
  expect((await state(page)).controller).toBe('stand');
  expectNoErrors(errors);
});

test('holding Left turns the heading command, the HUD heading and the trail follow; Right brings it back', async ({
  page,
}, testInfo) => {
  const errors = watchErrors(page);
  await openApp(page, '/?quality=low');
  await page.evaluate(() => window.__spider!.step(70)); // past the preparation second
  await page.keyboard.press('ArrowUp');
  const start = await state(page);
  expect(start.controller).toMatch(/^(walk|steer)$/);
  expect(start.headingCommand).toBe(0);
  const trail0 = await page.locator('#hud-trail').evaluate((c: HTMLCanvasElement) => c.toDataURL());

  await page.keyboard.down('ArrowLeft');
  const held = await page.evaluate(() => window.__spider!.step(60)); // one simulated second held
  // 60°/s, and never more than 60° ahead of the turn the body made.
  expect(held.headingCommand).toBeGreaterThan(45);
  expect(held.headingCommand).toBeLessThanOrEqual(60 + Math.max(0, held.heading - start.heading) + 1e-6);
  await page.keyboard.up('ArrowLeft');
  const released = await page.evaluate(() => window.__spider!.step(30));
  expect(released.headingCommand).toBeGreaterThan(held.headingCommand - 60); // letting go leaves it
  testInfo.annotations.push({
    type: 'heading',
    description: `command ${held.headingCommand.toFixed(1)}° after 1 s of ←; heading ${start.heading.toFixed(1)}° → ${released.heading.toFixed(1)}°`,
  });
  await page.evaluate(() => window.__spider!.frames(3));
  const command = Math.round(released.headingCommand);
  await expect(page.locator('#hud-heading')).toContainText(`turn command +${command}°`);
  await expect(page.locator('#hud-heading')).toContainText(`heading ${Math.round(released.heading)}°`);
  const trail1 = await page.locator('#hud-trail').evaluate((c: HTMLCanvasElement) => c.toDataURL());
  expect(trail1).not.toBe(trail0);

  await page.keyboard.down('ArrowRight');
  const back = await page.evaluate(() => window.__spider!.step(60));
  await page.keyboard.up('ArrowRight');
  expect(back.headingCommand).toBeLessThan(released.headingCommand - 30);
  // A switch is a takeover: the command starts again from 0.
  await page.keyboard.press('ArrowDown');
  expect((await state(page)).headingCommand).toBe(0);
  expectNoErrors(errors);
});
