/**
 * The ball cannon (thesis 5.3.2), drawn as a field gun from sim.cannonShapes(): a bronze
 * barrel turned on its lathe profile (rounded breech with a knob behind, a swell at the
 * muzzle), trunnions, and a wooden carriage — two spoked wheels on an iron axle, two cheeks
 * holding the trunnions and a trail down to the floor behind.
 *
 * The sim's capsules stay the truth: the last one is the barrel (a = breech, b = muzzle; the
 * ball leaves past b), the ones before it are the stand (feet and post). The barrel's pivot is
 * the point of its axis above the stand's centre, the floor is the stand's lowest point; the
 * carriage stands there, turned with the barrel's yaw, and the barrel tilts by its pitch —
 * read on every sync, so the drawing follows the aim. Hidden while the cannon is out of the
 * scene (sim.cannonPresent). The barrel is rebuilt only when the capsule's size changes.
 *
 * A shot (fired(), which the app calls when CannonControl fires) flashes at the muzzle and
 * kicks the barrel back along its axis; both run on wall-clock time (ms, performance.now by
 * default) as pure curves of the time since the shot (recoilOffset, flashStrength), so
 * pausing the simulation never freezes a flash. Units: metres, world frame +Y up.
 */
import * as THREE from 'three/webgpu';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';
import { SHAPE_STRIDE, type Simulation } from '../sim/simulation';

/** How far the barrel slides back at a shot (m): visible from the default camera, small beside the 0.7 m barrel. */
export const RECOIL_M = 0.065;
/** Wall time of the kick back (ms): a recoil is near-instant. */
export const RECOIL_KICK_MS = 40;
/** Wall time from the shot until the barrel is home again (ms). */
export const RECOIL_MS = 320;
/** Wall time the muzzle flash lasts (ms): a blink, a few frames at 60 Hz. */
export const FLASH_MS = 110;
/** The flash light's peak intensity (cd): lights the barrel and floor near the muzzle. */
const FLASH_LIGHT = 6;
/** Reach of the flash light (m). */
const FLASH_LIGHT_RANGE = 3;

/** Wheel radius (m): the axle sits a little below the 0.7 m pivot, as on a field carriage. */
const WHEEL_RADIUS = 0.42;
/** Spokes per wheel. */
const SPOKES = 10;
/** Wheel centre plane from the carriage's middle (m): outside the cheeks. */
const WHEEL_TRACK = 0.3;
/** Cheek plank thickness (m). */
const CHEEK_THICKNESS = 0.05;
/** How far the trail reaches behind the pivot along the floor (m): about where the sim's feet end. */
const TRAIL_LENGTH = 0.95;
/** The muzzle face lies this many barrel radii past the capsule's b (the ball leaves just past its cap). */
const MUZZLE_EXTENSION = 0.5;

/** Bronze, polished: a warm metal that still reads without an environment map. */
const BRONZE = 0xa8773a;
/** Oak, weathered. */
const WOOD = 0x7a5433;
/** Blackened iron (axle, tyres, hubs, the trunnions' caps). */
const IRON = 0x2e3136;
/** The flash's colour: orange fire, visible against the light background. */
const FLASH_COLOR = 0xffa535;

/** The barrel's slide back along its axis (m) `elapsedMs` of wall time after a shot: a fast kick out, a smooth ease home; 0 outside [0, RECOIL_MS). */
export function recoilOffset(elapsedMs: number): number {
  if (!(elapsedMs >= 0) || elapsedMs >= RECOIL_MS) return 0; // also NaN: no shot
  if (elapsedMs < RECOIL_KICK_MS) {
    const u = elapsedMs / RECOIL_KICK_MS;
    return RECOIL_M * (1 - (1 - u) * (1 - u)); // ease out to the full kick
  }
  const u = (elapsedMs - RECOIL_KICK_MS) / (RECOIL_MS - RECOIL_KICK_MS);
  return RECOIL_M * (1 - u * u * (3 - 2 * u)); // smoothstep home, arriving at rest
}

/** The muzzle flash's strength in [0, 1] `elapsedMs` of wall time after a shot: 1 at the shot, fading to 0 at FLASH_MS. */
export function flashStrength(elapsedMs: number): number {
  if (!(elapsedMs >= 0) || elapsedMs >= FLASH_MS) return 0;
  const u = 1 - elapsedMs / FLASH_MS;
  return u * u;
}

