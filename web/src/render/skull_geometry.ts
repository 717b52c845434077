/**
 * The skull, procedurally: the cranium (a scaled sphere), the facial skeleton and the
 * mandible (convex hulls of landmark points), teeth, and dark orbits and nasal aperture.
 * Built in the skull's body frame from its capsule (centre c, radius R, m) and the eye
 * centres (skull frame, m), so the orbits sit exactly where the simulator puts the eyes.
 * Landmarks are given relative to the mid-point between the eyes, in units of R.
 */
import * as THREE from 'three/webgpu';
import { type BoneParts, type Point, ellipsoid, hull, merge, rod } from './bone_primitives';

/** Eye centres used when the simulator reports none: fractions of R from the centre. */
const DEFAULT_EYE_OFFSET = new THREE.Vector3(0.35, 0.05, 0.75);

/** Skull parts from the skull capsule (a, b, radius, m) and the eye centres (skull frame). */
export function skullParts(
  capsule: { a: THREE.Vector3; b: THREE.Vector3; radius: number },
  eyes: readonly THREE.Vector3[],
): BoneParts {
  const R = capsule.radius;
  const c = new THREE.Vector3().addVectors(capsule.a, capsule.b).multiplyScalar(0.5);
  const [left, right] = eyePair(c, R, eyes);
  // Mid-point between the eyes: the face is laid out around it.
  const e = new THREE.Vector3().addVectors(left, right).multiplyScalar(0.5);
  const at = (dx: number, dy: number, dz: number): Point => [e.x + dx * R, e.y + dy * R, e.z + dz * R];

  /** Mirror a point list to both sides (x → ±x); points on the midline once. */
  const both = (points: readonly [number, number, number][]): Point[] =>
    points.flatMap(([x, y, z]) => (x === 0 ? [at(0, y, z)] : [at(x, y, z), at(-x, y, z)]));

  const bone: THREE.BufferGeometry[] = [
    // Braincase: its front surface passes just behind the eye centres.
    ellipsoid([c.x, e.y + 0.2 * R, c.z - 0.12 * R], [0.8 * R, 0.88 * R, 1.0 * R], 24),
    // Facial skeleton: brow, orbit rims, cheekbones, maxilla down to the upper teeth.
    hull(
      both([
        [0.62, 0.24, -0.1], [0.3, 0.27, 0.02], [0, 0.25, 0.04], // brow
        [0.72, 0.0, -0.14], [0.7, -0.3, -0.3], [0.44, -0.3, 0.0], // orbit rim, cheekbone
        [0, -0.05, 0.06], [0.16, -0.45, 0.02], [0, -0.5, 0.06], // nasal bridge, maxilla
        [0.3, -0.78, -0.08], [0, -0.8, 0.02], [0.45, -0.8, -0.5], // upper teeth row
        [0.5, -0.45, -0.7], [0.55, 0.1, -0.6], // back into the cranium
      ]),
    ),
    // Mandible: chin, body and rami up to the jaw joints in front of the ears.
    hull(
      both([
        [0.16, -1.2, -0.02], [0, -1.24, 0.02], [0.28, -0.88, -0.05], [0, -0.9, 0.0],
        [0.5, -1.08, -0.72], [0.55, -0.88, -0.55], [0.6, -0.45, -0.98], [0.6, -0.5, -0.8],
      ]),
    ),
  ];
  // Teeth: two rows along a parabola between the jaws.
  for (let k = -6; k <= 6; k++) {
    const u = k / 6.5;
    const [x, z] = [0.34 * u, 0.04 - 0.48 * u * u];
    bone.push(ellipsoid(at(x, -0.86, z), [0.045 * R, 0.06 * R, 0.035 * R], 6));
    bone.push(ellipsoid(at(x * 0.95, -0.94, z - 0.03), [0.043 * R, 0.055 * R, 0.033 * R], 6));
  }
  for (const side of [1, -1]) {
    bone.push(rod(at(side * 0.66, -0.3, -0.4), at(side * 0.7, -0.35, -0.9), 0.05 * R)); // zygomatic arch
    bone.push(ellipsoid(at(side * 0.66, -0.5, -1.2), [0.08 * R, 0.14 * R, 0.09 * R])); // mastoid
  }

  const cavity: THREE.BufferGeometry[] = [left, right].map((eye) =>
    ellipsoid([eye.x, eye.y, eye.z - 0.08 * R], [0.22 * R, 0.2 * R, 0.12 * R]), // orbit round the eye
  );
  cavity.push(ellipsoid(at(0, -0.32, 0.02), [0.1 * R, 0.15 * R, 0.07 * R])); // nasal aperture
  return { bone: merge(bone), cavity: merge(cavity) };
}

/** The two eye centres in the skull frame (left = +X first); defaults if none given. */
function eyePair(c: THREE.Vector3, R: number, eyes: readonly THREE.Vector3[]): [THREE.Vector3, THREE.Vector3] {
  if (eyes.length >= 2) {
    const [first, second] = eyes;
    return first.x >= second.x ? [first.clone(), second.clone()] : [second.clone(), first.clone()];
  }
  const offset = DEFAULT_EYE_OFFSET.clone().multiplyScalar(R);
  return [c.clone().add(offset), c.clone().add(offset.setX(-offset.x))];
}
