/**
 * Dragging a point in 3-D with a 2-D pointer: the point moves in the plane through it that
 * faces the camera (normal = the camera's viewing direction), so it stays under the
 * pointer at a constant depth. Pure maths on [x, y, z] arrays (m), apart from turning a
 * canvas pixel into a camera ray.
 */
import * as THREE from 'three/webgpu';
import type { Vec3 } from '../math/vec3';


/** A plane n·x = d (n a unit vector). */
export interface Plane {
  normal: Vec3;
  offset: number;
}

/** A ray origin + t·direction, t ≥ 0 (direction a unit vector). */
export interface Ray {
  origin: Vec3;
  direction: Vec3;
}

const dot = (a: readonly number[], b: readonly number[]): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** The plane through `point` whose normal is the camera's viewing direction `forward` (any length > 0). */
export function cameraFacingPlane(forward: readonly number[], point: readonly number[]): Plane {
  const length = Math.hypot(forward[0], forward[1], forward[2]);
  if (!(length > 0)) throw new Error(`cameraFacingPlane: the viewing direction must be non-zero, got [${forward.join(', ')}]`);
  const normal: Vec3 = [forward[0] / length, forward[1] / length, forward[2] / length];
  return { normal, offset: dot(normal, point) };
}

/**
 * Where `ray` meets `plane`, or null when it runs parallel to it (|cos| < 1e-6) or meets
 * it behind the origin.
 */
export function intersectPlane(ray: Ray, plane: Plane): Vec3 | null {
  const along = dot(plane.normal, ray.direction);
  if (Math.abs(along) < 1e-6) return null;
  const t = (plane.offset - dot(plane.normal, ray.origin)) / along;
  if (t < 0) return null;
  const { origin: o, direction: d } = ray;
  return [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];
}

/** The camera ray through canvas pixel (x, y) (CSS px, top-left origin) of a width × height canvas. */
export function pointerRay(camera: THREE.Camera, x: number, y: number, width: number, height: number): Ray {
  camera.updateMatrixWorld();
  const ndc = new THREE.Vector2((x / width) * 2 - 1, 1 - (y / height) * 2);
  const caster = new THREE.Raycaster();
  caster.setFromCamera(ndc, camera);
  const { origin, direction } = caster.ray;
  return { origin: [origin.x, origin.y, origin.z], direction: [direction.x, direction.y, direction.z] };
}

/**
 * A drag in progress: it keeps the offset between the grabbed point on the plane and the
 * dragged point, so the point does not jump to the pointer when grabbed off-centre.
 */
export class PlaneDrag {
  private readonly grab: Vec3;

  /** Start dragging the point `start` (on `plane`) with the pointer's ray `ray`. */
  constructor(
    readonly plane: Plane,
    private readonly start: Vec3,
    ray: Ray,
  ) {
    this.grab = intersectPlane(ray, plane) ?? [...start];
  }

  /** Where the dragged point is for the pointer's ray now (null: the ray misses the plane). */
  moveTo(ray: Ray): Vec3 | null {
    const hit = intersectPlane(ray, this.plane);
    if (hit === null) return null;
    return [this.start[0] + hit[0] - this.grab[0], this.start[1] + hit[1] - this.grab[1], this.start[2] + hit[2] - this.grab[2]];
  }
}

/**
 * Whether canvas pixel (x, y) grabs a sphere drawn at `centre` (px, null when behind the
 * camera) with an on-screen radius of `radius` px: within the radius, or within `minimum`
 * px for a sphere drawn small.
 */
export function grabsSphere(x: number, y: number, centre: readonly [number, number] | null, radius: number, minimum = 12): boolean {
  if (centre === null) return false;
  return Math.hypot(x - centre[0], y - centre[1]) <= Math.max(radius, minimum);
}
