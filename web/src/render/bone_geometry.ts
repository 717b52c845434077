/**
 * Procedural bones of the moving bodies, picked by body NAME: humerus, radius + ulna,
 * hand, femur + patella, tibia + fibula, foot, cervical vertebrae and the skull
 * (skull_geometry.ts); anything unknown falls back to its capsule.
 *
 * Every size is a multiple of the body's capsule (body_shapes(): length L = |b − a|,
 * radius r, in m), so proportions follow the simulator's anthropometry. Long bones are
 * built in the canonical frame of bone_primitives.placeAlong (joint at the origin, bone
 * along −Y, X the flexion axis, Z anterior) and `side` mirrors medial/lateral features:
 * +1 for the left limbs (lateral = +X, the human's left), −1 for the right ones. The
 * limbs' zero pose is the anatomical position: palms and feet face forward (+Z).
 */
import * as THREE from 'three/webgpu';
import {
  type BoneParts,
  type Capsule,
  type Point,
  ball,
  capsuleGeometry,
  ellipsoid,
  merge,
  placeAlong,
  polyRod,
  rod,
} from './bone_primitives';
import { skullParts } from './skull_geometry';

/** What bone a body name stands for. */
export type BoneKind = 'humerus' | 'forearm' | 'hand' | 'femur' | 'tibia' | 'foot' | 'vertebra' | 'skull' | 'capsule';

const KIND_BY_SUFFIX: readonly [string, BoneKind][] = [
  ['upper_arm', 'humerus'],
  ['forearm', 'forearm'],
  ['hand', 'hand'],
  ['thigh', 'femur'],
  ['shank', 'tibia'],
  ['foot', 'foot'],
];

/** The bone kind and side (+1 left, −1 right, 0 midline) of a body name. */
export function boneKindOf(name: string): { kind: BoneKind; side: number } {
  const side = name.startsWith('left_') ? 1 : name.startsWith('right_') ? -1 : 0;
  if (side !== 0) {
    const match = KIND_BY_SUFFIX.find(([suffix]) => name.endsWith(`_${suffix}`));
    return { kind: match ? match[1] : 'capsule', side };
  }
  if (name === 'skull') return { kind: 'skull', side: 0 };
  if (/^c[1-7]$/.test(name)) return { kind: 'vertebra', side: 0 };
  return { kind: 'capsule', side: 0 };
}

/**
 * The bone geometry of body `name` in its own frame, or null for a body without a shape
 * (radius 0: the massless links of 3-DOF joints). `eyes` (skull frame, m) place the orbits.
 */
export function bodyBoneParts(name: string, capsule: Capsule, eyes: readonly THREE.Vector3[] = []): BoneParts | null {
  if (!(capsule.radius > 0)) return null;
  const { kind, side } = boneKindOf(name);
  const L = capsule.a.distanceTo(capsule.b);
  const r = capsule.radius;
  const along = (geometry: THREE.BufferGeometry): BoneParts => ({ bone: placeAlong(geometry, capsule.a, capsule.b) });
  switch (kind) {
    case 'humerus':
      return along(humerus(L, r, side));
    case 'forearm':
      return along(forearm(L, r, side));
    case 'hand':
      return along(hand(L, r, side));
    case 'femur':
      return along(femur(L, r, side));
    case 'tibia':
      return along(tibia(L, r, side));
    case 'foot':
      return { bone: foot(capsule, side) };
    case 'vertebra':
      return vertebra(capsule);
    case 'skull':
      return skullParts(capsule, eyes);
    case 'capsule':
      return { bone: capsuleGeometry(capsule) };
  }
}

/** Humerus: head in the shoulder joint, tubercles, a thin shaft, the elbow's condyles. */
function humerus(L: number, r: number, s: number): THREE.BufferGeometry {
  return merge([
    ball([-0.12 * s * r, 0, -0.08 * r], 0.55 * r), // head, facing the glenoid
    ellipsoid([0.45 * s * r, -0.45 * r, 0.1 * r], [0.3 * r, 0.4 * r, 0.3 * r]), // greater tubercle
    polyRod([[0.1 * s * r, -0.6 * r, 0], [0.05 * s * r, -0.5 * L, 0.03 * r], [0, -L + 0.55 * r, -0.05 * r]], 0.34 * r, 0.3 * r), // shaft
    ellipsoid([0, -L + 0.38 * r, -0.05 * r], [0.7 * r, 0.3 * r, 0.3 * r]), // distal flare
    ball([0.32 * s * r, -L, 0.05 * r], 0.27 * r), // capitulum
    ellipsoid([-0.25 * s * r, -L, 0], [0.3 * r, 0.3 * r, 0.32 * r]), // trochlea
    ball([0.75 * s * r, -L + 0.15 * r, -0.05 * r], 0.14 * r), // lateral epicondyle
    ball([-0.8 * s * r, -L + 0.12 * r, -0.05 * r], 0.18 * r), // medial epicondyle
  ]);
}

