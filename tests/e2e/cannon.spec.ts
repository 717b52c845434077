//! Scene "cannon" (thesis 5.3.2): auto-fire shoots on simulated time, three shots fired
//! through the page API draw the eyes to the ball (the oracle follows the BALL: the gaze
//! error shrinks after each shot), the ball's flights end in 'contact' / 'miss' events
//! delivered through on(), a slow Shift-drag on the canvas throws the ball softly toward the human, bad
//! fireCannon / throwBall arguments are refused by name with the state kept, and every
//! request goes to the page's own origin. Stepped paused with step(n).
import type { Page } from '@playwright/test';
import { expect, openApp, recordBallEvents, state, test, thrownMessages } from './fixtures';
import type { Vec3 } from '../../web/src/math/vec3';


/** The mean of the two eyes' gaze errors (rad). */
async function gazeError(page: Page): Promise<number> {
  const { left, right } = (await state(page)).gazeError;
  expect(left).not.toBeNull();
  expect(right).not.toBeNull();
  return (left! + right!) / 2;
}

test('the cannon fires, the eyes follow the ball, and contact / miss events arrive', async ({ page }, testInfo) => {
  test.setTimeout(240_000); // a few thousand oracle steps and ~25 redraws on a software rasteriser
  const wallStart = Date.now();
  const requests: string[] = [];
  page.on('request', (request) => requests.push(request.url()));
  await openApp(page, './?scene=cannon');
  await page.evaluate(() => window.homunculus.pause());
  await expect(page.locator('#status .status-caption')).toContainText('Cannon');
  let s = await state(page);
  expect(s.scene).toBe('cannon');
  expect(s.controller).toBe('oracle');
  expect(s.target.oracleFollows).toBe('ball');
  expect(s.cannon.autoFire).toBe(true);
  expect(s.cannon.nextShotTime).not.toBeNull();
  await recordBallEvents(page);

  // Auto-fire: the first shot leaves at nextShotTime, counted in simulated time.
  const toShot = Math.round((s.cannon.nextShotTime! - s.time) / s.dt);
  await page.evaluate((n) => window.homunculus.step(n), toShot + 20);
  s = await state(page);
  expect(Math.hypot(...s.ball.vel), 'auto-fire launched the ball (m/s)').toBeGreaterThan(3);
  expect(s.ball.pos[2], 'it left the muzzle toward the human').toBeLessThan(s.cannon.muzzle[2]);

  // Auto-fire off, from the GUI's Cannon folder.
  const autoFire = page.locator('#gui .lil-controller').filter({ has: page.locator('.lil-name', { hasText: /^auto-fire$/ }) }).locator('input');
  await autoFire.uncheck();
  await expect.poll(async () => (await state(page)).cannon.autoFire).toBe(false);
  await page.evaluate(() => window.homunculus.step(1500)); // let the auto shot end

  const aims: Vec3[] = [[-0.15, 1.0, 0.2], [0.15, 1.2, 0.2], [0.0, 0.85, 0.3]];
  const figures: string[] = [];
  for (const aim of aims) {
    await page.evaluate((p) => window.homunculus.aimCannonAt(p, 8), aim);
    const shot = await page.evaluate(() => window.homunculus.fireCannon({ speed: 8 }));
    expect(shot.speed).toBe(8);
    await page.evaluate(() => window.homunculus.step(1));
    const before = await gazeError(page);
    await page.evaluate(() => window.homunculus.step(150));
    const after = await gazeError(page);
    s = await state(page);
    expect(s.ball.pos[2], 'the ball is still on its way (m)').toBeGreaterThan(0.6);
    expect(after, `gaze error after 0.15 s (rad), from ${before.toFixed(3)}`).toBeLessThan(before);
    expect(after).toBeLessThan(0.1);
    figures.push(`${before.toFixed(3)} → ${after.toFixed(3)}`);
    await page.evaluate(() => window.homunculus.step(1200)); // the shot ends: hit, bounce or miss
  }
  const events = await page.evaluate(() => window.ballEvents);
  expect(events.length, 'contact or miss events via on()').toBeGreaterThan(0);
  for (const e of events) expect(['contact', 'miss']).toContain(e.kind);
  const shots = new Set(events.map((e) => e.shot));
  expect(shots.size, 'events from several shots').toBeGreaterThanOrEqual(2);
  expect((await state(page)).warnings).toEqual([]);

  const origin = new URL(page.url()).origin;
  const foreign = requests.filter((url) => !url.startsWith('data:') && !url.startsWith('blob:') && new URL(url).origin !== origin);
  expect(foreign, 'requests to other origins').toEqual([]);
  console.log(
    `cannon (${testInfo.project.name}): gaze error (rad, mean of the eyes) right after each shot → 0.15 s later: ${figures.join(', ')}; ` +
      `${events.length} events (${events.map((e) => `${e.kind}:${e.part || e.reason}`).join(' ')}); ${Date.now() - wallStart} ms wall`,
  );
});

