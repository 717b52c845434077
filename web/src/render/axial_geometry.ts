/**
 * The fixed axial skeleton, procedurally, from the simulator's fixed capsules
 * (fixed_shapes(), world frame, m): the trunk capsule becomes the thoracic and lumbar
 * spine, twelve pairs of ribs with costal cartilage and the sternum; the shoulder
 * capsule becomes the clavicles and scapulae; the hip capsule the pelvis and sacrum.
 *
 * fixed_shapes() carries no names, so the capsules are told apart by shape: the vertical
 * one is the trunk, the horizontal one above the trunk's middle is the shoulder girdle,
 * the horizontal one below it the pelvis. Unrecognised capsules stay capsules.
 * Sizes are multiples of each capsule's radius r, so they follow the anthropometry.
 */
import * as THREE from 'three/webgpu';
import {
  type BoneParts,
  type Capsule,
  type Point,
  ball,
  capsuleGeometry,
  ellipsoid,
  hull,
  merge,
  polyRod,
  rod,
  tube,
} from './bone_primitives';

/** Which fixed capsule is which. */
export interface AxialCapsules {
  trunk?: Capsule;
  shoulders?: Capsule;
  pelvis?: Capsule;
  other: Capsule[];
}

const VERTEBRAE = 17; // T1…T12, L1…L5
const THORACIC_FRACTION = 0.7; // of the spine's height
/** Rib half-widths and half-depths (× trunk r), rib 1 (top) … rib 12. */
const RIB_WIDTH = [0.46, 0.63, 0.75, 0.84, 0.9, 0.95, 0.98, 1.0, 0.99, 0.95, 0.86, 0.76];
const RIB_DEPTH = [0.42, 0.52, 0.6, 0.66, 0.7, 0.72, 0.72, 0.7, 0.67, 0.62, 0.52, 0.46];

/** Sort fixed capsules into trunk, shoulder girdle and pelvis by orientation and height. */
export function classifyFixed(capsules: readonly Capsule[]): AxialCapsules {
  const vertical = (c: Capsule): boolean => Math.abs(c.b.y - c.a.y) > Math.hypot(c.b.x - c.a.x, c.b.z - c.a.z);
  const trunk = capsules.find(vertical);
  const out: AxialCapsules = { trunk, other: [] };
  const middle = trunk ? (trunk.a.y + trunk.b.y) / 2 : 0.8;
  for (const capsule of capsules) {
    if (capsule === trunk) continue;
    const high = (capsule.a.y + capsule.b.y) / 2 > middle;
    if (!vertical(capsule) && high && !out.shoulders) out.shoulders = capsule;
    else if (!vertical(capsule) && !high && !out.pelvis) out.pelvis = capsule;
    else out.other.push(capsule);
  }
  return out;
}

/** Bone geometry (world frame) for every fixed capsule. */
export function axialSkeletonParts(capsules: readonly Capsule[]): BoneParts[] {
  const { trunk, shoulders, pelvis, other } = classifyFixed(capsules);
  const parts: BoneParts[] = other.map((capsule) => ({ bone: capsuleGeometry(capsule) }));
  let sternumTop: THREE.Vector3 | undefined;
  if (trunk) {
    const thorax = thoraxParts(trunk);
    sternumTop = thorax.sternumTop;
    parts.push(thorax.parts);
  }
  if (shoulders) parts.push({ bone: shoulderGirdle(shoulders, sternumTop) });
  if (pelvis) parts.push(pelvisParts(pelvis));
  return parts;
}

