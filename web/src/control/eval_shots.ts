/**
 * The cannon scenario's seeded shot stream (eval_runner.ts header, "The shot distribution"):
 * aim points and speeds from mulberry32 (cannon_control.ts `seededRandom`, the page's own
 * generator). No wasm and no DOM, so a Playwright spec can fire the eval's shots in the page
 * (tests/e2e/dnn_cannon.spec.ts).
 *
 * Units: SI (m, m/s); world frame +Y up, the human faces +Z.
 */
export { seededRandom } from './cannon_control';

type Vec3 = [number, number, number];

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
