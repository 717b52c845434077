//! The app page on the dev server: loads cleanly on the project's backend, draws the
//! body, and its fixed-step clock obeys pause / step / reset exactly.
import {
  MIN_LUMINANCE_SPREAD,
  canvasImage,
  changedFraction,
  expect,
  expectedRenderer,
  luminanceSpread,
  openApp,
  state,
  test,
} from './fixtures';

test('loads on the expected renderer and draws a non-blank canvas', async ({ page }, testInfo) => {
  await openApp(page);
  const s = await state(page);
  expect(s.renderer).toBe(expectedRenderer(testInfo));
  expect(s.controller).toBe('none');
  expect(s.warnings).toEqual([]);
  await expect(page.locator('#renderer-label')).toHaveText(s.renderer);
  await expect(page.locator('#status')).toBeHidden();
  expect(luminanceSpread(await canvasImage(page))).toBeGreaterThan(MIN_LUMINANCE_SPREAD);
});

test('simulated time advances while running', async ({ page }) => {
  await openApp(page);
  const start = (await state(page)).time;
  await expect.poll(async () => (await state(page)).time, { timeout: 10_000 }).toBeGreaterThan(start + 0.2);
  await expect(page.locator('#sim-time')).not.toHaveText('t = 0.000 s');
});

test('pause stops time; step(n) advances exactly n·dt; bad n throws and keeps state', async ({ page }) => {
  await openApp(page);
  await page.evaluate(() => window.homunculus.pause());
  const paused = await state(page);
  expect(paused.paused).toBe(true);
  await page.waitForTimeout(300);
  expect((await state(page)).time).toBe(paused.time);
  await expect(page.locator('#pause')).toHaveText('Resume');

  await page.evaluate(() => window.homunculus.step(5));
  expect((await state(page)).time).toBeCloseTo(paused.time + 5 * paused.dt, 9);
  await page.evaluate(() => window.homunculus.step());
  expect((await state(page)).time).toBeCloseTo(paused.time + 6 * paused.dt, 9);

  const before = await state(page);
  for (const bad of ['NaN', '-1', '0.5']) {
    const message = await page.evaluate((n) => {
      try {
        window.homunculus.step(Number(n));
        return 'no error';
      } catch (error) {
        return (error as Error).message;
      }
    }, bad);
    expect(message).toContain(bad);
  }
  expect((await state(page)).time).toBe(before.time);

  await page.evaluate(() => window.homunculus.resume());
  await expect.poll(async () => (await state(page)).time).toBeGreaterThan(before.time);
});

test('the arms swing: poses and pixels change between steps; reset restores them', async ({ page }) => {
  await openApp(page);
  await page.evaluate(() => {
    window.homunculus.pause();
    window.homunculus.reset();
  });
  const initialPoses = await page.evaluate(() => window.homunculus.bodyPoses());
  expect(initialPoses.length % 7).toBe(0);
  expect(initialPoses.every(Number.isFinite)).toBe(true);
  const before = await canvasImage(page);

  await page.evaluate(() => window.homunculus.step(400)); // 0.4 s of swinging
  const swungPoses = await page.evaluate(() => window.homunculus.bodyPoses());
  const moved = swungPoses.some((value, i) => Math.abs(value - initialPoses[i]) > 0.01);
  expect(moved).toBe(true);
  expect(changedFraction(before, await canvasImage(page))).toBeGreaterThan(0.001);

  await page.evaluate(() => window.homunculus.reset());
  expect((await state(page)).time).toBe(0);
  expect(await page.evaluate(() => window.homunculus.bodyPoses())).toEqual(initialPoses);
});

test('keyboard shortcuts on the focused canvas: Space, ".", "r"', async ({ page }) => {
  await openApp(page);
  await page.locator('#view').focus();
  await page.keyboard.press('Space');
  const paused = await state(page);
  expect(paused.paused).toBe(true);
  await page.keyboard.press('.');
  expect((await state(page)).time).toBeCloseTo(paused.time + paused.dt, 9);
  await page.keyboard.press('r');
  expect((await state(page)).time).toBe(0);
  await page.keyboard.press('Space');
  expect((await state(page)).paused).toBe(false);
});

test('buttons pause, step and reset', async ({ page }) => {
  await openApp(page);
  await page.locator('#pause').click();
  const paused = await state(page);
  expect(paused.paused).toBe(true);
  await page.locator('#step').click();
  expect((await state(page)).time).toBeCloseTo(paused.time + paused.dt, 9);
  await page.locator('#reset').click();
  expect((await state(page)).time).toBe(0);
});

test('the settings panel opens another scene and has pause / step / reset', async ({ page }) => {
  test.setTimeout(90_000); // two whole page loads (physics, networks, first frames) on a software rasteriser
  await openApp(page);
  const gui = page.locator('#gui');
  await gui.getByRole('button', { name: 'pause / resume (space)' }).click();
  const paused = await state(page);
  expect(paused.paused).toBe(true);
  await gui.getByRole('button', { name: 'step (→)' }).click();
  expect((await state(page)).time).toBeCloseTo(paused.time + paused.dt, 9);
  await gui.getByRole('button', { name: 'reset (r)' }).click();
  expect((await state(page)).time).toBe(0);
  await gui.locator('select').first().selectOption('reach');
  await page.waitForURL(/scene=reach/);
  await page.waitForFunction(() => window.homunculus !== undefined);
  await page.evaluate(() => window.homunculus.ready);
  expect((await state(page)).controller).toBe('oracle');
});
