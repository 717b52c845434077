//! The BUILT site (dist/, from `npm run build`) served from a sub-path, as a course page
//! would embed it: every asset URL must be relative, and the app must load, draw and run.
import { MIN_LUMINANCE_SPREAD, canvasImage, expect, expectedRenderer, luminanceSpread, openApp, state, test } from './fixtures';
import { DIST_URL } from './servers';

test('dist/ works from a sub-path', async ({ page }, testInfo) => {
  const probe = await page.request.get(DIST_URL);
  expect(probe.status(), `${DIST_URL}: ${await probe.text()}`.slice(0, 300)).toBe(200);

  await openApp(page, DIST_URL);
  const s = await state(page);
  expect(s.renderer).toBe(expectedRenderer(testInfo));
  expect(luminanceSpread(await canvasImage(page))).toBeGreaterThan(MIN_LUMINANCE_SPREAD);
  await expect.poll(async () => (await state(page)).time).toBeGreaterThan(s.time + 0.1);
});
