//! Scene "arm-without-muscles" (thesis 5.1): with no muscles, the raised arms fall under
//! gravity, swing and come to rest, and the head droops forward against the damped
//! springs of the cervical joints. Stepped by the page API (synchronous, fixed dt), so
//! the outcome does not depend on the frame rate.
import { canvasImage, changedFraction, expect, openApp, state, test, thrownMessages } from './fixtures';

/** The skull's world "up" (its +Y axis) from body_poses(): z > 0 means tilted forward. */
async function skullUp(page: import('@playwright/test').Page): Promise<{ y: number; z: number; height: number }> {
  return page.evaluate(() => {
    const i = window.homunculus.bodyNames().indexOf('skull');
    const p = window.homunculus.bodyPoses().slice(7 * i, 7 * i + 7);
    const [x, y, z, w] = p.slice(3);
    return { y: 1 - 2 * (x * x + z * z), z: 2 * (y * z + w * x), height: p[1] };
  });
}

/** 20 s of simulated time in chunks of physics steps (dt = 1 ms); each chunk redraws once. */
const CHUNKS = [1000, 1000, 3000, 5000, 10000];

test('the arms fall and come to rest; the head droops', async ({ page }) => {
  // 20 s of physics plus five redraws and two screenshots on a software rasteriser
  // (SwiftShader, two CPU cores): allow triple the default timeout.
  test.slow();
  await openApp(page, './?scene=arm-without-muscles');
  await expect(page.locator('#status .status-caption')).toContainText('Arm without muscles');
  await page.evaluate(() => {
    window.homunculus.pause();
    window.homunculus.reset();
  });
  const start = await state(page);
  expect(start.time).toBe(0);
  expect(start.jointSpeed).toBe(0);
  const limbs = () =>
    page.evaluate(() => ({
      left: window.homunculus.endEffector('left_arm'),
      right: window.homunculus.endEffector('right_arm'),
    }));
  const before = await limbs();
  const headBefore = await skullUp(page);
  const imageBefore = await canvasImage(page);

  const speeds: number[] = [];
  for (const steps of CHUNKS) {
    await page.evaluate((n) => window.homunculus.step(n), steps);
    speeds.push((await state(page)).jointSpeed);
  }
  const end = await state(page);
  expect(end.time).toBeCloseTo(CHUNKS.reduce((sum, n) => sum + n, 0) * start.dt, 6);
  expect(end.warnings).toEqual([]);

  const after = await limbs();
  expect(before.left[1] - after.left[1], 'the raised left hand falls').toBeGreaterThan(0.2);
  expect(before.right[1] - after.right[1], 'the raised right hand falls').toBeGreaterThan(0.1);

  const headAfter = await skullUp(page);
  expect(headBefore.z).toBeCloseTo(0, 6);
  expect(headAfter.z, 'the skull pitches forward').toBeGreaterThan(0.05);
  expect(headAfter.height, 'and sinks a little').toBeLessThan(headBefore.height + 1e-6);

  expect(Math.max(speeds[0], speeds[1]), 'swinging early on (rad/s)').toBeGreaterThan(1);
  expect(speeds[speeds.length - 1], 'at rest at the end (rad/s)').toBeLessThan(0.1);
  expect(end.contacts, 'resting on the seat and the floor').toBeGreaterThan(0);

  expect(changedFraction(imageBefore, await canvasImage(page))).toBeGreaterThan(0.005);
});

test('endEffector names a bad limb; setView rejects a bad point', async ({ page }) => {
  await openApp(page, './?scene=arm-without-muscles');
  const messages = await thrownMessages(page, [
    () => window.homunculus.endEffector('tail'),
    () => window.homunculus.setView([0, Number.NaN, 2], [0, 0.7, 0]),
  ]);
  expect(messages[0]).toContain("'tail'");
  expect(messages[1]).toContain('position');
  expect((await state(page)).warnings).toEqual([]);
});
