/**
 * Where a flying ball crosses the plane the limbs defend: its ballistic path (gravity, no
 * drag, no bounce) met with the plane z = const in front of the knees and the chest
 * (CycleParams interceptZ). The oracle feeds it the ball's true state; the DNN its perceived
 * flight (ball_track.ts).
 *
 * Units: SI (m, m/s, m/s², s); world frame +Y up, the human faces +Z.
 */
import type { Vec3 } from '../math/vec3';

/**
 * Where a ball at `pos` (m) with velocity `vel` (m/s) crosses the plane z = `planeZ` on its
 * ballistic path under `gravity` (m/s², −Y; the sim's GRAVITY) — or `pos` itself when it is
 * not faster than `minSpeed` (m/s; CycleParams flightMinSpeed), not coming toward the human
 * (v_z ≥ 0) or already past the plane. The crossing's height is kept ≥ 0 (the floor).
 */
export function interceptPoint(pos: readonly number[], vel: readonly number[], planeZ: number, gravity: number, minSpeed: number): Vec3 {
  const here: Vec3 = [pos[0], pos[1], pos[2]];
  if (!(Math.hypot(vel[0], vel[1], vel[2]) > minSpeed && vel[2] < 0 && pos[2] > planeZ)) return here;
  const t = (planeZ - pos[2]) / vel[2];
  return [pos[0] + vel[0] * t, Math.max(0, pos[1] + vel[1] * t - 0.5 * gravity * t * t), planeZ];
}
