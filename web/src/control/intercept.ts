/**
 * Where a flying ball crosses the plane the limbs defend: its ballistic path (gravity, no
 * drag, no bounce) met with the plane z = const in front of the knees and the chest. The
 * oracle feeds it the ball's true state; the DNN its perceived flight (ball_track.ts).
 *
 * Units: SI (m, m/s, s); world frame +Y up, the human faces +Z.
 */

type Vec3 = [number, number, number];

/** Gravity (m/s², −Y), as the model's (sim-wasm/src/dynamics/model.rs) that the ball falls under. */
export const GRAVITY = 9.81;

/**
 * Where a ball at `pos` (m) with velocity `vel` (m/s) crosses the plane z = `planeZ` on its
 * ballistic path — or `pos` itself when it is slower than 0.5 m/s, not coming toward the
 * human (v_z ≥ 0) or already past the plane.
 */
export function interceptPoint(pos: readonly number[], vel: readonly number[], planeZ: number): Vec3 {
  const here: Vec3 = [pos[0], pos[1], pos[2]];
  if (!(Math.hypot(vel[0], vel[1], vel[2]) > 0.5 && vel[2] < 0 && pos[2] > planeZ)) return here;
  const t = (planeZ - pos[2]) / vel[2];
  return [pos[0] + vel[0] * t, Math.max(0, pos[1] + vel[1] * t - 0.5 * GRAVITY * t * t), planeZ];
}
