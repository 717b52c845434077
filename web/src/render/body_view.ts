/**
 * The ONE place that maps simulator bodies to meshes and reads their poses each frame.
 *
 * Each moving body is a Group placed at its world pose (body_poses()); its bone meshes
 * (bone_geometry.ts, picked by body name, sized from body_shapes()) are static in the
 * body frame. The fixed axial skeleton (axial_geometry.ts, from fixed_shapes()) is static
 * in the world frame. The two eyes are placed at eyes() every frame and turned with the
 * skull and then by their own angles (θ about the skull's vertical, φ up: R_y(θ)·R_x(−φ),
 * retina/eye.rs). Units: metres.
 */
import * as THREE from 'three/webgpu';
import { EYE_NAMES, EYE_STRIDE, POSE_STRIDE, SHAPE_STRIDE, type Simulation } from '../sim/simulation';
import { axialSkeletonParts } from './axial_geometry';
import { bodyBoneParts } from './bone_geometry';
import type { BoneParts, Capsule } from './bone_primitives';

const BONE_COLOR = 0xe8dcc2;

/** Materials by BoneParts key, plus the eyes'. */
function createMaterials() {
  return {
    // Ivory, matte.
    bone: new THREE.MeshStandardMaterial({ color: BONE_COLOR, roughness: 0.7 }),
    shell: new THREE.MeshStandardMaterial({ color: BONE_COLOR, roughness: 0.7, side: THREE.DoubleSide }),
    cartilage: new THREE.MeshStandardMaterial({ color: 0xbfd0d6, roughness: 0.5 }),
    cavity: new THREE.MeshStandardMaterial({ color: 0x2f2622, roughness: 0.95 }),
    sclera: new THREE.MeshStandardMaterial({ color: 0xf8f6f0, roughness: 0.25 }),
    iris: new THREE.MeshStandardMaterial({ color: 0x4b6f86, roughness: 0.35 }),
    pupil: new THREE.MeshStandardMaterial({ color: 0x0b0b0d, roughness: 0.2 }),
  };
}

/** Eye orientation when there is no skull. */
const IDENTITY = new THREE.Quaternion();
const Y_AXIS = new THREE.Vector3(0, 1, 0);
const X_AXIS = new THREE.Vector3(1, 0, 0);

/** Eye → skull rotation for eye angles θ (toward the left), φ (up), rad: R_y(θ)·R_x(−φ). */
export function eyeRotation(theta: number, phi: number, out = new THREE.Quaternion()): THREE.Quaternion {
  const pitch = new THREE.Quaternion().setFromAxisAngle(X_AXIS, -phi);
  return out.setFromAxisAngle(Y_AXIS, theta).multiply(pitch);
}

export class BodyView {
  /** Holds every body mesh; add it to the scene once. */
  readonly root = new THREE.Group();
  private readonly bodies: THREE.Group[] = [];
  private readonly eyes: THREE.Group[] = [];
  private readonly skullIndex: number;
  private readonly materials = createMaterials();
  private readonly eyeTurn = new THREE.Quaternion();

  constructor(sim: Simulation) {
    this.root.name = 'body';
    const names = sim.bodyNames();
    const shapes = sim.bodyShapes();
    const count = sim.bodyCount();
    if (shapes.length !== count * SHAPE_STRIDE) {
      throw new Error(`body_shapes() has ${shapes.length} floats, expected ${count} bodies × ${SHAPE_STRIDE}`);
    }
    this.skullIndex = names.indexOf('skull');
    const eyeData = sim.eyes();
    const eyesInSkull = this.eyesInSkullFrame(sim.bodyPoses(), eyeData);

    for (let i = 0; i < count; i++) {
      const body = new THREE.Group();
      body.name = names[i] ?? `body_${i}`;
      const parts = bodyBoneParts(body.name, capsuleAt(shapes, i * SHAPE_STRIDE), i === this.skullIndex ? eyesInSkull : []);
      if (parts) this.addMeshes(body, parts);
      this.bodies.push(body);
      this.root.add(body);
    }

    const fixed = sim.fixedShapes();
    const capsules: Capsule[] = [];
    for (let offset = 0; offset + SHAPE_STRIDE <= fixed.length; offset += SHAPE_STRIDE) {
      if (fixed[offset + 6] > 0) capsules.push(capsuleAt(fixed, offset));
    }
    const axial = new THREE.Group();
    axial.name = 'axial_skeleton';
    axialSkeletonParts(capsules).forEach((parts) => this.addMeshes(axial, parts));
    this.root.add(axial);

    for (let offset = 0; offset + EYE_STRIDE <= eyeData.length; offset += EYE_STRIDE) {
      const eye = this.eyeball(eyeData[offset + 3]);
      eye.name = offset === 0 ? 'left_eye' : 'right_eye';
      this.eyes.push(eye);
      this.root.add(eye);
    }
    this.sync(sim);
  }

