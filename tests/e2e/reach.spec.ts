//! Scene "reach" (thesis 3.3, the oracle controller): dragging the orange target with real
//! pointer events on the canvas turns the head toward it (the Rust look-at) and brings the
//! right hand to it, without orbiting the camera; a bad controller is refused by name, from the page
//! API and from the GUI, and the oracle keeps running. Stepped paused with step(n) (fixed
//! dt), so the outcome does not depend on the frame rate.
import type { Page } from '@playwright/test';
import { expect, openApp, state, test, thrownMessages } from './fixtures';
import type { Vec3 } from '../../web/src/math/vec3';

const distance = (a: Vec3, b: Vec3) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** |head orientation − head target| (rad) and |right hand − target| (m) now. */
async function errors(page: Page): Promise<{ head: number; hand: number; target: Vec3 }> {
  const s = await state(page);
  const hand = await page.evaluate(() => window.homunculus.endEffector('right_arm'));
  return {
    head: Math.hypot(s.head.theta - s.target.headTarget.theta, s.head.phi - s.target.headTarget.phi),
    hand: distance(hand, s.target.position),
    target: s.target.position,
  };
}

/** The drag on screen, px: up and a little right (the target rises to shoulder height, within reach). */
const DRAG: [number, number] = [20, -60];

test('dragging the target turns the head to it and brings the right hand to it', async ({ page }, testInfo) => {
  // Two seconds of oracle control and a few redraws on a software rasteriser.
  test.slow();
  await openApp(page, './?scene=reach');
  await expect(page.locator('#status .status-caption')).toContainText('Reach');
  await page.evaluate(() => {
    window.homunculus.pause();
    window.homunculus.reset();
    // The drag below is in pixels: a fixed camera (in front, a little to the left), not the framed one.
    window.homunculus.setView([0.9, 1.35, 1.9], [-0.05, 0.95, 0.25]);
  });
  const start = await state(page);
  expect(start.controller).toBe('oracle');
  expect(start.target.visible).toBe(true);
  expect(start.target.limb).toBe('right_arm');
  const steps = Math.round(1 / start.dt); // 1 s of simulated time

  await page.evaluate((n) => window.homunculus.step(n), steps); // reach the starting target
  const settled = await errors(page);
  expect(settled.hand, 'the hand is on the starting target after 1 s (m)').toBeLessThan(0.03);

  const fixedPoint: Vec3 = [0, 0.62, 0.15];
  const cameraBefore = await page.evaluate((p) => window.homunculus.projectToCanvas(p), fixedPoint);
  const marker = (await page.evaluate(() => window.homunculus.targetOnCanvas()))!;
  expect(marker).not.toBeNull();
  const box = (await page.locator('#view').boundingBox())!;
  await page.mouse.move(box.x + marker[0], box.y + marker[1]);
  await page.mouse.down();
  await page.mouse.move(box.x + marker[0] + DRAG[0] / 2, box.y + marker[1] + DRAG[1] / 2, { steps: 3 });
  const midway = (await state(page)).target;
  expect(distance(midway.position, settled.target), 'the target follows while dragging (m)').toBeGreaterThan(0.04);
  expect(midway.headTarget.phi, 'and so does the head target').toBeGreaterThan(start.target.headTarget.phi);
  await page.mouse.move(box.x + marker[0] + DRAG[0], box.y + marker[1] + DRAG[1], { steps: 3 });
  await page.mouse.up();

  const before = await errors(page);
  expect(distance(before.target, settled.target), 'the drag moved the target (m)').toBeGreaterThan(0.1);
  const markerAfter = (await page.evaluate(() => window.homunculus.targetOnCanvas()))!;
  expect(Math.abs(markerAfter[0] - marker[0] - DRAG[0]), 'the marker followed the pointer (px)').toBeLessThan(2);
  expect(Math.abs(markerAfter[1] - marker[1] - DRAG[1])).toBeLessThan(2);
  const cameraAfter = await page.evaluate((p) => window.homunculus.projectToCanvas(p), fixedPoint);
  expect(cameraAfter, 'the orbit camera did not move during the drag').toEqual(cameraBefore);

  await page.evaluate((n) => window.homunculus.step(n), steps);
  const after = await errors(page);
  const figures = {
    target: before.target.map((v) => +v.toFixed(3)),
    headErrorDeg: { before: +((before.head * 180) / Math.PI).toFixed(2), after: +((after.head * 180) / Math.PI).toFixed(2) },
    handErrorCm: { before: +(before.hand * 100).toFixed(2), after: +(after.hand * 100).toFixed(2) },
  };
  testInfo.annotations.push({ type: 'reach', description: JSON.stringify(figures) });
  console.log(`reach (${testInfo.project.name}): ${JSON.stringify(figures)}`);
  expect(after.head, 'head orientation error after 1 s vs right after the drag (rad)').toBeLessThan(0.2 * before.head);
  expect(after.hand, 'right hand to target after 1 s vs right after the drag (m)').toBeLessThan(0.3 * before.hand);
  expect(after.hand).toBeLessThan(0.03);
  const end = await state(page);
  expect(end.controller).toBe('oracle');
  expect(end.warnings).toEqual([]);
});

test('a bad controller or target is refused by name, on screen too, and the oracle keeps running', async ({ page }) => {
  await openApp(page, './?scene=reach');
  await page.evaluate(() => window.homunculus.pause());
  const messages = await thrownMessages(page, [
    () => window.homunculus.setController('Oracle' as 'oracle'),
    () => window.homunculus.setTarget([0, Number.NaN, 0.4]),
    () => window.homunculus.setTarget([0, 1, 0.4], { limb: 'tail' as 'none' }),
  ]);
  expect(messages[0]).toContain("'Oracle'");
  expect(messages[0]).toContain("keeping 'oracle'");
  expect(messages[1]).toContain('NaN');
  expect(messages[2]).toContain("'tail'");
  await expect(page.locator('#status')).toContainText("Unknown controller 'Oracle'");
  let s = await state(page);
  expect(s.controller).toBe('oracle');
  expect(s.target.visible).toBe(true);

  // The GUI's controller dropdown (a refused 'dnn' is tested in dnn.spec.ts).
  const controller = page.locator('#gui .lil-controller', { hasText: 'controller' }).locator('select');
  await controller.selectOption({ label: 'dnn (networks)' });
  expect((await state(page)).controller).toBe('dnn');
  expect((await state(page)).target.visible, 'the marker hides without the oracle').toBe(false);
  await controller.selectOption({ label: 'none' });
  s = await state(page);
  expect(s.controller).toBe('none');
  expect(s.target.visible, 'the marker hides without the oracle').toBe(false);
  expect(await page.evaluate(() => window.homunculus.targetOnCanvas())).toBeNull();
  await page.evaluate(() => window.homunculus.setController('oracle'));
  expect((await state(page)).target.visible).toBe(true);
});
