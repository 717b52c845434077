/**
 * The cannon scenario's seeded shot stream and the settling before each shot: aim points and speeds from mulberry32
 * (math/random.ts `seededRandom`, the page's own generator; the same sequence for
 * every controller). No wasm and no DOM, so a Playwright spec can fire the eval's shots in
 * the page (tests/e2e/dnn_cannon.spec.ts).
 *
 * The aim point is uniform over the box x ∈ [−0.4, 0.4] m (the human's right … left),
 * y ∈ [0.3, 1.4] m (shins … top of the head), at z = 0.45 m (the knees' plane, about the
 * front of the hands' and feet's reach: shoulders at y = 1.0 m and hips at y = 0.52 m stand
 * at z ≈ 0); the speed is uniform in [6, 8] m/s. Below ≈ 5.7 m/s the cannon, 3.5 m away,
 * cannot reach the upper box on the flat trajectory; a draw it cannot reach is replaced by
 * the next one (cannon.ts). The ball keeps flying past the aim point toward the body, so the
 * box says where shots cross the reach of the limbs, not where they are stopped.
 *
 * Units: SI (m, m/s); world frame +Y up, the human faces +Z.
 */
import type { Vec3 } from '../math/vec3';

export { seededRandom } from '../math/random';

/**
 * Control with no ball before each shot or trial (s), so the body is in the controller's own
 * posture when the ball comes (here, without the wasm, for the Playwright spec).
 */
export const SETTLE_S = 0.2;

/** Aim box (m): x and y ranges, the plane z. */
export const AIM_BOX = { x: [-0.4, 0.4], y: [0.3, 1.4], z: 0.45 } as const;
/** Cannon speed range (m/s). */
export const SPEED_RANGE = [6, 8] as const;

/** The next draw of the shot distribution: aim point (m) and speed (m/s). */
export function drawShot(random: () => number): { aim: Vec3; speed: number } {
  const lerp = (range: readonly [number, number]) => range[0] + (range[1] - range[0]) * random();
  const x = lerp(AIM_BOX.x);
  const y = lerp(AIM_BOX.y);
  return { aim: [x, y, AIM_BOX.z], speed: lerp(SPEED_RANGE) };
}
