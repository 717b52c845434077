/**
 * The ball cannon (thesis 5.3.2) drawn from sim.cannonShapes(): one capsule mesh per
 * capsule (feet and post grey, the barrel — last — dark), placed from the segment a→b on
 * every sync, so the barrel turns when the cannon aims or fires. Hidden while the cannon is
 * out of the scene (sim.cannonPresent). A capsule's geometry is rebuilt only when its
 * radius or length changes. Units: metres, world frame.
 */
import * as THREE from 'three/webgpu';
import { SHAPE_STRIDE, type Simulation } from '../sim/simulation';

const UP = new THREE.Vector3(0, 1, 0);

export class CannonView {
  readonly root = new THREE.Group();
  private readonly meshes: THREE.Mesh[] = [];
  /** [radius, length] each mesh's geometry was built for. */
  private readonly built: Array<[number, number]> = [];
  private readonly stand = new THREE.MeshStandardMaterial({ color: 0x7d848c, roughness: 0.6, metalness: 0.3 });
  private readonly barrel = new THREE.MeshStandardMaterial({ color: 0x2b2f36, roughness: 0.35, metalness: 0.6 });
  private readonly a = new THREE.Vector3();
  private readonly b = new THREE.Vector3();
  private readonly axis = new THREE.Vector3();

  constructor(sim: Pick<Simulation, 'cannonShapes' | 'cannonPresent'>) {
    this.root.name = 'cannon';
    this.sync(sim);
  }

  /** Read the capsules (7 numbers each: a, b, radius; m) into the meshes. */
  sync(sim: Pick<Simulation, 'cannonShapes' | 'cannonPresent'>): void {
    this.root.visible = sim.cannonPresent;
    if (!this.root.visible) return;
    const shapes = sim.cannonShapes();
    const count = Math.floor(shapes.length / SHAPE_STRIDE);
    for (let i = 0; i < count; i++) {
      const s = SHAPE_STRIDE * i;
      this.a.set(shapes[s], shapes[s + 1], shapes[s + 2]);
      this.b.set(shapes[s + 3], shapes[s + 4], shapes[s + 5]);
      const radius = shapes[s + 6];
      const length = this.a.distanceTo(this.b);
      const mesh = this.mesh(i, i === count - 1, radius, length);
      mesh.position.addVectors(this.a, this.b).multiplyScalar(0.5);
      if (length > 1e-9) mesh.quaternion.setFromUnitVectors(UP, this.axis.subVectors(this.b, this.a).divideScalar(length));
    }
    for (let i = count; i < this.meshes.length; i++) this.meshes[i].visible = false;
  }

  private mesh(i: number, isBarrel: boolean, radius: number, length: number): THREE.Mesh {
    let mesh = this.meshes[i];
    if (mesh === undefined) {
      mesh = new THREE.Mesh(new THREE.BufferGeometry(), isBarrel ? this.barrel : this.stand);
      mesh.name = isBarrel ? 'cannon-barrel' : `cannon-part-${i}`;
      mesh.castShadow = true;
      mesh.receiveShadow = true;
      this.meshes[i] = mesh;
      this.built[i] = [NaN, NaN];
      this.root.add(mesh);
    }
    const [r, l] = this.built[i];
    if (r !== radius || Math.abs(l - length) > 1e-9) {
      mesh.geometry.dispose();
      mesh.geometry = new THREE.CapsuleGeometry(Math.max(radius, 1e-4), length, 6, 20); // along +Y, centred
      this.built[i] = [radius, length];
    }
    mesh.material = isBarrel ? this.barrel : this.stand;
    mesh.visible = radius > 0;
    return mesh;
  }

  dispose(): void {
    for (const mesh of this.meshes) mesh.geometry.dispose();
    this.stand.dispose();
    this.barrel.dispose();
  }
}
