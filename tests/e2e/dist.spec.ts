//! The BUILT site (dist/, from `npm run build`) served from a sub-path, as a course page
//! would embed it: every asset URL must be relative, and the app must load, draw and run; and
//! nothing in it compiles code from strings.
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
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

// The shipped JavaScript compiles no code from strings, so a page may serve it under a
// Content-Security-Policy without 'unsafe-eval' (embed.spec.ts runs it under one).
test('the shipped bundle has no eval and no new Function', async () => {
  const dist = fileURLToPath(new URL('../../dist/', import.meta.url));
  const files = readdirSync(dist, { recursive: true, encoding: 'utf8' }).filter((f) => /\.(m?js)$/.test(f));
  expect(files).toContain('homunculus-sim.js');
  const found = files.flatMap((f) => {
    const text = readFileSync(join(dist, f), 'utf8');
    return [/\beval\s*\(/, /\bnew\s+Function\s*\(/, /\bFunction\s*\(\s*["'`]/].filter((re) => re.test(text)).map((re) => `${f}: ${re}`);
  });
  expect(found).toEqual([]);
});
