/**
 * The reach target drawn in the scene: a small orange sphere at ReachControl's target,
 * shown while the oracle runs (or when "show target" is on). Users drag it with the
 * pointer (ui/target_drag.ts). Units: metres.
 */
import * as THREE from 'three/webgpu';
import type { ReachControl } from '../app/reach_control';

/** Radius of the drawn sphere, m. */
export const MARKER_RADIUS = 0.03;

export class TargetMarker {
  readonly root: THREE.Mesh;

  constructor(private readonly reach: ReachControl) {
    this.root = new THREE.Mesh(
      new THREE.SphereGeometry(MARKER_RADIUS, 24, 12),
      new THREE.MeshStandardMaterial({ color: 0xff7a1a, emissive: 0x662200, roughness: 0.35 }),
    );
    this.root.name = 'reach-target';
    this.root.castShadow = true;
    reach.onChange(() => this.sync());
    this.sync();
  }

  /** Follow the target and its visibility. */
  sync(): void {
    const [x, y, z] = this.reach.target;
    this.root.position.set(x, y, z);
    this.root.visible = this.reach.markerVisible;
  }

  dispose(): void {
    this.root.geometry.dispose();
    (this.root.material as THREE.Material).dispose();
  }
}
