/**
 * Picking a muscle under the pointer: every muscle path (a polyline of world points) is
 * projected to canvas pixels and the nearest segment in screen space wins, if it lies within
 * a few pixels. Screen space rather than a 3-D ray test, so thin lines are as easy to hit
 * near the camera as far from it. Pure math apart from the camera projection.
 */
import * as THREE from 'three/webgpu';

/** How close (CSS px) the pointer must come to a muscle line to pick it. */
export const PICK_THRESHOLD_PX = 8;

/** Distance (px) from point p to the segment a–b, all in pixels. */
export function distanceToSegment(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const lengthSquared = dx * dx + dy * dy;
  const t = lengthSquared > 0 ? Math.min(1, Math.max(0, ((px - ax) * dx + (py - ay) * dy) / lengthSquared)) : 0;
  return Math.hypot(px - (ax + t * dx), py - (ay + t * dy));
}

/**
 * Project world points (m, 3 per point) to CSS pixels of a `width` × `height` canvas
 * (origin top-left, y down): 2 per point in `out`; a point behind the camera gets NaN.
 */
export function projectToScreen(
  points: ArrayLike<number>,
  camera: THREE.Camera,
  width: number,
  height: number,
  out = new Float32Array((points.length / 3) * 2),
): Float32Array {
  const v = new THREE.Vector3();
  const view = new THREE.Vector3();
  for (let i = 0, n = points.length / 3; i < n; i++) {
    v.set(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    view.copy(v).applyMatrix4(camera.matrixWorldInverse);
    if (view.z >= 0) {
      out[2 * i] = Number.NaN; // at or behind the camera plane
      out[2 * i + 1] = Number.NaN;
      continue;
    }
    v.project(camera);
    out[2 * i] = ((v.x + 1) / 2) * width;
    out[2 * i + 1] = ((1 - v.y) / 2) * height;
  }
  return out;
}

/** The polyline nearest the pointer, and its distance (px). */
export interface Pick {
  index: number;
  distance: number;
}

/**
 * Nearest polyline to (x, y) among polylines k = offsets[k] … offsets[k+1]−1 of `screen`
 * (2 per point, px; NaN points are skipped), if within `threshold` px; else null.
 * `eligible(k)` can exclude polylines (e.g. hidden groups).
 */
export function nearestPolyline(
  screen: ArrayLike<number>,
  offsets: ArrayLike<number>,
  x: number,
  y: number,
  threshold = PICK_THRESHOLD_PX,
  eligible: (k: number) => boolean = () => true,
): Pick | null {
  let best: Pick | null = null;
  for (let k = 0; k + 1 < offsets.length; k++) {
    if (!eligible(k)) continue;
    for (let p = offsets[k]; p + 1 < offsets[k + 1]; p++) {
      const ax = screen[2 * p];
      const ay = screen[2 * p + 1];
      const bx = screen[2 * p + 2];
      const by = screen[2 * p + 3];
      if (!(Number.isFinite(ax) && Number.isFinite(ay) && Number.isFinite(bx) && Number.isFinite(by))) continue;
      const distance = distanceToSegment(x, y, ax, ay, bx, by);
      if (distance <= threshold && (best === null || distance < best.distance)) best = { index: k, distance };
    }
  }
  return best;
}
