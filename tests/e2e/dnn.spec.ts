//! The DNN controller on the page: the 15 networks load at start-up from the page's own
//! origin (every request is recorded), setController('dnn') then runs the sensorimotor
//! cycle (the eyes move, the activations stay in range, simulated time is exact), the built
//! site loads them from its sub-path, and a missing model file is named in the status line
//! while the oracle stays available.
import { expect, openApp, state, test, thrownMessages } from './fixtures';
import { DIST_URL } from './servers';

test("the networks load from the page's origin and 'dnn' runs the sensorimotor cycle", async ({ page }, testInfo) => {
  const requests: string[] = [];
  page.on('request', (request) => requests.push(request.url()));
  await openApp(page, './?scene=ball-tracking');
  const origin = new URL(page.url()).origin;
  let s = await state(page);
  expect(s.models.state, s.models.error ?? '').toBe('ready');
  expect(requests.filter((url) => url.endsWith('.onnx'))).toHaveLength(15);
  expect(requests.some((url) => url.endsWith('/models/manifest.json'))).toBe(true);
  const foreign = requests.filter((url) => !url.startsWith('data:') && !url.startsWith('blob:') && new URL(url).origin !== origin);
  expect(foreign, 'requests to other origins').toEqual([]);

  await page.evaluate(() => window.homunculus.pause());
  await page.evaluate(() => window.homunculus.setController('dnn'));
  s = await state(page);
  expect(s.controller).toBe('dnn');
  const start = { time: s.time, eyes: s.eyes };
  const wallStart = Date.now();
  await page.evaluate(() => window.homunculus.step(500)); // 0.5 s: 25 control ticks
  const wallMs = Date.now() - wallStart;
  s = await state(page);
  expect(s.time).toBeCloseTo(start.time + 500 * s.dt, 9);
  expect(s.controller).toBe('dnn');
  const moved = Math.max(
    ...(['left', 'right'] as const).flatMap((eye) => [Math.abs(s.eyes[eye].theta - start.eyes[eye].theta), Math.abs(s.eyes[eye].phi - start.eyes[eye].phi)]),
  );
  expect(moved, 'the eyes move under the DNN (rad)').toBeGreaterThan(1e-3);
  for (const eye of ['left', 'right'] as const) {
    expect(Math.abs(s.eyes[eye].theta)).toBeLessThanOrEqual(Math.PI / 2 + 1e-9);
    expect(Math.abs(s.eyes[eye].phi)).toBeLessThanOrEqual(Math.PI / 2 + 1e-9);
  }
  const range = await page.evaluate(() => {
    const names = window.homunculus.muscleNames();
    const a = names.map((name) => window.homunculus.muscleInfo(name).activation);
    return [Math.min(...a), Math.max(...a)];
  });
  expect(range[0]).toBeGreaterThanOrEqual(0);
  expect(range[1]).toBeLessThanOrEqual(1);
  expect(s.warnings).toEqual([]);
  console.log(`dnn (${testInfo.project.name}, ${s.models.config} models): 500 steps (25 DNN ticks) in ${wallMs} ms wall; eyes moved up to ${moved.toFixed(3)} rad`);

  // Running on the clock too, and back to the oracle.
  await page.evaluate(() => window.homunculus.resume());
  const t = (await state(page)).time;
  await expect.poll(async () => (await state(page)).time, { timeout: 10_000 }).toBeGreaterThan(t + 0.1);
  await page.evaluate(() => window.homunculus.setController('oracle'));
  expect((await state(page)).controller).toBe('oracle');
});

