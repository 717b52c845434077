//! The DNN controller intercepts cannon balls on the page (issue 9, "done when" 2): the cannon
//! scene opened as a user would, auto-fire off, and the first shots of `npm run eval --
//! --scenario cannon --seed 1` (the same seeded aims and speeds and settling, web/src/eval/shots.ts)
//! fired through the page API under 'dnn', then the same shots under 'none' (the body holding
//! its rest pose, nothing steering it), each shot from a reset scene. A shot counts when the
//! ball's first contact with the body, within `SHOT_S` of firing, is by a hand, forearm, foot
//! or shank: the first half of the eval's strict rule (web/src/eval/deflection.ts). The other
//! half, no torso, neck or head touched afterwards, needs the ball watched after the
//! simulator's first limb contact, which the page does not report; the eval and the
//! closed-loop guard in `npm test` judge it. The DNN must count more of them than the resting body does: a
//! hanging arm or a leg in the ball's path stops some shots by itself (about a third of the
//! eval's shots), so a bare count would not show that the networks steer anything.
//! And its eyes must be on the ball while it flies (median gaze error `GAZE_S` after firing
//! under `GAZE_WITHIN_DEG`): the pipeline's tiny nets, which flail, deflect shots too but
//! look 40° away (model card, config tiny).
import type { Page } from '@playwright/test';
import { SETTLE_S, drawShot, seededRandom } from '../../web/src/eval/shots';
import { DISTAL_SEGMENTS } from '../../web/src/eval/deflection';
import { expect, openApp, recordBallEvents, state, test } from './fixtures';
import type { Vec3 } from '../../web/src/math/vec3';

const SHOTS = 12;
/** Simulated seconds a shot is followed after firing (the ball reaches the human in ~0.5 s). */
const SHOT_S = 1.2;
/** When the gaze error is read (s after firing; the ball is still in flight) … */
const GAZE_S = 0.2;
/** … and the DNN's median over the shots must be under this (deg): its eyes are on the ball
 * (the shipped nets' median in `npm run eval` is about half of it). */
const GAZE_WITHIN_DEG = 5;
/** A shot is stepped in chunks of this (s), its events checked after each. */
const CHUNK_S = 0.05;

/** The eval's shot stream for seed 1: the draws the cannon can reach, in order (as the eval). */
async function evalShots(page: Page, count: number): Promise<Array<{ aim: Vec3; speed: number }>> {
  const random = seededRandom(1);
  const shots: Array<{ aim: Vec3; speed: number }> = [];
  while (shots.length < count) {
    const shot = drawShot(random);
    const reachable = await page.evaluate(({ aim, speed }) => {
      try {
        window.homunculus.aimCannonAt(aim, speed);
        return true;
      } catch {
        return false;
      }
    }, shot);
    if (reachable) shots.push(shot);
  }
  return shots;
}

test('the DNN controller intercepts cannon shots on the page: eyes on the ball, more deflected than by the resting body', async ({ page }, testInfo) => {
  // The closed loop does not depend on the renderer (the retinas are the sim's raycaster; a
  // frame drawn after each step call is only shown): one project suffices, a minute less.
  test.skip(testInfo.project.name !== 'webgl2', 'closed loop, renderer-independent: run in the webgl2 project only');
  test.setTimeout(300_000); // 2 × 12 shots of ~1.4 s simulated, the DNN ticking at 50 Hz
  await openApp(page, './?scene=cannon');
  await page.evaluate(() => window.homunculus.pause());
  const s = await state(page);
  expect(s.models.state, s.models.error ?? '').toBe('ready');
  await page.evaluate(() => window.homunculus.setAutoFire(false));
  await recordBallEvents(page);
  const shots = await evalShots(page, SHOTS);
  const outcome: Record<string, string[]> = {};
  const gazeDeg: Record<string, number[]> = {};
  for (const controller of ['dnn', 'none'] as const) {
    outcome[controller] = [];
    gazeDeg[controller] = [];
    for (const { aim, speed } of shots) {
      const first = await page.evaluate(
        async ({ controller, aim, speed, settleS, shotS, gazeS, chunkS }) => {
          const h = window.homunculus;
          h.reset();
          h.setController(controller);
          const dt = h.state().dt;
          await h.step(Math.round(settleS / dt));
          h.aimCannonAt(aim, speed);
          window.ballEvents = [];
          h.fireCannon({ speed });
          let gaze = Number.NaN;
          for (let k = 1; k * chunkS <= shotS + 1e-9; k++) {
            await h.step(Math.round(chunkS / dt));
            if (k === Math.round(gazeS / chunkS)) {
              const { left, right } = h.state().gazeError;
              gaze = left === null || right === null ? Number.NaN : (left + right) / 2;
            }
            const contact = window.ballEvents.find((e) => e.kind === 'contact');
            if (contact) return { part: contact.part, segment: contact.segment, gaze };
            if (window.ballEvents.some((e) => e.kind === 'miss')) return { part: 'miss', segment: '', gaze };
          }
          return { part: 'flying', segment: '', gaze };
        },
        { controller, aim, speed, settleS: SETTLE_S, shotS: SHOT_S, gazeS: GAZE_S, chunkS: CHUNK_S },
      );
      outcome[controller].push(first.segment || first.part);
      gazeDeg[controller].push((first.gaze * 180) / Math.PI);
    }
  }
  const distal = Object.values(DISTAL_SEGMENTS).flat() as string[];
  const deflected = (c: string) => outcome[c].filter((segment) => distal.includes(segment)).length;
  const median = (v: number[]) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
  const figures =
    `dnn ${deflected('dnn')}/${SHOTS} (${outcome.dnn.join(' ')}; gaze error ${median(gazeDeg.dnn).toFixed(1)}° median), ` +
    `none ${deflected('none')}/${SHOTS} (${outcome.none.join(' ')}; gaze error ${median(gazeDeg.none).toFixed(1)}° median)`;
  console.log(`dnn cannon (${testInfo.project.name}, ${s.models.config} models): first contact per shot: ${figures}`);
  expect(deflected('dnn'), figures).toBeGreaterThan(deflected('none'));
  expect(median(gazeDeg.dnn), `the DNN's eyes on the ball ${GAZE_S} s after firing (deg); ${figures}`).toBeLessThan(GAZE_WITHIN_DEG);
  expect((await state(page)).warnings).toEqual([]);
});
