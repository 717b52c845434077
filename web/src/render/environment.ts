/**
 * Procedural props of the room, built from the simulator's supports() so that what you
 * see is what the body rests on: the floor plane and a round stool whose seat has the
 * simulated seat's height, centre and radius. Units: metres; origin on the floor.
 */
import * as THREE from 'three/webgpu';
import { SUPPORT_STRIDE } from '../sim/simulation';

/** A horizontal disc the body can rest on: seat top height, centre x, z and radius (m). */
export interface Seat {
  height: number;
  x: number;
  z: number;
  radius: number;
}

/** supports() decoded: the floor height (m; the support with an infinite radius) and the seats. */
export interface Supports {
  floorHeight: number;
  seats: Seat[];
}

const SEAT_THICKNESS = 0.035;
const LEG_COUNT = 4;
const LEG_RADIUS = 0.016;
/** Legs meet the seat at this fraction of its radius and splay to FOOT_RING at the floor. */
const LEG_TOP_RING = 0.7;
const LEG_FOOT_RING = 0.88;
/** Height of the rung ring above the floor, as a fraction of the seat height. */
const RUNG_FRACTION = 0.38;

/**
 * Decode supports() (SUPPORT_STRIDE floats each). Throws naming the bad length or value;
 * without a floor entry the floor is at 0.
 */
export function parseSupports(values: ArrayLike<number>): Supports {
  if (values.length % SUPPORT_STRIDE !== 0) {
    throw new Error(`supports() has ${values.length} floats, not a multiple of ${SUPPORT_STRIDE}`);
  }
  let floorHeight = 0;
  const seats: Seat[] = [];
  for (let o = 0; o < values.length; o += SUPPORT_STRIDE) {
    const [height, x, z, radius] = [values[o], values[o + 1], values[o + 2], values[o + 3]];
    if (![height, x, z].every(Number.isFinite) || !(radius > 0)) {
      throw new Error(`support ${o / SUPPORT_STRIDE} is invalid: height ${height}, centre (${x}, ${z}), radius ${radius}`);
    }
    if (radius === Infinity) floorHeight = height;
    else seats.push({ height, x, z, radius });
  }
  return { floorHeight, seats };
}

/** Floor at `height` (m): a large matte plane with a faint 0.5 m grid. */
export function createFloor(height = 0): THREE.Group {
  const floor = new THREE.Group();
  floor.name = 'floor';
  floor.position.y = height;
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

/**
 * A round wooden stool: the seat's top at `seat.height`, centred at (seat.x, seat.z), of
 * radius `seat.radius`; four splayed legs down to the floor and a rung ring. The legs
 * stand front, back, left and right, clear of where the hands hang at the sides.
 */
export function createStool(seat: Seat, floorHeight = 0): THREE.Group {
  const stool = new THREE.Group();
  stool.name = 'stool';
  stool.position.set(seat.x, floorHeight, seat.z);
  const wood = new THREE.MeshStandardMaterial({ color: 0x8a5a34, roughness: 0.7 });
  const top = seat.height - floorHeight;

  // Slightly bevelled underneath, so the rim is thin where hands hang past it.
  const disc = new THREE.Mesh(new THREE.CylinderGeometry(seat.radius, seat.radius * 0.94, SEAT_THICKNESS, 48), wood);
  disc.position.y = top - SEAT_THICKNESS / 2;
  stool.add(disc);

  const legTop = top - SEAT_THICKNESS;
  for (let i = 0; i < LEG_COUNT; i++) {
    const angle = (i / LEG_COUNT) * Math.PI * 2;
    const [c, s] = [Math.cos(angle), Math.sin(angle)];
    const upper = new THREE.Vector3(s * LEG_TOP_RING * seat.radius, legTop, c * LEG_TOP_RING * seat.radius);
    const foot = new THREE.Vector3(s * LEG_FOOT_RING * seat.radius, 0, c * LEG_FOOT_RING * seat.radius);
    stool.add(rod(upper, foot, LEG_RADIUS, wood));
  }

  const rungHeight = RUNG_FRACTION * legTop;
  const ring = (LEG_FOOT_RING - (LEG_FOOT_RING - LEG_TOP_RING) * RUNG_FRACTION) * seat.radius;
  const rung = new THREE.Mesh(new THREE.TorusGeometry(ring, LEG_RADIUS * 0.6, 8, 48), wood);
  rung.rotation.x = Math.PI / 2;
  rung.position.y = rungHeight;
  stool.add(rung);

  stool.traverse((object) => {
    object.castShadow = true;
    object.receiveShadow = true;
  });
  return stool;
}

/** Floor plus one stool per seat, from supports(). */
export function createRoom(supports: Supports): THREE.Group {
  const room = new THREE.Group();
  room.name = 'room';
  room.add(createFloor(supports.floorHeight));
  supports.seats.forEach((seat) => room.add(createStool(seat, supports.floorHeight)));
  return room;
}

/** A cylinder of radius `radius` (m) from point `a` to point `b`. */
function rod(a: THREE.Vector3, b: THREE.Vector3, radius: number, material: THREE.Material): THREE.Mesh {
  const axis = new THREE.Vector3().subVectors(b, a);
  const mesh = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, axis.length(), 10), material);
  mesh.position.addVectors(a, b).multiplyScalar(0.5);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.normalize());
  return mesh;
}