/** Spine, ribs, costal cartilage and sternum from the vertical trunk capsule. */
function thoraxParts(trunk: Capsule): { parts: BoneParts; sternumTop: THREE.Vector3 } {
  const r = trunk.radius;
  const [low, high] = trunk.a.y < trunk.b.y ? [trunk.a, trunk.b] : [trunk.b, trunk.a];
  const x0 = low.x;
  // T1 sits just above the capsule's top, meeting C7; L5 meets the sacrum at its base.
  const top = high.y + 0.75 * r;
  const bottom = low.y;
  const zTop = high.z - 0.07 * r;
  /** Spine curve at t ∈ [0, 1] (T1 → L5): thoracic kyphosis back, lumbar lordosis. */
  const spineZ = (t: number): number => {
    if (t < THORACIC_FRACTION) return zTop - 0.36 * r * Math.sin((Math.PI * t) / THORACIC_FRACTION);
    const u = (t - THORACIC_FRACTION) / (1 - THORACIC_FRACTION);
    return zTop - 0.15 * r * u + 0.12 * r * Math.sin(Math.PI * u);
  };
  const spacing = (top - bottom) / VERTEBRAE;

  const bone: THREE.BufferGeometry[] = [];
  const cartilage: THREE.BufferGeometry[] = [];
  for (let i = 0; i < VERTEBRAE; i++) {
    const t = i / (VERTEBRAE - 1);
    const y = top - (i + 0.5) * spacing;
    const z = spineZ(t);
    const rb = (0.1 + 0.07 * t) * r; // vertebral bodies grow towards the lumbar spine
    bone.push(new THREE.CylinderGeometry(rb, rb, 0.62 * spacing, 10).translate(x0, y, z + 0.3 * rb));
    const disc = new THREE.CylinderGeometry(0.95 * rb, 0.95 * rb, 0.3 * spacing, 10, 1, true);
    cartilage.push(disc.translate(x0, y - 0.5 * spacing, z + 0.3 * rb));
    bone.push(rod([x0, y, z - 1.1 * rb], [x0, y - 0.9 * spacing, z - 2.2 * rb], 0.24 * rb, 0.14 * rb)); // spinous
    if (t >= THORACIC_FRACTION) {
      // Lumbar transverse processes (in the thorax the ribs sit there).
      bone.push(rod([x0 - 1.7 * rb, y, z - 0.6 * rb], [x0 + 1.7 * rb, y, z - 0.6 * rb], 0.16 * rb));
    }
  }

  // Ribs: from the spine round the side to the front, sloping down anteriorly.
  const fronts: Point[] = [];
  for (let i = 0; i < RIB_WIDTH.length; i++) {
    const t = (i + 0.5) / (VERTEBRAE - 1);
    const y = top - (i + 0.9) * spacing;
    const zs = spineZ(t);
    const w = RIB_WIDTH[i] * 1.05 * r;
    const d = RIB_DEPTH[i] * r;
    const zc = zs + 0.8 * d;
    const drop = (0.5 + 0.025 * i) * r;
    const end = i < 7 ? 0.9 : i < 10 ? 0.84 : 0.55 - 0.08 * (i - 10); // fraction of π
    for (const side of [1, -1]) {
      const at = (phi: number): Point => [
        x0 + side * (0.12 * r + (w - 0.12 * r) * Math.sin(phi)),
        y - (drop * (1 - Math.cos(phi))) / 2,
        zc - d * Math.cos(phi),
      ];
      bone.push(tube((s) => at(Math.PI * end * s), (0.035 + 0.002 * Math.min(i, 6)) * r, 14));
      if (side === 1) fronts.push(at(Math.PI * end));
      if (i < 10) {
        // Costal cartilage to the sternum (ribs 1–7) or up the costal arch (8–10).
        const from = at(Math.PI * end);
        const target = i < 7 ? i : 6;
        cartilage.push(tube((s) => cartilagePoint(from, fronts, target, side, s, x0, r), 0.03 * r, 8));
      }
    }
  }

  // Sternum: manubrium at rib 1, body down to rib 7, a flat plate in front of the ribs.
  const sternumAt = (i: number, dy = 0): Point => [x0, fronts[i][1] + dy, fronts[i][2] + 0.1 * r];
  const [m, body, tip] = [sternumAt(0, 0.08 * r), sternumAt(2), sternumAt(6, -0.1 * r)];
  const plate = (p: Point, halfWidth: number): Point[] => [
    [x0 - halfWidth, p[1], p[2] - 0.04 * r],
    [x0 + halfWidth, p[1], p[2] - 0.04 * r],
    [x0 - halfWidth, p[1], p[2] + 0.04 * r],
    [x0 + halfWidth, p[1], p[2] + 0.04 * r],
  ];
  bone.push(hull([...plate(m, 0.2 * r), ...plate(sternumAt(1), 0.14 * r)]));
  bone.push(hull([...plate(sternumAt(1, -0.05 * r), 0.11 * r), ...plate(body, 0.12 * r), ...plate(tip, 0.1 * r)]));
  bone.push(rod(tip, [x0, tip[1] - 0.25 * r, tip[2] + 0.02 * r], 0.05 * r, 0.03 * r)); // xiphoid

  return { parts: { bone: merge(bone), cartilage: merge(cartilage) }, sternumTop: new THREE.Vector3(...m) };
}

/** A point on a costal cartilage from a rib's front end to the sternum edge (s ∈ [0, 1]). */
function cartilagePoint(
  from: Point,
  fronts: readonly Point[],
  target: number,
  side: number,
  s: number,
  x0: number,
  r: number,
): Point {
  const goal = fronts[Math.min(target, fronts.length - 1)] ?? from;
  const to: Point = [x0 + side * 0.12 * r, goal[1] - (target === 6 ? 0.1 * r : 0), goal[2] + 0.08 * r];
  // Ease in height so the cartilage runs medially first, then up (the costal arch).
  const k = s * s * (3 - 2 * s);
  return [from[0] + (to[0] - from[0]) * s, from[1] + (to[1] - from[1]) * k, from[2] + (to[2] - from[2]) * s];
}