/**
 * The barrel's lathe profile, (radius, position along the axis) pairs (m) from the knob's tip
 * to the bottom of the bore, the axis running from the breech (−back) through the pivot (0) to
 * the muzzle (+front), for a capsule of `radius`. Ordered so LatheGeometry's normals face out.
 */
export function barrelProfile(back: number, front: number, radius: number): Array<[number, number]> {
  const r = radius;
  const breech = -back;
  const muzzle = front + MUZZLE_EXTENSION * r;
  const points: Array<[number, number]> = [];
  // The knob (cascabel): a ball on a neck behind the breech.
  const knobCentre = breech - 1.2 * r;
  const knob = 0.3 * r;
  for (let i = 0; i <= 6; i++) {
    const angle = (Math.PI * i) / 6;
    points.push([knob * Math.sin(angle), knobCentre - knob * Math.cos(angle)]);
  }
  points.push([0.16 * r, breech - 0.85 * r]); // the neck
  // The rounded breech: a quarter ellipse out to the base ring.
  for (let i = 1; i <= 6; i++) {
    const angle = (Math.PI / 2) * (i / 6);
    points.push([0.16 * r + 0.9 * r * Math.sin(angle), breech - 0.8 * r * Math.cos(angle)]);
  }
  points.push(
    [1.1 * r, breech + 0.02 * r], // base ring
    [1.1 * r, breech + 0.18 * r],
    [1.02 * r, breech + 0.22 * r],
    [1.0 * r, 0.1 * back], // the reinforce, to the ring ahead of the trunnions
    [1.06 * r, 0.1 * back + 0.04 * r],
    [1.06 * r, 0.1 * back + 0.14 * r],
    [0.96 * r, 0.1 * back + 0.18 * r],
    [0.8 * r, front - 0.25 * r], // the chase tapers toward the muzzle
    [0.8 * r, front - 0.05 * r], // the neck before the swell
    [0.98 * r, front + 0.15 * r], // the muzzle swell
    [1.02 * r, front + 0.35 * r],
    [1.02 * r, muzzle], // the lip
    [0.5 * r, muzzle], // the face, into the bore
    [0.5 * r, muzzle - 1.2 * r],
    [0, muzzle - 1.2 * r],
  );
  return points;
}

/** Where the barrel's pivot lies and how it points, decoded from the capsules; null without a barrel. */
export interface CannonFrame {
  /** The pivot (trunnions' axis centre), m. */
  pivot: THREE.Vector3;
  /** Height of the floor under the carriage (m). */
  floor: number;
  /** Barrel yaw (rad, + toward +X, as the sim's) and pitch (rad, + up). */
  yaw: number;
  pitch: number;
  /** Breech (a) and muzzle (b) distances from the pivot along the axis (m), and the capsule radius. */
  back: number;
  front: number;
  radius: number;
}

/**
 * The barrel's frame from cannonShapes(): direction a→b, its yaw and pitch (the sim's direction
 * (sin ψ cos θ, sin θ, −cos ψ cos θ)), and the pivot — the point of the axis nearest the
 * vertical through the stand's centre (the mean of its capsules' midpoints; the barrel's
 * middle without a stand). Null when there is no barrel of positive length.
 */
export function cannonFrame(shapes: ArrayLike<number>): CannonFrame | null {
  const count = Math.floor(shapes.length / SHAPE_STRIDE);
  if (count === 0) return null;
  const s = SHAPE_STRIDE * (count - 1);
  const a = new THREE.Vector3(shapes[s], shapes[s + 1], shapes[s + 2]);
  const b = new THREE.Vector3(shapes[s + 3], shapes[s + 4], shapes[s + 5]);
  const radius = shapes[s + 6];
  const length = a.distanceTo(b);
  if (!(length > 1e-9) || !(radius > 0)) return null;
  const d = b.clone().sub(a).divideScalar(length);
  let cx = 0;
  let cz = 0;
  let floor = Infinity;
  for (let i = 0; i < count - 1; i++) {
    const o = SHAPE_STRIDE * i;
    cx += 0.5 * (shapes[o] + shapes[o + 3]);
    cz += 0.5 * (shapes[o + 2] + shapes[o + 5]);
    floor = Math.min(floor, Math.min(shapes[o + 1], shapes[o + 4]) - shapes[o + 6]);
  }
  let t = 0.5 * length;
  const horizontal = d.x * d.x + d.z * d.z;
  if (count > 1 && horizontal > 1e-6) {
    cx /= count - 1;
    cz /= count - 1;
    t = Math.min(length, Math.max(0, ((cx - a.x) * d.x + (cz - a.z) * d.z) / horizontal));
  }
  const pivot = a.clone().addScaledVector(d, t);
  if (!Number.isFinite(floor)) floor = 0;
  return {
    pivot,
    floor: Math.min(floor, pivot.y),
    yaw: Math.atan2(d.x, -d.z),
    pitch: Math.asin(Math.max(-1, Math.min(1, d.y))),
    back: t,
    front: length - t,
    radius,
  };
}

