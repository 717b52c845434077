//! URL parameters: a bad value is named on screen and the app still runs with the default.
import { PNG } from 'pngjs';
import { MIN_LUMINANCE_SPREAD, canvasImage, expect, expectedRenderer, luminanceSpread, openApp, state, test } from './fixtures';

test('?renderer=nope names the bad value, falls back and still renders', async ({ page }, testInfo) => {
  await openApp(page, './?renderer=nope');
  await expect(page.locator('#status')).toContainText('"nope"');
  const s = await state(page);
  expect(s.renderer).toBe(expectedRenderer(testInfo)); // 'auto' picks the best available
  expect(s.warnings.join('\n')).toContain('nope');
  expect(luminanceSpread(await canvasImage(page))).toBeGreaterThan(MIN_LUMINANCE_SPREAD);
  await expect.poll(async () => (await state(page)).time).toBeGreaterThan(0);
  await page.locator('#status .status-dismiss').click(); // the user can clear the message
  await expect(page.locator('#status')).toBeHidden();
});

test('?scene=moon names the bad scene and loads the default one', async ({ page }) => {
  await openApp(page, './?scene=moon');
  await expect(page.locator('#status')).toContainText('"moon"');
  await expect.poll(async () => (await state(page)).time).toBeGreaterThan(0);
});

test('?renderer=webgl2 forces WebGL2 on every browser', async ({ page }) => {
  await openApp(page, './?renderer=webgl2');
  expect((await state(page)).renderer).toBe('webgl2');
  await expect(page.locator('#status')).toBeHidden();
});

test('?speed=abc names the bad value and runs at 1×; ?speed=0.5 is taken', async ({ page }) => {
  await openApp(page, './?speed=abc');
  await expect(page.locator('#status')).toContainText('"abc"');
  expect((await state(page)).timeScale).toBe(1);
  await expect.poll(async () => (await state(page)).time).toBeGreaterThan(0);
  await openApp(page, './?speed=0.5');
  const s = await state(page);
  expect(s.timeScale).toBe(0.5);
  expect(s.warnings).toEqual([]);
});

test('?eye=main_sequence moves the eyes by the main sequence; ?eye=fast is named and the thesis eye kept', async ({ page }) => {
  await openApp(page, './?eye=main_sequence');
  expect((await state(page)).eyeMotion).toBe('main_sequence');
  await expect(page.locator('#status')).toBeHidden();
  const refused = await page.evaluate(() => {
    try {
      window.homunculus.setEyeMotion('quick' as never);
      return null;
    } catch (error) {
      return String(error);
    }
  });
  expect(refused).toContain("'quick'");
  expect((await state(page)).eyeMotion).toBe('main_sequence');
  await openApp(page, './?eye=fast');
  await expect(page.locator('#status')).toContainText('"fast"');
  expect((await state(page)).eyeMotion).toBe('thesis');
  await expect.poll(async () => (await state(page)).time).toBeGreaterThan(0);
});

test('the plots panel starts hidden on a narrow page, P shows it and it draws from the running sim', async ({ page }) => {
  await openApp(page, './');
  const panel = page.locator('#plots');
  await expect(panel).toBeHidden(); // the test viewport is 800 px wide, below 900 px
  await page.locator('#view').focus();
  await page.keyboard.press('p');
  await expect(panel).toBeVisible();
  await expect(panel.locator('canvas')).toHaveCount(3);
  await expect.poll(async () => (await state(page)).time).toBeGreaterThan(0.5);
  await expect
    .poll(async () => luminanceSpread(PNG.sync.read(await panel.locator('canvas').last().screenshot())))
    .toBeGreaterThan(MIN_LUMINANCE_SPREAD);
  await page.keyboard.press('p');
  await expect(panel).toBeHidden();
});
