/**
 * The angle (rad) between a line of sight from `pupil` along unit `direction` and the
 * direction from `pupil` to `point` (m, world); null when the point is at the pupil.
 * No DOM, no three.js: shared by the page (vision_view, plots, page API) and the runner.
 */
export function angleToPoint(pupil: readonly number[], direction: readonly number[], point: readonly number[]): number | null {
  const d = [point[0] - pupil[0], point[1] - pupil[1], point[2] - pupil[2]];
  const length = Math.hypot(d[0], d[1], d[2]);
  if (!(length > 1e-9)) return null;
  const cos = (d[0] * direction[0] + d[1] * direction[1] + d[2] * direction[2]) / length;
  return Math.acos(Math.min(1, Math.max(-1, cos)));
}