/** One geometry of several (position, normal, uv each), non-indexed if any is; the parts are disposed. */
function merge(parts: THREE.BufferGeometry[]): THREE.BufferGeometry {
  const flat = parts.some((g) => g.index === null);
  const inputs = flat ? parts.map((g) => (g.index === null ? g : g.toNonIndexed())) : parts;
  const merged = mergeGeometries(inputs);
  new Set([...parts, ...inputs]).forEach((g) => g.dispose());
  if (merged === null) throw new Error('cannon view: the carriage parts do not merge (their attributes differ)');
  return merged;
}

/** A wheel in the YZ plane (axis along X) centred at the origin: iron tyre, wooden felloe and spokes, iron hub. */
function wheelGeometries(): { wood: THREE.BufferGeometry; iron: THREE.BufferGeometry } {
  const tyre = new THREE.TorusGeometry(WHEEL_RADIUS - 0.02, 0.025, 8, 40).rotateY(Math.PI / 2);
  const felloe = new THREE.TorusGeometry(WHEEL_RADIUS - 0.06, 0.03, 6, 40).rotateY(Math.PI / 2);
  const hub = new THREE.CylinderGeometry(0.07, 0.08, 0.14, 16).rotateZ(Math.PI / 2);
  const spokes: THREE.BufferGeometry[] = [];
  const spokeLength = WHEEL_RADIUS - 0.1;
  for (let i = 0; i < SPOKES; i++) {
    const angle = (2 * Math.PI * i) / SPOKES;
    const spoke = new THREE.CylinderGeometry(0.014, 0.02, spokeLength, 6)
      .translate(0, 0.06 + spokeLength / 2, 0)
      .rotateX(angle);
    spokes.push(spoke);
  }
  return { wood: merge([felloe, ...spokes]), iron: merge([tyre, hub]) };
}

/**
 * One cheek of the carriage: a plank in the carriage's YZ plane (its thickness along X) from
 * under the trunnions at `pivotHeight` back and down to the trail's end on the floor; the
 * carriage's forward is −Z.
 */
function cheekGeometry(pivotHeight: number): THREE.BufferGeometry {
  // Shape coordinates: x = distance behind the pivot (carriage +Z), y = height.
  const top = pivotHeight - 0.03;
  const outline: Array<[number, number]> = [
    [-0.24, WHEEL_RADIUS - 0.08],
    [-0.24, top - 0.1],
    [-0.12, top],
    [0.1, top],
    [0.3, top - 0.14],
    [TRAIL_LENGTH, 0.09],
    [TRAIL_LENGTH, 0],
    [TRAIL_LENGTH - 0.16, 0],
    [0.2, WHEEL_RADIUS - 0.14],
  ];
  const shape = new THREE.Shape(outline.map(([x, y]) => new THREE.Vector2(x, y)));
  const geometry = new THREE.ExtrudeGeometry(shape, { depth: CHEEK_THICKNESS, bevelEnabled: false });
  // Extrusion along +Z becomes the thickness along X; the shape's x becomes the carriage's +Z.
  return geometry.rotateY(-Math.PI / 2).translate(CHEEK_THICKNESS / 2, 0, 0);
}

export class CannonView {
  readonly root = new THREE.Group();
  /** The barrel mesh (lathe along the mount's −Z, origin at the pivot); slides back at a shot. */
  readonly barrel: THREE.Mesh;
  /** Turns with the barrel's yaw; stands on the floor under the pivot. */
  private readonly carriage = new THREE.Group();
  /** At the pivot, tilted by the barrel's pitch; holds the barrel, trunnions and flash. */
  private readonly mount = new THREE.Group();
  private readonly flash: THREE.Mesh;
  private readonly light = new THREE.PointLight(FLASH_COLOR, 0, FLASH_LIGHT_RANGE, 2);
  private readonly materials = {
    bronze: new THREE.MeshStandardMaterial({ color: BRONZE, roughness: 0.38, metalness: 0.55 }),
    wood: new THREE.MeshStandardMaterial({ color: WOOD, roughness: 0.85 }),
    iron: new THREE.MeshStandardMaterial({ color: IRON, roughness: 0.5, metalness: 0.5 }),
    flash: new THREE.MeshBasicMaterial({
      color: FLASH_COLOR,
      transparent: true,
      opacity: 0,
      depthWrite: false,
    }),
  };
  /** Geometry keys: [back, front, radius] of the barrel and the pivot height the carriage was built for. */
  private builtBarrel: [number, number, number] = [NaN, NaN, NaN];
  private builtPivotHeight = NaN;
  private readonly carriageMeshes: THREE.Mesh[] = [];
  private front = 0;
  private radius = 0;
  /** Wall time (ms) of the last shot, NaN before any. */
  private shotAt = NaN;

