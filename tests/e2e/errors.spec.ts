//! Failures are shown, never a silent blank page: a missing wasm file puts a clear
//! message in the status line and rejects `homunculus.ready` with it.
import { expect, test } from './fixtures';

test('a wasm load failure is shown in the status line and rejects ready', async ({ page, pageErrors }) => {
  // Only the physics module: onnxruntime's own .wasm must load, or its fallback logs race the test.
  await page.route('**/homunculus_sim_bg.wasm', (route) => route.fulfill({ status: 404, body: 'gone' }));
  await page.goto('./');
  const outcome = await page.evaluate(() =>
    window.homunculus.ready.then(
      () => 'resolved',
      (error: Error) => error.message,
    ),
  );
  expect(outcome).toContain('Could not load the physics module');
  await expect(page.locator('#status .status-error')).toContainText('Could not load the physics module');
  await expect(page.evaluate(() => window.homunculus.state())).rejects.toThrow('not ready');

  // The failure was expected: only the 404 and our own error report may be logged.
  expect(pageErrors.every((line) => /404|physics module/.test(line)), pageErrors.join('\n')).toBe(true);
  pageErrors.length = 0;
});
