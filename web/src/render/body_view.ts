/**
 * The ONE place that reads the simulation's pose arrays into meshes.
 *
 * Each moving body is a Group placed at its world pose every frame; its capsule child
 * keeps the static body-frame offset from body_shapes(). Fixed bodies (torso, pelvis…)
 * are static capsules from fixed_shapes(), in the world frame. Units: metres.
 */
import * as THREE from 'three/webgpu';
import { POSE_STRIDE, SHAPE_STRIDE, type Simulation } from '../sim/simulation';

/** Off-white, slightly glossy: reads as bone. */
const BONE_COLOR = 0xeee6d6;
const CAPSULE_CAP_SEGMENTS = 6;
const CAPSULE_RADIAL_SEGMENTS = 16;

/** Scratch objects reused while building capsules (no per-call allocation). */
const scratchA = new THREE.Vector3();
const scratchB = new THREE.Vector3();
const scratchAxis = new THREE.Vector3();
const UP = new THREE.Vector3(0, 1, 0);

export class BodyView {
  /** Holds every body mesh; add it to the scene once. */
  readonly root = new THREE.Group();
  private readonly bodies: THREE.Group[] = [];
  private readonly material = new THREE.MeshStandardMaterial({ color: BONE_COLOR, roughness: 0.55 });

  constructor(sim: Simulation) {
    this.root.name = 'body';
    const names = sim.bodyNames();
    const shapes = sim.bodyShapes();
    const count = sim.bodyCount();
    if (shapes.length !== count * SHAPE_STRIDE) {
      throw new Error(`body_shapes() has ${shapes.length} floats, expected ${count} bodies × ${SHAPE_STRIDE}`);
    }
    for (let i = 0; i < count; i++) {
      const body = new THREE.Group();
      body.name = names[i] ?? `body_${i}`;
      const capsule = this.capsule(shapes, i * SHAPE_STRIDE);
      if (capsule) body.add(capsule);
      this.bodies.push(body);
      this.root.add(body);
    }

    const fixed = sim.fixedShapes();
    for (let offset = 0; offset + SHAPE_STRIDE <= fixed.length; offset += SHAPE_STRIDE) {
      const capsule = this.capsule(fixed, offset);
      if (capsule) this.root.add(capsule);
    }
    this.sync(sim);
  }

  /** Copy the current world poses (body_poses(), POSE_STRIDE per body) onto the meshes. */
  sync(sim: Simulation): void {
    const poses = sim.bodyPoses();
    const count = Math.min(this.bodies.length, Math.floor(poses.length / POSE_STRIDE));
    for (let i = 0; i < count; i++) {
      const o = i * POSE_STRIDE;
      const body = this.bodies[i];
      body.position.set(poses[o], poses[o + 1], poses[o + 2]);
      body.quaternion.set(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]);
    }
  }

  dispose(): void {
    this.root.traverse((object) => {
      if (object instanceof THREE.Mesh) object.geometry.dispose();
    });
    this.material.dispose();
  }

  /** A capsule mesh from 7 floats at `offset` (a→b segment, radius); null when radius is 0. */
  private capsule(shapes: Float64Array, offset: number): THREE.Mesh | null {
    const radius = shapes[offset + 6];
    if (!(radius > 0)) return null;
    scratchA.set(shapes[offset], shapes[offset + 1], shapes[offset + 2]);
    scratchB.set(shapes[offset + 3], shapes[offset + 4], shapes[offset + 5]);
    scratchAxis.subVectors(scratchB, scratchA);
    const length = scratchAxis.length();

    const geometry = new THREE.CapsuleGeometry(radius, length, CAPSULE_CAP_SEGMENTS, CAPSULE_RADIAL_SEGMENTS);
    const mesh = new THREE.Mesh(geometry, this.material);
    // CapsuleGeometry runs along +Y, centred on the origin.
    mesh.position.addVectors(scratchA, scratchB).multiplyScalar(0.5);
    if (length > 1e-9) mesh.quaternion.setFromUnitVectors(UP, scratchAxis.divideScalar(length));
    mesh.castShadow = true;
    mesh.receiveShadow = true;
    return mesh;
  }
}
