/**
 * Small geometry primitives the bone builders are made of: ellipsoids, tapered rods,
 * tubes along curves and convex plates, normalised to indexed position + normal
 * BufferGeometries so that any mix of them can be merged into one mesh per body and
 * material. Units: metres.
 */
import * as THREE from 'three/webgpu';
import { ConvexGeometry } from 'three/addons/geometries/ConvexGeometry.js';
import { mergeGeometries, mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';

/** A bone's geometry, split by material; every part is in the body's own frame. */
export interface BoneParts {
  /** Ivory bone: closed surfaces, drawn front faces only. */
  bone: THREE.BufferGeometry;
  /** Open bone surfaces seen from both sides (the iliac wings); kept small, as
   * double-sided drawing doubles the fill cost. */
  shell?: THREE.BufferGeometry;
  /** Cartilage: intervertebral discs, costal cartilage (bluish white). */
  cartilage?: THREE.BufferGeometry;
  /** Dark cavities: eye sockets, the nasal aperture. */
  cavity?: THREE.BufferGeometry;
}

/** A capsule in a body (or the world) frame: segment a → b (m), radius (m). */
export interface Capsule {
  a: THREE.Vector3;
  b: THREE.Vector3;
  radius: number;
}

/** Shorthand for a point, m. */
export type Point = readonly [number, number, number];

// Segment counts are kept low: the whole skeleton is ~50 bodies drawn twice per frame
// (shadow and colour pass), and software rasterisers (SwiftShader in CI) feel every triangle.
const ROD_SEGMENTS = 7;
const SPHERE_WIDTH_SEGMENTS = 12;
const BALL_SEGMENTS = 10;
const NEG_Y = new THREE.Vector3(0, -1, 0);
const UP = new THREE.Vector3(0, 1, 0);

/** Drop the uv attribute and index every part, so that any parts can be merged. */
export function plain(geometry: THREE.BufferGeometry): THREE.BufferGeometry {
  geometry.deleteAttribute('uv');
  if (!geometry.getAttribute('normal')) geometry.computeVertexNormals();
  if (geometry.index) return geometry;
  const indexed = mergeVertices(geometry); // flat-shaded hulls keep their per-face vertices
  geometry.dispose();
  return indexed;
}

/** Merge parts into one geometry (the parts are disposed). Throws if `parts` is empty. */
export function merge(parts: THREE.BufferGeometry[]): THREE.BufferGeometry {
  if (parts.length === 0) throw new Error('merge: no geometry parts');
  const merged = mergeGeometries(parts.map(plain));
  if (merged === null) throw new Error('merge: the bone parts have incompatible attributes');
  parts.forEach((part) => part.dispose());
  return merged;
}

/** An ellipsoid with semi-axes `radii` (m) centred at `centre` (m). */
export function ellipsoid(centre: Point, radii: Point, segments = SPHERE_WIDTH_SEGMENTS): THREE.BufferGeometry {
  const sphere = new THREE.SphereGeometry(1, segments, Math.max(5, Math.round(segments * 0.65)));
  sphere.scale(radii[0], radii[1], radii[2]);
  sphere.translate(centre[0], centre[1], centre[2]);
  return sphere;
}

/** A sphere of radius `radius` (m) at `centre`. */
export function ball(centre: Point, radius: number): THREE.BufferGeometry {
  return ellipsoid(centre, [radius, radius, radius], BALL_SEGMENTS);
}

/**
 * A tapered rod from `a` to `b` (m) with end radii `ra`, `rb` (m), capped with
 * spheres so joined rods read as one smooth bone.
 */
export function rod(a: Point, b: Point, ra: number, rb = ra, segments = ROD_SEGMENTS): THREE.BufferGeometry {
  return polyRod([a, b], ra, rb, segments);
}

/**
 * A chain of rods through `points` (m) with radii interpolated from `r0` to `r1` (m):
 * one sphere per point and an open tapered cylinder between neighbours.
 */
export function polyRod(points: readonly Point[], r0: number, r1 = r0, segments = ROD_SEGMENTS): THREE.BufferGeometry {
  const last = Math.max(1, points.length - 1);
  const radius = (i: number): number => r0 + ((r1 - r0) * i) / last;
  const parts: THREE.BufferGeometry[] = points.map(([x, y, z], i) =>
    new THREE.SphereGeometry(radius(i), segments, 4).translate(x, y, z),
  );
  for (let i = 0; i + 1 < points.length; i++) {
    const [a, b] = [points[i], points[i + 1]];
    const axis = new THREE.Vector3(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const length = axis.length();
    if (length < 1e-9) continue;
    // CylinderGeometry runs along +Y, top radius first.
    const shaft = new THREE.CylinderGeometry(radius(i + 1), radius(i), length, segments, 1, true);
    shaft.translate(0, length / 2, 0);
    shaft.applyQuaternion(new THREE.Quaternion().setFromUnitVectors(UP, axis.divideScalar(length)));
    parts.push(shaft.translate(a[0], a[1], a[2]));
  }
  return merge(parts);
}

/** A tube of radius `radius` (m) along `point(t)`, t in [0, 1] (ribs, clavicles). */
export function tube(point: (t: number) => Point, radius: number, segments = 20): THREE.BufferGeometry {
  return new THREE.TubeGeometry(new PathCurve(point), segments, radius, 5, false);
}

/** A three.js curve from a point function, t in [0, 1]. */
class PathCurve extends THREE.Curve<THREE.Vector3> {
  constructor(private readonly point: (t: number) => Point) {
    super();
  }
  override getPoint(t: number, target = new THREE.Vector3()): THREE.Vector3 {
    return target.set(...this.point(t));
  }
}

/** The convex hull of `points` (m): flat plates such as the scapula. */
export function hull(points: readonly Point[]): THREE.BufferGeometry {
  return new ConvexGeometry(points.map((p) => new THREE.Vector3(...p)));
}

/**
 * Move a geometry built in the canonical bone frame (proximal joint at the origin,
 * the bone along −Y, X the flexion axis, Z anterior) onto the segment a→b (m).
 * For limbs b − a is along −Y already, so the frame is kept as is.
 */
export function placeAlong(geometry: THREE.BufferGeometry, a: THREE.Vector3, b: THREE.Vector3): THREE.BufferGeometry {
  const direction = new THREE.Vector3().subVectors(b, a);
  const length = direction.length();
  if (length > 1e-9) {
    geometry.applyQuaternion(new THREE.Quaternion().setFromUnitVectors(NEG_Y, direction.divideScalar(length)));
  }
  return geometry.translate(a.x, a.y, a.z);
}

/** The plain capsule, for bodies without a bone model. */
export function capsuleGeometry({ a, b, radius }: Capsule): THREE.BufferGeometry {
  const length = a.distanceTo(b);
  const geometry = new THREE.CapsuleGeometry(radius, length, 6, 16);
  return placeAlong(geometry.translate(0, -length / 2, 0), a, b);
}
