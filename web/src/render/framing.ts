/**
 * Framing: where to put a camera of fixed orientation so that given world points project
 * inside a given rectangle of the screen (the part of the view no panel covers), as large as
 * they can. Units: metres, world frame +Y up; screen rectangles in normalised device
 * coordinates (x right, y up, −1…1).
 *
 * For a camera at c looking along f (right r, up u), a point p lies at x = (p − c)·r,
 * y = (p − c)·u, depth z = (p − c)·f, and inside the rectangle when
 * left·tx·z ≤ x ≤ right·tx·z and bottom·ty·z ≤ y ≤ top·ty·z (tx, ty the tangents of the
 * half fields of view). Every bound is linear in the camera's coordinates (a, b, w) =
 * (c·r, c·u, c·f), so the closest camera (largest w) has a closed form: per axis, the bounds on
 * a (or b) meet when w = W_axis; the camera takes w = min(W_x, W_y) and, on each axis, the middle
 * of the range of a (or b) left at that w, centring the points where they have room.
 */
import type { Vec3 } from '../math/vec3';

/** A screen rectangle in normalised device coordinates (left < right, bottom < top). */
export interface NdcRect {
  left: number;
  right: number;
  bottom: number;
  top: number;
}

export interface Framing {
  /** The camera's position (m, world). */
  position: Vec3;
  /** The point to orbit about: the points' centre, moved onto the camera's axis (m, world). */
  target: Vec3;
}

const dot = (p: readonly number[], q: readonly number[]) => p[0] * q[0] + p[1] * q[1] + p[2] * q[2];

function normalise(v: readonly number[], what: string): Vec3 {
  const n = Math.hypot(v[0], v[1], v[2]);
  if (!(n > 1e-12)) throw new RangeError(`framing: ${what} has no direction`);
  return [v[0] / n, v[1] / n, v[2] / n];
}

/** The camera's right and up axes for `forward` with world up +Y (forward not vertical). */
export function cameraAxes(forward: readonly number[]): { f: Vec3; r: Vec3; u: Vec3 } {
  const f = normalise(forward, 'the view direction');
  const r = normalise([-f[2], 0, f[0]], 'the view direction (straight up or down)'); // f × (0, 1, 0)
  const u: Vec3 = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
  return { f, r, u };
}

/**
 * The closest camera looking along `forward` whose view (vertical field of view `fovYDeg`,
 * width / height `aspect`) shows every point of `points` inside `rect` (see the header).
 */
export function frameCamera(points: readonly (readonly number[])[], forward: readonly number[], fovYDeg: number, aspect: number, rect: NdcRect): Framing {
  if (points.length === 0) throw new RangeError('framing: no points to frame');
  if (!(rect.left < rect.right && rect.bottom < rect.top)) throw new RangeError(`framing: empty screen rectangle ${JSON.stringify(rect)}`);
  const { f, r, u } = cameraAxes(forward);
  const ty = Math.tan((fovYDeg * Math.PI) / 360);
  const tx = ty * aspect;
  // Per axis: the range of the camera's coordinate left at depth w is [lo + k_hi·w, hi + k_lo·w].
  const axis = (e: Vec3, t: number, low: number, high: number) => {
    let lo = -Infinity; // max over p of (p·e − high·t·p·f)
    let hi = Infinity; // min over p of (p·e − low·t·p·f)
    for (const p of points) {
      const pe = dot(p, e);
      const pf = dot(p, f);
      lo = Math.max(lo, pe - high * t * pf);
      hi = Math.min(hi, pe - low * t * pf);
    }
    return { lo, hi, kLo: low * t, kHi: high * t, wMax: (hi - lo) / ((high - low) * t) };
  };
  const x = axis(r, tx, rect.left, rect.right);
  const y = axis(u, ty, rect.bottom, rect.top);
  const w = Math.min(x.wMax, y.wMax);
  const middle = (s: typeof x) => 0.5 * (s.lo + s.kHi * w + (s.hi + s.kLo * w));
  const a = middle(x);
  const b = middle(y);
  const position: Vec3 = [a * r[0] + b * u[0] + w * f[0], a * r[1] + b * u[1] + w * f[1], a * r[2] + b * u[2] + w * f[2]];
  const centre = [0, 1, 2].map((k) => points.reduce((sum, p) => sum + p[k], 0) / points.length);
  const depth = dot(centre, f) - w;
  const target: Vec3 = [position[0] + depth * f[0], position[1] + depth * f[1], position[2] + depth * f[2]];
  return { position, target };
}

/** Where `point` projects for a camera at `position` looking along `forward` (NDC, and its depth, m). */
export function projectNdc(point: readonly number[], position: readonly number[], forward: readonly number[], fovYDeg: number, aspect: number): [number, number, number] {
  const { f, r, u } = cameraAxes(forward);
  const d = [point[0] - position[0], point[1] - position[1], point[2] - position[2]];
  const ty = Math.tan((fovYDeg * Math.PI) / 360);
  const z = dot(d, f);
  return [dot(d, r) / (z * ty * aspect), dot(d, u) / (z * ty), z];
}

/**
 * The NDC rectangle of the CSS-pixel rectangle `area` inside a canvas of `width` × `height`
 * px, shrunk on every side by `margin` of its own size (so the points do not touch its edges).
 */
export function ndcOfArea(area: { left: number; top: number; width: number; height: number }, width: number, height: number, margin = 0): NdcRect {
  const mx = margin * area.width;
  const my = margin * area.height;
  return {
    left: (2 * (area.left + mx)) / width - 1,
    right: (2 * (area.left + area.width - mx)) / width - 1,
    top: 1 - (2 * (area.top + my)) / height,
    bottom: 1 - (2 * (area.top + area.height - my)) / height,
  };
}

/** The 8 corners of the axis-aligned box min…max (m). */
export function boxCorners(min: readonly number[], max: readonly number[]): Vec3[] {
  const corners: Vec3[] = [];
  for (const x of [min[0], max[0]]) for (const y of [min[1], max[1]]) for (const z of [min[2], max[2]]) corners.push([x, y, z]);
  return corners;
}