/** Radius (lateral, widening distally) and ulna (medial, with the olecranon), side by side. */
function forearm(L: number, r: number, s: number): THREE.BufferGeometry {
  return merge([
    ellipsoid([-0.28 * s * r, 0.1 * r, -0.42 * r], [0.3 * r, 0.45 * r, 0.28 * r]), // olecranon
    polyRod(
      [[-0.28 * s * r, -0.2 * r, -0.25 * r], [-0.42 * s * r, -0.55 * L, -0.12 * r], [-0.5 * s * r, -L + 0.25 * r, -0.05 * r]],
      0.3 * r,
      0.2 * r,
    ), // shaft of the ulna
    ball([-0.5 * s * r, -L + 0.2 * r, -0.08 * r], 0.26 * r), // head of the ulna
    ellipsoid([0.38 * s * r, -0.1 * r, 0.05 * r], [0.3 * r, 0.18 * r, 0.3 * r]), // head of the radius
    polyRod(
      [[0.4 * s * r, -0.25 * r, 0.05 * r], [0.5 * s * r, -0.5 * L, 0.12 * r], [0.4 * s * r, -L + 0.4 * r, 0.05 * r]],
      0.2 * r,
      0.32 * r,
    ), // shaft of the radius
    ellipsoid([0.3 * s * r, -L + 0.2 * r, 0.02 * r], [0.55 * r, 0.22 * r, 0.38 * r]), // distal radius
  ]);
}

/**
 * Hand in the anatomical position: palm facing +Z, thumb lateral. Carpals, five
 * metacarpals and fingers curled slightly towards the palm.
 */
function hand(L: number, r: number, s: number): THREE.BufferGeometry {
  const parts = [ellipsoid([0, -0.09 * L, 0], [1.0 * r, 0.55 * r, 0.45 * r])]; // carpals
  // Index (lateral) … little finger (medial): x offset (× r), finger length (× L).
  const fingers: [number, number][] = [[0.72, 0.93], [0.25, 1.0], [-0.22, 0.95], [-0.66, 0.84]];
  for (const [x, reach] of fingers) {
    const knuckle: Point = [x * s * r, -0.5 * L, 0.05 * r];
    parts.push(rod([x * 0.6 * s * r, -0.2 * L, 0], knuckle, 0.17 * r, 0.15 * r)); // metacarpal
    const middle: Point = [x * 1.08 * s * r, -(0.5 + (reach - 0.5) * 0.55) * L, 0.2 * r];
    const tip: Point = [x * 1.12 * s * r, -reach * L, 0.5 * r];
    parts.push(polyRod([knuckle, middle, tip], 0.13 * r, 0.09 * r));
  }
  // Thumb: off the lateral carpals, rotated towards the palm.
  const thumb: Point[] = [
    [0.75 * s * r, -0.15 * L, 0.1 * r],
    [1.2 * s * r, -0.33 * L, 0.45 * r],
    [1.35 * s * r, -0.5 * L, 0.8 * r],
    [1.3 * s * r, -0.62 * L, 1.05 * r],
  ];
  parts.push(polyRod(thumb, 0.18 * r, 0.11 * r));
  return merge(parts);
}

/** Femur: head in the hip joint, neck, trochanters, bowed shaft, condyles, patella. */
function femur(L: number, r: number, s: number): THREE.BufferGeometry {
  return merge([
    ball([0, 0, 0], 0.42 * r), // head
    rod([0, 0, 0], [0.62 * s * r, -0.42 * r, -0.05 * r], 0.26 * r, 0.3 * r), // neck
    ellipsoid([0.85 * s * r, -0.3 * r, -0.12 * r], [0.3 * r, 0.42 * r, 0.32 * r]), // greater trochanter
    ball([0.35 * s * r, -0.95 * r, -0.25 * r], 0.17 * r), // lesser trochanter
    polyRod([[0.7 * s * r, -0.55 * r, 0], [0.35 * s * r, -0.5 * L, 0.12 * r], [0, -L + 0.6 * r, 0]], 0.27 * r, 0.3 * r),
    ellipsoid([0, -L + 0.35 * r, -0.05 * r], [0.62 * r, 0.4 * r, 0.42 * r]), // distal flare
    ball([0.4 * s * r, -L + 0.03 * r, -0.1 * r], 0.33 * r), // lateral condyle
    ball([-0.4 * s * r, -L + 0.03 * r, -0.1 * r], 0.34 * r), // medial condyle
    ellipsoid([0, -L + 0.2 * r, 0.52 * r], [0.32 * r, 0.38 * r, 0.14 * r]), // patella
  ]);
}