  /** Copy the current world poses (body_poses(), POSE_STRIDE per body) and eyes() onto the meshes. */
  sync(sim: Simulation): void {
    const poses = sim.bodyPoses();
    const count = Math.min(this.bodies.length, Math.floor(poses.length / POSE_STRIDE));
    for (let i = 0; i < count; i++) {
      const o = i * POSE_STRIDE;
      const body = this.bodies[i];
      body.position.set(poses[o], poses[o + 1], poses[o + 2]);
      body.quaternion.set(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]);
    }
    if (this.eyes.length === 0) return;
    const eyeData = sim.eyes();
    const orientation = this.bodies[this.skullIndex]?.quaternion ?? IDENTITY;
    this.eyes.forEach((eye, k) => {
      const o = k * EYE_STRIDE;
      eye.position.set(eyeData[o], eyeData[o + 1], eyeData[o + 2]);
      const [theta, phi] = sim.eyeAngles(EYE_NAMES[k] ?? 'left');
      eye.quaternion.copy(orientation).multiply(eyeRotation(theta, phi, this.eyeTurn));
    });
  }

  dispose(): void {
    this.root.traverse((object) => {
      if (object instanceof THREE.Mesh) object.geometry.dispose();
    });
    Object.values(this.materials).forEach((material) => material.dispose());
  }

  /** One mesh per material of `parts`, casting and receiving shadows, added to `parent`. */
  private addMeshes(parent: THREE.Object3D, parts: BoneParts): void {
    for (const key of ['bone', 'shell', 'cartilage', 'cavity'] as const) {
      const geometry = parts[key];
      if (!geometry) continue;
      const mesh = new THREE.Mesh(geometry, this.materials[key]);
      mesh.name = `${parent.name}_${key}`;
      mesh.castShadow = true;
      mesh.receiveShadow = true;
      parent.add(mesh);
    }
  }

  /** An eyeball of radius `radius` (m) looking along its +Z: sclera, iris and pupil. */
  private eyeball(radius: number): THREE.Group {
    const eye = new THREE.Group();
    const cap = (scale: number, angle: number): THREE.BufferGeometry =>
      new THREE.SphereGeometry(radius * scale, 16, 3, 0, Math.PI * 2, 0, angle).rotateX(Math.PI / 2);
    eye.add(
      new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 10), this.materials.sclera),
      new THREE.Mesh(cap(1.006, 0.58), this.materials.iris),
      new THREE.Mesh(cap(1.012, 0.26), this.materials.pupil),
    );
    return eye;
  }

  /** The eye centres of eyes() expressed in the skull's body frame (empty without a skull). */
  private eyesInSkullFrame(poses: Float64Array, eyeData: Float64Array): THREE.Vector3[] {
    if (this.skullIndex < 0) return [];
    const o = this.skullIndex * POSE_STRIDE;
    const position = new THREE.Vector3(poses[o], poses[o + 1], poses[o + 2]);
    const inverse = new THREE.Quaternion(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]).invert();
    const eyes: THREE.Vector3[] = [];
    for (let e = 0; e + EYE_STRIDE <= eyeData.length; e += EYE_STRIDE) {
      eyes.push(new THREE.Vector3(eyeData[e], eyeData[e + 1], eyeData[e + 2]).sub(position).applyQuaternion(inverse));
    }
    return eyes;
  }
}

/** The capsule of 7 floats at `offset`: a (m), b (m), radius (m). */
function capsuleAt(shapes: Float64Array, offset: number): Capsule {
  return {
    a: new THREE.Vector3(shapes[offset], shapes[offset + 1], shapes[offset + 2]),
    b: new THREE.Vector3(shapes[offset + 3], shapes[offset + 4], shapes[offset + 5]),
    radius: shapes[offset + 6],
  };
}