test('the oracle can follow the ball instead of the target: head and nearest arm turn to it', async ({ page }) => {
  await openApp(page);
  // Paused, then reset: the start pose, not wherever the running scene had swung the arms by
  // the time the pause arrived (which once left the right arm the nearer one).
  await page.evaluate(() => window.homunculus.pause());
  await page.evaluate(() => window.homunculus.reset());
  await page.evaluate(() => window.homunculus.setBall([0.45, 1.35, 0.9], [0, 0, 0], 0.1)); // up, to the human's left
  await page.evaluate(() => window.homunculus.setController('oracle'));
  await page.evaluate(() => window.homunculus.setOracleFollows('ball'));
  let s = await state(page);
  expect(s.target.oracleFollows).toBe('ball');
  expect(s.target.visible, 'no marker: the oracle follows the ball').toBe(false);
  // The ball has gravity: hold it near its place, re-placed at rest every 0.1 s (it sags 5 cm).
  await page.evaluate(async () => {
    for (let k = 0; k < 15; k++) {
      window.homunculus.setBall([0.45, 1.35, 0.9], [0, 0, 0], 0.1);
      await window.homunculus.step(100);
    }
  });
  s = await state(page);
  expect(s.controller).toBe('oracle');
  expect(s.target.reachingLimb).toBe('left_arm');
  expect(s.head.theta, 'head turned left toward the ball (rad)').toBeGreaterThan(0.3);
  expect(s.head.phi).toBeGreaterThan(0);
  // The head points at the ball, so the eyes end near straight ahead in it, converging.
  expect(s.eyes.left.theta).toBeLessThan(s.eyes.right.theta);
  for (const eye of ['left', 'right'] as const) expect(Math.abs(s.eyes[eye].theta)).toBeLessThan(0.15);
  const [message] = await thrownMessages(page, [() => window.homunculus.setOracleFollows('hand' as 'ball')]);
  expect(message).toContain("'hand'");
  await page.evaluate(() => window.homunculus.setOracleFollows('target'));
  expect((await state(page)).target.visible).toBe(true);
});

test('a missing model file is named in the status line; dnn is refused and the oracle stays', async ({ page, pageErrors }) => {
  await page.route('**/models/motor_neck.onnx', (route) => route.fulfill({ status: 404, body: 'gone' }));
  await openApp(page);
  const s = await state(page);
  expect(s.models.state).toBe('failed');
  expect(s.models.error).toContain('motor_neck.onnx');
  expect(s.models.error).toContain('404');
  await expect(page.locator('#status')).toContainText('motor_neck.onnx');
  expect(s.warnings.some((w) => w.includes('motor_neck.onnx'))).toBe(true);

  const [message] = await thrownMessages(page, [() => window.homunculus.setController('dnn')]);
  expect(message).toContain("Controller 'dnn' is not available");
  expect(message).toContain('motor_neck.onnx');
  expect((await state(page)).controller).toBe('none');
  await page.evaluate(() => window.homunculus.setController('oracle'));
  expect((await state(page)).controller).toBe('oracle');

  // The GUI: choosing dnn snaps back, the oracle is still there to pick.
  const controller = page.locator('#gui .lil-controller', { hasText: 'controller' }).locator('select');
  await controller.selectOption({ label: 'dnn (networks)' });
  await expect.poll(async () => controller.evaluate((el: HTMLSelectElement) => el.options[el.selectedIndex].text)).toBe('oracle');
  expect((await state(page)).controller).toBe('oracle');

  // The 404 was the point of the test.
  expect(pageErrors.every((line) => /404/.test(line)), pageErrors.join('\n')).toBe(true);
  pageErrors.length = 0;
});

test('the built site (dist/, from a sub-path) loads the networks beside it', async ({ page }) => {
  const requests: string[] = [];
  page.on('request', (request) => requests.push(request.url()));
  await openApp(page, DIST_URL);
  const s = await state(page);
  expect(s.models.state, s.models.error ?? '').toBe('ready');
  const onnx = requests.filter((url) => url.endsWith('.onnx'));
  expect(onnx).toHaveLength(15);
  expect(onnx.every((url) => url.startsWith(`${DIST_URL}models/`)), onnx.join('\n')).toBe(true);
  await page.evaluate(() => window.homunculus.setController('dnn'));
  await page.evaluate(() => window.homunculus.step(40));
  expect((await state(page)).controller).toBe('dnn');
});
