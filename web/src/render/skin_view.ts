/**
 * An optional translucent skin over the skeleton (the skinned human of thesis Fig. 5.19),
 * drawn from the body's collision capsules — the very shapes the ball hits, so the skin
 * shows where a shot lands. Each moving body's capsule (bodyShapes(), in its own frame) sits
 * in a Group placed at the body's world pose (bodyPoses()) on every sync, as in body_view.ts;
 * the fixed bodies' capsules (fixedShapes(), world frame) are static. One shared material:
 * skin-coloured, see-through, not writing depth, so the bones and muscles stay visible
 * inside; it casts no shadow. Hidden by default (the display toggle `skin`); a hidden skin
 * skips its reads. Units: metres, world frame.
 */
import * as THREE from 'three/webgpu';
import { POSE_STRIDE, SHAPE_STRIDE, type Simulation } from '../sim/simulation';

/** Skin tone (sRGB): a warm flesh colour, darker than the ivory bones so it reads over them. */
const SKIN_COLOR = 0xd49873;
/** See-through enough to show the bones and the muscle lines beneath. */
export const SKIN_OPACITY = 0.35;

const UP = new THREE.Vector3(0, 1, 0);

/** What the skin reads of the simulation. */
export type SkinSim = Pick<Simulation, 'bodyNames' | 'bodyShapes' | 'bodyPoses' | 'fixedShapes'>;

export class SkinView {
  /** Holds every skin capsule; add it to the scene once. */
  readonly root = new THREE.Group();
  private readonly bodies: THREE.Group[] = [];
  private readonly material = new THREE.MeshStandardMaterial({
    color: SKIN_COLOR,
    roughness: 0.65,
    transparent: true,
    opacity: SKIN_OPACITY,
    depthWrite: false,
  });

  constructor(sim: SkinSim) {
    this.root.name = 'skin';
    this.root.visible = false;
    const names = sim.bodyNames();
    const shapes = sim.bodyShapes();
    for (let i = 0; (i + 1) * SHAPE_STRIDE <= shapes.length; i++) {
      const body = new THREE.Group();
      body.name = `skin_${names[i] ?? `body_${i}`}`;
      const capsule = this.capsule(shapes, i * SHAPE_STRIDE);
      if (capsule) body.add(capsule);
      this.bodies.push(body);
      this.root.add(body);
    }
    const fixed = sim.fixedShapes();
    const torso = new THREE.Group();
    torso.name = 'skin_fixed';
    for (let o = 0; o + SHAPE_STRIDE <= fixed.length; o += SHAPE_STRIDE) {
      const capsule = this.capsule(fixed, o);
      if (capsule) torso.add(capsule);
    }
    this.root.add(torso);
  }

  /** Show or hide the skin. */
  get visible(): boolean {
    return this.root.visible;
  }
  set visible(shown: boolean) {
    this.root.visible = shown;
  }

  /** Number of capsule meshes (moving and fixed). */
  get capsuleCount(): number {
    let n = 0;
    this.root.traverse((object) => {
      if (object instanceof THREE.Mesh) n++;
    });
    return n;
  }

  /** Place each moving body's capsule at its world pose (bodyPoses(), POSE_STRIDE per body); nothing while hidden. */
  sync(sim: Pick<Simulation, 'bodyPoses'>): void {
    if (!this.root.visible) return;
    const poses = sim.bodyPoses();
    const count = Math.min(this.bodies.length, Math.floor(poses.length / POSE_STRIDE));
    for (let i = 0; i < count; i++) {
      const o = i * POSE_STRIDE;
      this.bodies[i].position.set(poses[o], poses[o + 1], poses[o + 2]);
      this.bodies[i].quaternion.set(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]);
    }
  }

  dispose(): void {
    this.root.traverse((object) => {
      if (object instanceof THREE.Mesh) object.geometry.dispose();
    });
    this.material.dispose();
  }

  /** A capsule mesh for the 7 floats at `offset` (a, b, radius; m, in its parent's frame), or null for radius 0. */
  private capsule(shapes: ArrayLike<number>, offset: number): THREE.Mesh | null {
    const radius = shapes[offset + 6];
    if (!(radius > 0)) return null;
    const a = new THREE.Vector3(shapes[offset], shapes[offset + 1], shapes[offset + 2]);
    const b = new THREE.Vector3(shapes[offset + 3], shapes[offset + 4], shapes[offset + 5]);
    const length = a.distanceTo(b);
    const mesh = new THREE.Mesh(new THREE.CapsuleGeometry(radius, length, 6, 20), this.material); // along +Y, centred
    mesh.name = 'skin_capsule';
    mesh.position.addVectors(a, b).multiplyScalar(0.5);
    if (length > 1e-9) mesh.quaternion.setFromUnitVectors(UP, b.sub(a).divideScalar(length));
    mesh.renderOrder = 1; // after the opaque bones
    return mesh;
  }
}
