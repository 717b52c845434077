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

/**
 * The plane z the oracle meets a flying ball on with one limb: the farthest z ∈ [nearZ, farZ]
 * (searched from farZ down in steps of `stepZ`) whose crossing lies within `reach` of the
 * limb's root (shoulder or hip) and which the end effector, at `handSpeed` (m/s) in a straight
 * line, gets to before the ball — met farther out, a slowed ball has farther to fall before
 * the trunk; nearZ when no plane qualifies. Chosen once per throw (the cycle keeps it), so the
 * target does not run back and forth as the limb nears it.
 */
export function interceptPlaneZ(
  pos: readonly number[],
  vel: readonly number[],
  root: readonly number[],
  reach: number,
  effector: readonly number[],
  handSpeed: number,
  nearZ: number,
  farZ: number,
  gravity: number,
  stepZ = 0.02,
): number {
  for (let k = 0; farZ - k * stepZ > nearZ; k++) {
    const z = farZ - k * stepZ;
    if (!(vel[2] < 0 && pos[2] > z)) continue;
    const p = interceptPoint(pos, vel, z, gravity, 0);
    const inReach = Math.hypot(p[0] - root[0], p[1] - root[1], p[2] - root[2]) <= reach;
    const inTime = (pos[2] - z) / -vel[2] >= Math.hypot(p[0] - effector[0], p[1] - effector[1], p[2] - effector[2]) / handSpeed;
    if (inReach && inTime) return z;
  }
  return nearZ;
}
