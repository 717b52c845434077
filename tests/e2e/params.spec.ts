//! URL parameters: a bad value is named on screen and the app still runs with the default.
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
