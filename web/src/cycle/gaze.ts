/**
 * Where a foveation answer sends the eye. The foveation nets answer where the ball lies on
 * the retina: the retinal angles (α toward the eye's left, β up; rad) an eye at (0, 0) would
 * turn by, in the eye's own frame (sim-wasm `Eye::retinal_angles`, the labels of
 * retina::synth). The retina does not see the eye's angles, and away from (0, 0) the same
 * retinal offset needs another change of them (at φ = 60° a horizontal offset α needs about
 * 2α of θ), so the saccade target composes the answer with the eye's rotation — the eye
 * angles the controller set itself (an efference copy), not something the nets must guess.
 *
 * Angles as sim-wasm/src/retina/eye.rs: gaze = (sin θ cos φ, sin φ, cos θ cos φ) in the
 * skull, eye frame columns (left, up, gaze) = R_y(θ)·R_x(−φ).
 */
import { simConstants } from '../sim/simulation';

/** The eye angles [θ, φ] (rad, in the skull, clamped to ±MAX_EYE_ANGLE, the sim's eye limit) that look along retinal angles (α, β) of an eye at (θ, φ): `Eye::target_after`. */
export function saccadeTarget(theta: number, phi: number, alpha: number, beta: number): [number, number] {
  const [sa, ca, sb, cb] = [Math.sin(alpha), Math.cos(alpha), Math.sin(beta), Math.cos(beta)];
  const [st, ct, sp, cp] = [Math.sin(theta), Math.cos(theta), Math.sin(phi), Math.cos(phi)];
  // R(θ, φ)·(sin α cos β, sin β, cos α cos β), R's columns (left, up, gaze).
  const [ex, ey, ez] = [sa * cb, sb, ca * cb];
  const x = ct * ex - st * sp * ey + st * cp * ez;
  const y = cp * ey + sp * ez;
  const z = -st * ex - ct * sp * ey + ct * cp * ez;
  return [clampEyeAngle(Math.atan2(x, z)), clampEyeAngle(Math.atan2(y, Math.hypot(x, z)))];
}

/** An eye angle clamped to the eye's range, ±MAX_EYE_ANGLE of the sim (rad). */
export function clampEyeAngle(x: number): number {
  const max = simConstants().MAX_EYE_ANGLE;
  return Math.min(max, Math.max(-max, x));
}
