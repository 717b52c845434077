//! Faults in the middle of a run: the page names each one in its status line and goes on.
//!   - a model request that fails, or arrives truncated, after the page has started: the
//!     networks are refused by file name, the oracle keeps the body;
//!   - an onnxruntime session that throws during a control tick, and a network that returns
//!     NaN (tests/e2e/models: stand-ins for the neck's net that pass the loader's trial run on
//!     an all-zero row and fail on every real input): the DNN stops, the oracle takes over;
//!   - a blow-up (a ball at 300 m/s onto a hand): the divergence guard restores the last
//!     good pose, the counter shows it, the simulation goes on.
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import type { Page, Route } from '@playwright/test';
import { expect, expectedRenderer, state, test, thrownMessages } from './fixtures';

// The faults do not depend on the graphics backend: one project runs them.
test.beforeEach(({}, testInfo) => test.skip(expectedRenderer(testInfo) !== 'webgl2', 'run in the webgl2 project'));

const FAULTY = {
  nan: readFileSync(new URL('./models/motor_neck_nan.onnx', import.meta.url)),
  throws: readFileSync(new URL('./models/motor_neck_throws.onnx', import.meta.url)),
};

/** Wait until the page runs (the clock past `seconds`) — the networks may still be loading. */
async function running(page: Page, seconds = 0.3): Promise<void> {
  await page.waitForFunction((s) => {
    try {
      return window.homunculus.state().time > s;
    } catch {
      return false; // not attached yet
    }
  }, seconds);
}

/** The simulated clock advances from now on. */
async function goesOn(page: Page): Promise<void> {
  const t0 = (await state(page)).time;
  await expect.poll(async () => (await state(page)).time, { timeout: 20_000 }).toBeGreaterThan(t0 + 0.2);
  const s = await state(page);
  expect(Number.isFinite(s.jointSpeed)).toBe(true);
  expect(s.paused).toBe(false);
}

/** Serve `bytes` as the neck's motor net, with the manifest's entry for it made to match. */
async function serveAsNeckNet(page: Page, bytes: Buffer): Promise<void> {
  await page.route('**/models/manifest.json', async (route) => {
    const response = await route.fetch();
    const manifest = await response.json();
    const entry = manifest.networks.find((n: { name: string }) => n.name === 'motor_neck');
    manifest.total_bytes += bytes.length - entry.bytes;
    Object.assign(entry, { bytes: bytes.length, sha256: createHash('sha256').update(bytes).digest('hex') });
    await route.fulfill({ response, json: manifest });
  });
  await page.route('**/models/motor_neck.onnx', (route) => route.fulfill({ status: 200, contentType: 'application/octet-stream', body: bytes }));
}

for (const fault of ['fails', 'is truncated'] as const) {
  test(`a model request that ${fault} after the page has started is named; the oracle keeps the body`, async ({ page, pageErrors }) => {
    // Hold the file until the page runs, then break it.
    let release!: () => void;
    const held = new Promise<void>((resolve) => (release = resolve));
    await page.route('**/models/motor_right_arm.onnx', async (route: Route) => {
      await held;
      if (fault === 'fails') return route.abort('failed');
      const body = await (await route.fetch()).body();
      return route.fulfill({ status: 200, contentType: 'application/octet-stream', body: body.subarray(0, body.length >> 1) });
    });
    await page.goto('./?scene=cannon&controller=dnn');
    await running(page);
    expect((await state(page)).models.state).toBe('loading');
    release();
    await page.evaluate(() => window.homunculus.ready);
    const s = await state(page);
    expect(s.models.state).toBe('failed');
    expect(s.models.error).toContain('motor_right_arm.onnx');
    expect(s.models.error).toMatch(fault === 'fails' ? /could not fetch|broke off/ : /bytes, manifest says/);
    await expect(page.locator('#status')).toContainText('motor_right_arm.onnx');
    expect(s.controller).toBe('oracle');
    const [message] = await thrownMessages(page, [() => window.homunculus.setController('dnn')]);
    expect(message).toContain('motor_right_arm.onnx');
    await goesOn(page);
    // The aborted request's console line was the point of the test.
    expect(pageErrors.every((line) => /ERR_FAILED|Failed to load resource/.test(line)), pageErrors.join('\n')).toBe(true);
    pageErrors.length = 0;
  });
}

const TICK_FAULTS = [
  { name: 'an onnxruntime session that throws during a tick', model: 'throws', says: /motor_neck: onnxruntime failed on this input \(.*Gather/ },
  { name: 'a network that returns NaN', model: 'nan', says: /motor_neck: output\[\d+\] is NaN/ },
] as const;

for (const { name, model, says } of TICK_FAULTS) {
  test(`${name} stops the DNN by name; the oracle takes over and the page goes on`, async ({ page, pageErrors }) => {
    await serveAsNeckNet(page, FAULTY[model]);
    await page.goto('./?scene=cannon&controller=dnn');
    await page.evaluate(() => window.homunculus.ready);
    expect((await state(page)).models.state, 'the stand-in passes the loader').toBe('ready');
    // The scene starts under the oracle; 'dnn' takes over once the networks are in, until its first tick.
    const stopped = async () => (await state(page)).warnings.find((w) => w.startsWith('The DNN controller stopped')) ?? null;
    await expect.poll(stopped, { timeout: 20_000 }).not.toBeNull();
    const s = await state(page);
    expect(s.controller).toBe('oracle');
    const warning = (await stopped())!;
    expect(warning).toMatch(says);
    expect(warning).toContain('The oracle runs instead');
    await expect(page.locator('#status')).toContainText('The DNN controller stopped');
    // onnxruntime logs its own failure to the console: that line was the point of the test.
    expect(pageErrors.every((line) => line.includes('[E:onnxruntime:')), pageErrors.join('\n')).toBe(true);
    pageErrors.length = 0;
    // Refused until a reload, with the reason; the oracle still intercepts the ball.
    const [message] = await thrownMessages(page, [() => window.homunculus.setController('dnn')]);
    expect(message).toContain('a control tick failed');
    await goesOn(page);
  });
}

test('a blow-up triggers the divergence guard: the pose is restored, the counter shows it, the page goes on', async ({ page }) => {
  await page.goto('./?scene=default');
  await page.evaluate(() => window.homunculus.ready);
  const counter = page.locator('#resets');
  await expect(counter).toBeHidden();
  expect((await state(page)).divergenceResets).toBe(0);
  // A 10 cm ball at 300 m/s onto the right hand: the contact's impulse on a light segment sends
  // the arm's joints past the guard's speed within a few steps.
  await page.evaluate(async () => {
    const h = window.homunculus;
    h.pause();
    h.reset(); // from the initial pose, 0.2 s on: the same steps every run
    await h.step(200);
    const hand = h.endEffector('right_arm');
    h.setBall([hand[0], hand[1], hand[2] + 0.4], [0, 0, -300], 0.1);
    await h.step(20);
  });
  const s = await state(page);
  expect(s.divergenceResets).toBeGreaterThanOrEqual(1);
  expect(s.warnings.some((w) => w.includes('diverged at t =')), s.warnings.join('\n')).toBe(true);
  await expect(page.locator('#status')).toContainText('diverged');
  await expect(counter).toBeVisible();
  await expect(counter).toHaveText(/^\d+ resets?$/);
  await page.evaluate(() => {
    window.homunculus.setBall([0, 1.1, 2], [0, 0, 0], 0); // the ball away
    window.homunculus.resume();
  });
  await goesOn(page);
  expect((await state(page)).jointSpeed).toBeLessThan(50);
});
