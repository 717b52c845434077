/**
 * Procedural props of the room: the floor and the stool the human sits on.
 * Units: metres. The origin is on the floor below the pelvis.
 */
import * as THREE from 'three/webgpu';

/** Height of the stool's seat top above the floor, m. */
export const SEAT_HEIGHT = 0.46;
/** Seat radius, m. */
export const SEAT_RADIUS = 0.19;
const SEAT_THICKNESS = 0.045;
const LEG_COUNT = 4;
const LEG_RADIUS = 0.016;
/** Legs stand on a wider circle than they meet the seat (splayed), m. */
const LEG_TOP_RING = 0.13;
const LEG_FOOT_RING = 0.18;
const RUNG_HEIGHT = 0.17;

/** Floor: a large matte plane with a faint 0.5 m grid. */
export function createFloor(): THREE.Group {
  const floor = new THREE.Group();
  floor.name = 'floor';
  const plane = new THREE.Mesh(
    new THREE.PlaneGeometry(20, 20),
    new THREE.MeshStandardMaterial({ color: 0xc9ccd1, roughness: 0.95 }),
  );
  plane.rotation.x = -Math.PI / 2;
  plane.receiveShadow = true;
  const grid = new THREE.GridHelper(10, 20, 0x9aa1aa, 0xaeb4bc);
  grid.position.y = 0.001; // just above the plane, no z-fighting
  floor.add(plane, grid);
  return floor;
}

/** A round wooden stool with splayed legs and a rung ring; seat top at SEAT_HEIGHT. */
export function createStool(): THREE.Group {
  const stool = new THREE.Group();
  stool.name = 'stool';
  const wood = new THREE.MeshStandardMaterial({ color: 0x8a5a34, roughness: 0.7 });

  const seat = new THREE.Mesh(new THREE.CylinderGeometry(SEAT_RADIUS, SEAT_RADIUS * 0.97, SEAT_THICKNESS, 40), wood);
  seat.position.y = SEAT_HEIGHT - SEAT_THICKNESS / 2;
  stool.add(seat);

  const legTopY = SEAT_HEIGHT - SEAT_THICKNESS;
  for (let i = 0; i < LEG_COUNT; i++) {
    const angle = ((i + 0.5) / LEG_COUNT) * Math.PI * 2;
    const top = new THREE.Vector3(Math.cos(angle) * LEG_TOP_RING, legTopY, Math.sin(angle) * LEG_TOP_RING);
    const foot = new THREE.Vector3(Math.cos(angle) * LEG_FOOT_RING, 0, Math.sin(angle) * LEG_FOOT_RING);
    stool.add(rod(top, foot, LEG_RADIUS, wood));
  }

  const rungRadius = LEG_FOOT_RING - (LEG_FOOT_RING - LEG_TOP_RING) * (RUNG_HEIGHT / legTopY);
  const rung = new THREE.Mesh(new THREE.TorusGeometry(rungRadius, LEG_RADIUS * 0.6, 8, 40), wood);
  rung.rotation.x = Math.PI / 2;
  rung.position.y = RUNG_HEIGHT;
  stool.add(rung);

  stool.traverse((object) => {
    object.castShadow = true;
    object.receiveShadow = true;
  });
  return stool;
}

/** A cylinder of radius `radius` (m) from point `a` to point `b`. */
function rod(a: THREE.Vector3, b: THREE.Vector3, radius: number, material: THREE.Material): THREE.Mesh {
  const axis = new THREE.Vector3().subVectors(b, a);
  const mesh = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, axis.length(), 10), material);
  mesh.position.addVectors(a, b).multiplyScalar(0.5);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.normalize());
  return mesh;
}