/** Clavicles and scapulae from the horizontal shoulder capsule (half-length to each shoulder). */
function shoulderGirdle(capsule: Capsule, sternumTop?: THREE.Vector3): THREE.BufferGeometry {
  const r = capsule.radius;
  const c = new THREE.Vector3().addVectors(capsule.a, capsule.b).multiplyScalar(0.5);
  const half = capsule.a.distanceTo(capsule.b) / 2;
  const parts: THREE.BufferGeometry[] = [];
  for (const side of [1, -1]) {
    /** A point relative to this side's capsule end, in units of r. */
    const g = (dx: number, dy: number, dz: number): Point => [c.x + side * (half + dx * r), c.y + dy * r, c.z + dz * r];
    const sternal: Point = sternumTop
      ? [sternumTop.x + side * 0.3 * r, sternumTop.y, sternumTop.z]
      : g(-2.2, -0.3, 1.5);
    // Clavicle: an S from the manubrium, bowed forward, to the acromion.
    parts.push(polyRod([sternal, g(-1.0, 0.2, 1.2), g(0.0, 0.35, 0.55), g(0.55, 0.36, 0.18)], 0.14 * r, 0.12 * r));
    // Scapula: a flat triangle on the back of the ribs, with its spine, acromion,
    // coracoid and the glenoid cup the humeral head sits in.
    const plate: Point[] = [g(-1.09, 0.18, -1.18), g(-0.73, -3.0, -1.6), g(0.18, -0.55, 0)];
    parts.push(hull(plate.flatMap(([x, y, z]) => [[x, y, z - 0.05 * r], [x, y, z + 0.05 * r]] as Point[])));
    parts.push(rod(g(-1.0, -0.36, -1.36), g(0.55, 0.27, -0.18), 0.1 * r, 0.12 * r)); // spine of the scapula
    parts.push(ellipsoid(g(0.64, 0.36, 0.09), [0.3 * r, 0.11 * r, 0.38 * r])); // acromion
    parts.push(rod(g(0.0, -0.36, 0), g(0.18, -0.15, 0.73), 0.1 * r, 0.07 * r)); // coracoid
    parts.push(ellipsoid(g(0.27, -0.45, 0.22), [0.1 * r, 0.32 * r, 0.24 * r])); // glenoid
  }
  return merge(parts);
}

/** Pelvis: iliac wings, sacrum and coccyx, pubic rami, acetabula, sitting bones. */
function pelvisParts(capsule: Capsule): BoneParts {
  const r = capsule.radius;
  const c = new THREE.Vector3().addVectors(capsule.a, capsule.b).multiplyScalar(0.5);
  const half = capsule.a.distanceTo(capsule.b) / 2;
  const p = (x: number, y: number, z: number): Point => [c.x + x * r, c.y + y * r, c.z + z * r];
  // Iliac wings: lathe patches (radius, height × r) round the pelvic axis, flattened front
  // to back, one per side, open in front and behind where the sacrum closes the ring.
  const profile = [[0.5, -0.95], [0.55, -0.6], [0.62, -0.3], [0.85, 0], [1.15, 0.4], [1.33, 0.8], [1.28, 0.92]].map(
    ([radius, y]) => new THREE.Vector2(radius * r, y * r),
  );
  const wings: THREE.BufferGeometry[] = [];
  for (const [start, length] of [[0.26, 0.56], [1.18, 0.56]]) {
    const wing = new THREE.LatheGeometry(profile, 16, start * Math.PI, length * Math.PI).scale(1, 1, 0.62);
    wings.push(wing.translate(c.x, c.y, c.z + 0.1 * r));
  }
  const parts: THREE.BufferGeometry[] = [];
  // Sacrum: a triangle plate curving back, tipped by the coccyx.
  parts.push(
    hull([p(-0.5, 0.6, -0.72), p(0.5, 0.6, -0.72), p(-0.45, 0.6, -0.55), p(0.45, 0.6, -0.55), p(0, -0.55, -0.55), p(0, -0.55, -0.45)]),
  );
  parts.push(polyRod([p(0, -0.55, -0.46), p(0, -0.75, -0.4), p(0, -0.85, -0.3)], 0.07 * r, 0.04 * r));
  const hipX = half / r - 0.1;
  for (const s of [1, -1]) {
    const hip = p(s * hipX, -0.3, 0.5);
    const rim = new THREE.TorusGeometry(0.3 * r, 0.07 * r, 6, 18).rotateY(Math.PI / 2); // acetabular rim
    parts.push(rim.translate(hip[0] - s * 0.05 * r, hip[1], hip[2]));
    parts.push(ellipsoid(p(s * (hipX - 0.25), -0.35, 0.35), [0.25 * r, 0.3 * r, 0.3 * r])); // acetabular mass
    // Superior pubic ramus, then the ischiopubic ramus under the obturator foramen.
    parts.push(rod(p(s * (hipX - 0.1), -0.55, 0.55), p(s * 0.12, -0.62, 0.95), 0.09 * r, 0.08 * r));
    parts.push(polyRod([p(s * 0.55, -0.9, -0.1), p(s * 0.4, -0.95, 0.45), p(s * 0.12, -0.85, 0.9)], 0.09 * r, 0.07 * r));
    parts.push(ellipsoid(p(s * 0.55, -0.9, -0.1), [0.15 * r, 0.22 * r, 0.2 * r])); // ischial tuberosity
    parts.push(ball(p(s * 0.94, 0.55, 0.57), 0.09 * r)); // anterior superior iliac spine
  }
  parts.push(ellipsoid(p(0, -0.74, 0.95), [0.14 * r, 0.16 * r, 0.08 * r])); // pubic symphysis
  return { bone: merge(parts), shell: merge(wings) };
}