  /** `now` gives wall-clock ms for the shot's flash and recoil (tests pass their own). */
  constructor(
    sim: Pick<Simulation, 'cannonShapes' | 'cannonPresent'>,
    private readonly now: () => number = () => performance.now(),
  ) {
    this.root.name = 'cannon';
    this.carriage.name = 'cannon-carriage';
    this.mount.name = 'cannon-mount';
    this.barrel = new THREE.Mesh(new THREE.BufferGeometry(), this.materials.bronze);
    this.barrel.name = 'cannon-barrel';
    this.barrel.castShadow = true;
    this.barrel.receiveShadow = true;
    // The flash: a tongue of fire along the mount's −Z (its base on the muzzle face) and a burst at its root; unit size, scaled in update().
    const flame = new THREE.ConeGeometry(1, 1, 16, 1, true).translate(0, 0.5, 0).rotateX(-Math.PI / 2);
    const burst = new THREE.SphereGeometry(0.7, 16, 8).translate(0, 0, -0.25);
    this.flash = new THREE.Mesh(merge([flame, burst]), this.materials.flash);
    this.flash.name = 'cannon-flash';
    this.flash.visible = false;
    this.flash.renderOrder = 2;
    this.light.name = 'cannon-flash-light';
    this.mount.add(this.barrel, this.flash, this.light);
    this.carriage.add(this.mount);
    this.root.add(this.carriage);
    this.sync(sim);
  }

  /** A shot left at wall time `nowMs` (default now): flash and recoil start. */
  fired(nowMs = this.now()): void {
    this.shotAt = nowMs;
    this.update(nowMs);
  }

  /** Set the flash and recoil for wall time `nowMs` (sync calls it with now()). */
  update(nowMs: number): void {
    const elapsed = nowMs - this.shotAt;
    this.barrel.position.set(0, 0, recoilOffset(elapsed)); // back is the mount's +Z
    const strength = flashStrength(elapsed);
    this.flash.visible = strength > 0;
    this.light.intensity = FLASH_LIGHT * strength;
    if (strength > 0) {
      const r = this.radius;
      this.flash.position.set(0, 0, -(this.front + MUZZLE_EXTENSION * r));
      this.flash.scale.set(r * (0.9 + 0.6 * strength), r * (0.9 + 0.6 * strength), r * (2 + 4 * strength));
      this.materials.flash.opacity = Math.min(1, 2 * strength); // opaque while at half strength or more, then fading
      this.light.position.set(0, 0, this.flash.position.z - 2 * r);
    }
  }

  /** Read the barrel capsule (the last of cannonShapes(), 7 numbers each) into the carriage and barrel. */
  sync(sim: Pick<Simulation, 'cannonShapes' | 'cannonPresent'>): void {
    this.root.visible = sim.cannonPresent;
    if (!this.root.visible) return;
    const frame = cannonFrame(sim.cannonShapes());
    this.carriage.visible = frame !== null;
    if (frame === null) return;
    this.build(frame);
    this.carriage.position.set(frame.pivot.x, frame.floor, frame.pivot.z);
    this.carriage.rotation.set(0, -frame.yaw, 0); // the carriage's −Z along the barrel's heading
    this.mount.position.set(0, frame.pivot.y - frame.floor, 0);
    this.mount.rotation.set(frame.pitch, 0, 0); // R_x(θ) takes −Z to (0, sin θ, −cos θ)
    this.update(this.now());
  }

  dispose(): void {
    this.barrel.geometry.dispose();
    this.flash.geometry.dispose();
    for (const mesh of this.carriageMeshes) mesh.geometry.dispose();
    Object.values(this.materials).forEach((material) => material.dispose());
    this.light.dispose();
  }