test('throwBall and a Shift-drag throw the ball; bad arguments are named and change nothing', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page, './?scene=cannon');
  await page.evaluate(() => {
    window.homunculus.pause();
    window.homunculus.setAutoFire(false);
  });
  const before = await state(page);
  const messages = await thrownMessages(page, [
    () => window.homunculus.fireCannon({ speed: -1 }),
    () => window.homunculus.fireCannon({ yaw: 'left' as unknown as number }),
    () => window.homunculus.fireCannon({ pitch: 2 }),
    () => window.homunculus.throwBall({ from: [0, 1] as unknown as Vec3, velocity: [0, 0, -5] }),
    () => window.homunculus.throwBall({ from: [0, 1, 1.5], velocity: [0, NaN, -5] }),
    () => window.homunculus.throwBall({ from: [0, 1, 1.5], velocity: [0, 0, -5], radius: -0.1 }),
  ]);
  expect(messages[0]).toMatch(/cannon speed.*-1/);
  expect(messages[1]).toMatch(/cannon yaw.*"left"/);
  expect(messages[2]).toMatch(/cannon pitch.*2/);
  expect(messages[3]).toContain('[0, 1]');
  expect(messages[4]).toContain('NaN');
  expect(messages[5]).toContain('-0.1');
  const kept = await state(page);
  expect(kept.ball).toEqual(before.ball);
  expect([kept.cannon.yaw, kept.cannon.pitch]).toEqual([before.cannon.yaw, before.cannon.pitch]);
  expect(kept.time).toBe(before.time);

  await page.evaluate(() => window.homunculus.throwBall({ from: [0.1, 1.1, 1.5], velocity: [0, 1.5, -6], radius: 0.08 }));
  let s = await state(page);
  expect(s.ball).toEqual({ pos: [0.1, 1.1, 1.5], vel: [0, 1.5, -6], radius: 0.08 });

  // Shift + drag from beside the human toward its chest, seen from the front: the ball starts near the camera and flies at it.
  await page.evaluate(() => window.homunculus.setView([0.9, 1.35, 2.6], [0, 0.9, 0.2]));
  const box = (await page.locator('#view').boundingBox())!;
  const chest = (await page.evaluate(() => window.homunculus.projectToCanvas([0, 0.95, 0.15])))!;
  const cameraBefore = await page.evaluate(() => window.homunculus.projectToCanvas([0, 0.62, 0.15]));
  // A slow drag: 8 moves of 9 px, 30 ms apart (at most about 300 px/s at release: about 5 m/s).
  await page.keyboard.down('Shift');
  await page.mouse.move(box.x + chest[0] + 60, box.y + chest[1] - 40);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) {
    await page.waitForTimeout(30);
    await page.mouse.move(box.x + chest[0] + 60 - 7.5 * k, box.y + chest[1] - 40 + 5 * k);
  }
  await page.mouse.up();
  await page.keyboard.up('Shift');
  s = await state(page);
  const speed = Math.hypot(...s.ball.vel);
  // At least the slowest throw (3 m/s), well under a flick's 15 m/s however slow the machine makes the moves.
  expect(speed, 'a slow drag throws softly').toBeGreaterThanOrEqual(3);
  expect(speed).toBeLessThan(8);
  expect(s.ball.vel[2], 'toward the human (−Z)').toBeLessThan(0);
  expect(s.ball.pos[2], 'from in front of the human').toBeGreaterThan(0.8);
  expect(await page.evaluate(() => window.homunculus.projectToCanvas([0, 0.62, 0.15])), 'the camera did not orbit').toEqual(cameraBefore);
});