/** Tibia (plateau, tuberosity, shaft, medial malleolus) and the thin lateral fibula. */
function tibia(L: number, r: number, s: number): THREE.BufferGeometry {
  return merge([
    ellipsoid([0, -0.42 * r, -0.05 * r], [0.85 * r, 0.28 * r, 0.62 * r]), // plateau
    ball([0, -1.05 * r, 0.4 * r], 0.2 * r), // tuberosity
    polyRod([[0, -0.7 * r, 0.1 * r], [0, -0.5 * L, 0.15 * r], [0, -L + 0.45 * r, 0]], 0.38 * r, 0.3 * r),
    ellipsoid([0, -L + 0.35 * r, 0], [0.5 * r, 0.3 * r, 0.45 * r]), // distal end
    ball([-0.45 * s * r, -L + 0.05 * r, 0], 0.2 * r), // medial malleolus
    ball([0.7 * s * r, -0.65 * r, -0.3 * r], 0.2 * r), // head of the fibula
    rod([0.72 * s * r, -0.75 * r, -0.3 * r], [0.62 * s * r, -L + 0.25 * r, -0.12 * r], 0.11 * r, 0.13 * r),
    ball([0.62 * s * r, -L - 0.05 * r, -0.12 * r], 0.2 * r), // lateral malleolus
  ]);
}

/**
 * Foot along its capsule (heel at a, toes at b; the sole faces −Y). Talus, calcaneus,
 * midfoot, five metatarsals fanning out and the toes; the big toe is medial.
 */
function foot({ a, b, radius: r }: Capsule, s: number): THREE.BufferGeometry {
  const sole = Math.min(a.y, b.y) - r;
  const along = (t: number): number => a.z + (b.z - a.z) * t;
  const parts = [
    ellipsoid([0, -0.4 * r, 0.15 * r], [0.55 * r, 0.5 * r, 0.7 * r]), // talus, under the ankle
    ellipsoid([0.05 * s * r, sole + 0.55 * r, along(0.02)], [0.5 * r, 0.55 * r, 1.15 * r]), // calcaneus
    ellipsoid([-0.05 * s * r, sole + 0.85 * r, along(0.36)], [0.95 * r, 0.45 * r, 0.8 * r]), // tarsals
  ];
  // Big toe (medial) … little toe (lateral): x at the heads (× r), toe length, thickness (× r).
  const rays: [number, number, number][] = [
    [-0.95, 1.1, 0.28],
    [-0.42, 1.0, 0.18],
    [0.02, 0.92, 0.17],
    [0.42, 0.82, 0.16],
    [0.8, 0.7, 0.16],
  ];
  for (const [x, reach, thickness] of rays) {
    const base: Point = [x * 0.6 * s * r, sole + 0.85 * r, along(0.5)];
    const head: Point = [x * s * r, sole + 0.3 * r, along(0.84)];
    const tip: Point = [x * 1.05 * s * r, sole + 0.18 * r, along(0.84) + (b.z - a.z) * 0.2 * reach];
    parts.push(rod(base, head, thickness * r, thickness * 0.9 * r));
    const middle: Point = [(head[0] + tip[0]) / 2, sole + 0.3 * r, (head[2] + tip[2]) / 2];
    parts.push(polyRod([head, middle, tip], thickness * 0.85 * r, thickness * 0.7 * r)); // phalanges
  }
  return merge(parts);
}

/**
 * A cervical vertebra from its lateral capsule (width 2·(|b − a|/2 + r)): vertebral body
 * in front, the arch around the spinal canal, transverse and spinous processes behind,
 * and the intervertebral disc above it (cartilage).
 */
function vertebra({ a, b, radius: r }: Capsule): BoneParts {
  const c = new THREE.Vector3().addVectors(a, b).multiplyScalar(0.5);
  const halfWidth = a.distanceTo(b) / 2 + r;
  const body = new THREE.CylinderGeometry(0.75 * halfWidth, 0.75 * halfWidth, 1.3 * r, 10).scale(1, 1, 0.8);
  body.translate(c.x, c.y, c.z + 0.25 * r);
  const arch = new THREE.TorusGeometry(0.75 * r, 0.22 * r, 5, 12).rotateX(Math.PI / 2);
  arch.translate(c.x, c.y, c.z - 1.35 * r);
  const bone = merge([
    body,
    arch,
    rod([c.x - 1.05 * halfWidth, c.y, c.z - 0.5 * r], [c.x + 1.05 * halfWidth, c.y, c.z - 0.5 * r], 0.22 * r), // transverse
    rod([c.x, c.y, c.z - 2 * r], [c.x, c.y - 0.8 * r, c.z - 3.4 * r], 0.28 * r, 0.16 * r), // spinous process
  ]);
  const disc = new THREE.CylinderGeometry(0.7 * halfWidth, 0.7 * halfWidth, 0.9 * r, 10, 1, true).scale(1, 1, 0.8);
  disc.translate(c.x, c.y + 1.25 * r, c.z + 0.25 * r);
  return { bone, cartilage: disc };
}
