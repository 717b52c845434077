//! Scene "muscle-deactivation" (thesis 5.1.1, Fig. 5.2) in the browser: the neck muscles
//! hold the head up, the head drops once the neck group is switched off at t = 2 s and lifts
//! back once it is switched on at t = 4 s — on simulated time, stepped by the page API while
//! paused, so the outcome does not depend on the frame rate. Also: the muscle view's key,
//! click picking, and bad muscle input named without stopping the simulation.
import type { Page } from '@playwright/test';
import { expect, openApp, state, test, thrownMessages } from './fixtures';

/** Head pitch (deg, + = chin down) from the skull pose: f = R·(0, 0, 1), atan2(−f.y, f.z). */
function headPitch(page: Page): Promise<number> {
  return page.evaluate(() => {
    const i = window.homunculus.bodyNames().indexOf('skull');
    const [x, y, z, w] = window.homunculus.bodyPoses().slice(7 * i + 3, 7 * i + 7);
    const fy = 2 * (y * z - w * x);
    const fz = 1 - 2 * (x * x + y * y);
    return (Math.atan2(-fy, fz) * 180) / Math.PI;
  });
}

const stepTo = (page: Page, seconds: number) =>
  page.evaluate((t) => {
    const h = window.homunculus;
    h.step(Math.round((t - h.state().time) / h.state().dt));
    return h.state();
  }, seconds);

test('the head is held, drops with the neck off at 2 s, and lifts back at 4 s', async ({ page }) => {
  await openApp(page, './?scene=muscle-deactivation');
  await page.evaluate(() => {
    window.homunculus.pause();
    window.homunculus.reset();
  });
  const caption = page.locator('#status .status-caption');
  await expect(caption).toContainText('hold the head up');

  const held = await stepTo(page, 1.9);
  expect(held.scenePhase).toBe('hold');
  expect(Math.abs(await headPitch(page)), 'held upright (deg)').toBeLessThan(3);

  // Without its muscles the head falls forward and bounces on the cervical springs
  // (about 8°–25° between 2.2 and 4 s); 2.5 s is near the first, deepest swing.
  const off = await stepTo(page, 2.5);
  expect(off.scenePhase).toBe('neck-off');
  await expect(caption).toContainText('OFF');
  expect(await headPitch(page), 'dropped (deg)').toBeGreaterThan(15);
  await stepTo(page, 3.0);
  expect(await headPitch(page), 'still down at 3 s (deg)').toBeGreaterThan(10);

  const on = await stepTo(page, 5.5);
  expect(on.scenePhase).toBe('neck-on');
  await expect(caption).toContainText('back ON');
  expect(Math.abs(await headPitch(page)), 'lifted back (deg)').toBeLessThan(5);
  expect(on.warnings).toEqual([]);
});

test('m toggles the muscles; a click picks one; bad muscle input is named', async ({ page }) => {
  await openApp(page, './?scene=muscle-deactivation');
  await page.evaluate(() => window.homunculus.pause());
  const canvas = page.locator('#view');
  await canvas.focus();
  await page.keyboard.press('m');
  expect((await state(page)).display.muscles).toBe(false);
  await page.keyboard.press('m');
  expect((await state(page)).display.muscles).toBe(true);

  // Click on the middle of the first segment of a sternocleidomastoid (long, superficial).
  const target = await page.evaluate(() => {
    const h = window.homunculus;
    const name = h.muscleNames().find((n) => n.startsWith('left_sternocleidomastoid'))!;
    const [a, b] = h.musclePath(name);
    return h.projectToCanvas([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2]);
  });
  expect(target).not.toBeNull();
  const box = (await canvas.boundingBox())!;
  await page.mouse.click(box.x + target![0], box.y + target![1]);
  const picked = (await state(page)).selectedMuscle;
  expect(picked, 'a muscle under the click').not.toBeNull();
  const card = page.locator('#muscle-info');
  await expect(card).toBeVisible();
  await expect(card).toContainText(picked!);
  await expect(card).toContainText(' m');
  await expect(card).toContainText(' N');
  const info = await page.evaluate((name) => window.homunculus.muscleInfo(name), picked!);
  expect(info.group).toBe('neck');
  expect(info.length).toBeGreaterThan(0.005);
  expect(info.activation).toBeGreaterThanOrEqual(0);

  const messages = await thrownMessages(page, [
    () => window.homunculus.muscleInfo('tail_wagger'),
    () => window.homunculus.selectMuscle('tail_wagger'),
    () => window.homunculus.setMuscleGroupActive('tail', false),
    () => window.homunculus.setMuscleGroupActive('neck', 'off' as unknown as boolean),
    () => window.homunculus.setDisplay({ fur: true } as never),
  ]);
  expect(messages[0]).toContain("'tail_wagger'");
  expect(messages[1]).toContain("'tail_wagger'");
  expect(messages[2]).toContain("'tail'");
  expect(messages[3]).toContain('off');
  expect(messages[4]).toContain('"fur"');
  const after = await state(page);
  expect(after.selectedMuscle).toBe(picked);
  expect(after.warnings).toEqual([]);
  await page.evaluate(() => window.homunculus.resume());
  await expect.poll(async () => (await state(page)).time).toBeGreaterThan(after.time);
});
