/**
 * The browser's handle on the Rust physics: the ONLY module that imports the wasm
 * package (after rapier.js's raw.ts). It loads the wasm once, wraps the generated
 * class in an idiomatic API, turns every thrown value into an Error, and owns the
 * wasm memory (call `free()` when done).
 *
 * Units: SI (m, s, rad, J). World frame: right-handed, +Y up, the human faces +Z,
 * origin on the floor below the pelvis (the same frame as three.js).
 */
import init, { Simulation as WasmSimulation } from '../../../sim-wasm/pkg/homunculus_sim.js';
// `?url` lets vite emit the .wasm as an asset with a base-relative URL, so the built
// site also works from a sub-path.
import defaultWasmUrl from '../../../sim-wasm/pkg/homunculus_sim_bg.wasm?url';

/** Floats per body pose: px, py, pz (m), qx, qy, qz, qw (unit quaternion). */
export const POSE_STRIDE = 7;
/** Floats per capsule: ax, ay, az, bx, by, bz (m, segment a→b), radius (m; 0 = no shape). */
export const SHAPE_STRIDE = 7;

/** Floats per support in supports(): height, centre x, centre z, radius (m; Infinity = floor). */
export const SUPPORT_STRIDE = 4;
/** Floats per eye in eyes(): centre x, y, z (m, world), radius (m); left eye first. */
export const EYE_STRIDE = 4;
/** The limbs whose end effectors (hands, feet) can be queried. */
export const LIMBS = ['left_arm', 'right_arm', 'left_leg', 'right_leg'] as const;
export type Limb = (typeof LIMBS)[number];

/** Where the wasm bytes come from: a URL (browser) or the bytes themselves (Node tests). */
export type WasmSource = BufferSource | URL | string | Response;

let loading: Promise<void> | null = null;

/** Instantiate the wasm module once per page; later calls share the same promise. */
function loadWasm(source: WasmSource): Promise<void> {
  if (loading) return loading;
  const pending = init({ module_or_path: source }).then(
    () => undefined,
    (cause: unknown) => {
      loading = null; // allow a retry
      throw new Error(`Could not load the physics module (${describe(source)}): ${messageOf(cause)}`);
    },
  );
  loading = pending;
  return pending;
}

/** The seated human's physics: a fixed torso with free limbs. */
export class Simulation {
  private raw: WasmSimulation | null;

  private constructor(raw: WasmSimulation) {
    this.raw = raw;
  }

  /** Load the wasm module (once) and create a simulation in its initial pose. */
  static async load(source: WasmSource = defaultWasmUrl): Promise<Simulation> {
    await loadWasm(source);
    return new Simulation(guard(() => new WasmSimulation()));
  }

  /** Physics step, s. */
  get dt(): number {
    return this.live().dt;
  }
  /** Set the physics step, s. Throws (naming the value) if NaN, ≤ 0 or too large; state kept. */
  setDt(dt: number): void {
    guard(() => this.live().set_dt(dt));
  }
  /** Simulated time since the last reset, s. */
  get time(): number {
    return this.live().time;
  }
  /** Degrees of freedom (length of q and qd). */
  get nv(): number {
    return this.live().nv;
  }
  /** Number of automatic divergence resets so far. */
  get warnings(): number {
    return this.live().warnings;
  }
  /** The simulation's warning messages so far (one per divergence reset), oldest first. */
  warningMessages(): string[] {
    return guard(() => this.live().warning_messages());
  }

  /** Advance exactly n physics steps (integer 1…1e6). Throws naming a bad n; state kept. */
  step(n: number): void {
    if (typeof n !== 'number') throw new TypeError(`step: n must be a number, got ${String(n)} (${typeof n})`);
    guard(() => this.live().step(n));
  }
  /** Back to the initial pose, time 0. */
  reset(): void {
    guard(() => this.live().reset());
  }

  /** Joint coordinate names, len nv, in q order. */
  jointNames(): string[] {
    return guard(() => this.live().joint_names());
  }
  /** Joint positions, rad, len nv (a copy). */
  q(): Float64Array {
    return guard(() => this.live().q());
  }
  /** Joint velocities, rad/s, len nv (a copy). */
  qd(): Float64Array {
    return guard(() => this.live().qd());
  }
  /** Set joint positions, rad, len nv. Throws naming the bad index/value; state kept. */
  setQ(q: Float64Array | number[]): void {
    guard(() => this.live().set_q(q));
  }
  /** Set joint velocities, rad/s, len nv. Throws naming the bad index/value; state kept. */
  setQd(qd: Float64Array | number[]): void {
    guard(() => this.live().set_qd(qd));
  }

  /** Number of moving bodies. */
  bodyCount(): number {
    return guard(() => this.live().body_count());
  }
  /** Moving body names, len bodyCount(). */
  bodyNames(): string[] {
    return guard(() => this.live().body_names());
  }
  /** World poses of the moving bodies, POSE_STRIDE per body (a copy). */
  bodyPoses(): Float64Array {
    return guard(() => this.live().body_poses());
  }
  /** One capsule per moving body in its own frame, SHAPE_STRIDE each. */
  bodyShapes(): Float64Array {
    return guard(() => this.live().body_shapes());
  }
  /** Capsules of the fixed bodies (torso, pelvis…) in the world frame, SHAPE_STRIDE each. */
  fixedShapes(): Float64Array {
    return guard(() => this.live().fixed_shapes());
  }

  /** Horizontal supports (floor, stool seat), SUPPORT_STRIDE each. */
  supports(): Float64Array {
    return guard(() => this.live().supports());
  }
  /** Eye centres and radii, EYE_STRIDE each (left, right). */
  eyes(): Float64Array {
    return guard(() => this.live().eyes());
  }
  /**
   * World position (m) of a limb's end effector (hand or foot) as [x, y, z].
   * Throws an Error naming `limb` unless it is one of LIMBS.
   */
  endEffector(limb: string): [number, number, number] {
    if (typeof limb !== 'string') {
      throw new TypeError(`endEffector: limb must be one of ${LIMBS.join(', ')}, got ${String(limb)} (${typeof limb})`);
    }
    const [x, y, z] = guard(() => this.live().end_effector(limb));
    return [x, y, z];
  }
  /** Contact points touching the seat or the floor after the last step. */
  get contacts(): number {
    return this.live().contacts;
  }
  /** Largest |q̇| over all joints, rad/s. */
  maxJointSpeed(): number {
    return guard(() => this.live().max_joint_speed());
  }

  /** Total mechanical energy, J. */
  energy(): number {
    return guard(() => this.live().energy());
  }
  /** Hex digest of the state bits (two runs agree iff bit-identical). */
  stateDigest(): string {
    return guard(() => this.live().state_digest());
  }

  /** Release the wasm memory; any later call throws. Safe to call twice. */
  free(): void {
    this.raw?.free();
    this.raw = null;
  }

  private live(): WasmSimulation {
    if (this.raw === null) throw new Error('This Simulation was freed; create a new one with Simulation.load()');
    return this.raw;
  }
}

/** Run a wasm call and rethrow anything it throws as an Error (wasm may throw strings). */
function guard<T>(call: () => T): T {
  try {
    return call();
  } catch (thrown) {
    throw thrown instanceof Error ? thrown : new Error(messageOf(thrown));
  }
}

function messageOf(thrown: unknown): string {
  return thrown instanceof Error ? thrown.message : String(thrown);
}

function describe(source: WasmSource): string {
  if (typeof source === 'string') return source;
  if (source instanceof URL) return source.href;
  if ('byteLength' in source) return `${source.byteLength} bytes`;
  return source.url || 'a Response';
}