  /** (Re)build the barrel and the carriage when the capsule's size or the pivot's height changes. */
  private build(frame: CannonFrame): void {
    this.front = frame.front;
    this.radius = frame.radius;
    const [back, front, radius] = this.builtBarrel;
    const same = (x: number, y: number) => Math.abs(x - y) <= 1e-6; // false for NaN: not built yet
    if (!same(back, frame.back) || !same(front, frame.front) || !same(radius, frame.radius)) {
      this.barrel.geometry.dispose();
      const profile = barrelProfile(frame.back, frame.front, frame.radius).map(([r, y]) => new THREE.Vector2(r, y));
      this.barrel.geometry = new THREE.LatheGeometry(profile, 40).rotateX(-Math.PI / 2); // +Y (muzzle) → −Z
      this.builtBarrel = [frame.back, frame.front, frame.radius];
      this.builtPivotHeight = NaN; // the trunnions follow the barrel's radius
    }
    const height = frame.pivot.y - frame.floor;
    if (!same(height, this.builtPivotHeight)) {
      this.buildCarriage(height, frame.radius);
      this.builtPivotHeight = height;
    }
  }

  /** The wheels, axle, cheeks, transom and trunnions for a pivot `height` above the floor and a barrel of `radius`. */
  private buildCarriage(height: number, radius: number): void {
    for (const mesh of this.carriageMeshes) {
      mesh.removeFromParent();
      mesh.geometry.dispose();
    }
    this.carriageMeshes.length = 0;
    const add = (parent: THREE.Object3D, name: string, geometry: THREE.BufferGeometry, material: THREE.Material) => {
      const mesh = new THREE.Mesh(geometry, material);
      mesh.name = name;
      mesh.castShadow = true;
      mesh.receiveShadow = true;
      parent.add(mesh);
      this.carriageMeshes.push(mesh);
    };
    const { wood, iron } = wheelGeometries();
    const axleY = Math.min(WHEEL_RADIUS, height - 0.12);
    add(this.carriage, 'cannon-wheels', merge([wood.clone().translate(-WHEEL_TRACK, axleY, 0), wood.translate(WHEEL_TRACK, axleY, 0)]), this.materials.wood);
    add(this.carriage, 'cannon-wheel-irons', merge([iron.clone().translate(-WHEEL_TRACK, axleY, 0), iron.translate(WHEEL_TRACK, axleY, 0)]), this.materials.iron);
    add(this.carriage, 'cannon-axle', new THREE.CylinderGeometry(0.035, 0.035, 2 * WHEEL_TRACK + 0.16, 12).rotateZ(Math.PI / 2).translate(0, axleY, 0), this.materials.iron);
    // Cheeks just clear of the barrel's widest ring (1.1 radius), joined by a transom and the trail's end.
    const inner = 1.15 * radius;
    const cheek = cheekGeometry(height);
    const cheeks = merge([
      cheek.clone().translate(-(inner + CHEEK_THICKNESS / 2), 0, 0),
      cheek.translate(inner + CHEEK_THICKNESS / 2, 0, 0),
      new THREE.BoxGeometry(2 * inner, 0.08, 0.12).translate(0, 0.3 * height, 0.45 * TRAIL_LENGTH),
      new THREE.BoxGeometry(2 * inner, 0.07, 0.14).translate(0, 0.035, TRAIL_LENGTH - 0.08),
    ]);
    add(this.carriage, 'cannon-cheeks', cheeks, this.materials.wood);
    // The trunnions, on the mount (they tilt with the barrel), each capped by an iron strap on its cheek.
    const trunnionLength = inner + CHEEK_THICKNESS - 0.6 * radius + 0.02;
    const trunnion = new THREE.CylinderGeometry(0.3 * radius, 0.3 * radius, trunnionLength, 16).rotateZ(Math.PI / 2);
    add(
      this.mount,
      'cannon-trunnions',
      merge([
        trunnion.clone().translate(-(0.6 * radius + trunnionLength / 2), 0, 0),
        trunnion.translate(0.6 * radius + trunnionLength / 2, 0, 0),
      ]),
      this.materials.bronze,
    );
    const strap = new THREE.BoxGeometry(CHEEK_THICKNESS + 0.01, 0.03, 0.7 * radius).translate(0, height - 0.015 + 0.3 * radius, 0);
    add(
      this.carriage,
      'cannon-cap-squares',
      merge([strap.clone().translate(-(inner + CHEEK_THICKNESS / 2), 0, 0), strap.translate(inner + CHEEK_THICKNESS / 2, 0, 0)]),
      this.materials.iron,
    );
  }
}
