/**
 * The browser's handle on the Rust physics: with its sim/ neighbours (sensorimotor.ts, the
 * cycle's queries; teacher.ts, the teacher's free functions) the only code that imports the
 * wasm package (after rapier.js's raw.ts). It loads the wasm once, wraps the generated
 * class in an idiomatic API, turns every thrown value into an Error, and owns the
 * wasm memory (call `free()` when done).
 *
 * Units: SI (m, s, rad, J). World frame: right-handed, +Y up, the human faces +Z,
 * origin on the floor below the pelvis (the same frame as three.js).
 */
import init, { Simulation as WasmSimulation, shared_constants } from '../../../sim-wasm/pkg/homunculus_sim.js';
// `?url` lets vite emit the .wasm as an asset with a base-relative URL, so the built
// site also works from a sub-path.
import defaultWasmUrl from '../../../sim-wasm/pkg/homunculus_sim_bg.wasm?url';
import { EYE_NAMES, LIMBS, type EyeName, type Limb } from './body_names';
import { safeString } from './show_value';
import { Sensorimotor } from './sensorimotor';
import { checkedString, guard, messageOf } from './wasm_call';
import { EYE_STRIDE, type BallEvent, type BallState, type CannonPose, type EyeMotion, type SimConstants } from './sim_types';

export { POSE_STRIDE, SHAPE_STRIDE, SUPPORT_STRIDE, EYE_STRIDE, EYE_MOTIONS, type BallState, type SimConstants, type BallEvent, type CannonPose, type EyeMotion } from './sim_types';
export { EYE_NAMES, LIMBS, type EyeName, type Limb };

/** Where the wasm bytes come from: a URL (browser) or the bytes themselves (Node tests). */
export type WasmSource = BufferSource | URL | string | Response;

let loading: Promise<void> | null = null;
/** Whether the wasm module is instantiated (simConstants() needs it). */
let loaded = false;

let constants: SimConstants | null = null;

/**
 * The simulator's shared constants, parsed once from the wasm's JSON. Needs the wasm module
 * loaded (after the first `Simulation.load()` has resolved); throws saying so before.
 */
export function simConstants(): SimConstants {
  if (constants === null) constants = deepFreeze(JSON.parse(physicsCall('simConstants()', () => shared_constants())) as SimConstants);
  return constants;
}

/**
 * Runs `call`, a call of one of the physics module's free functions (`what` names it for the
 * message): throws saying so before the module is loaded, and rethrows a wasm error as an Error.
 */
export function physicsCall<T>(what: string, call: () => T): T {
  if (!loaded) throw new Error(`${what} needs the physics module: await Simulation.load() first`);
  return guard(call);
}

function deepFreeze<T>(value: T): T {
  if (typeof value === 'object' && value !== null) {
    for (const v of Object.values(value)) deepFreeze(v);
    Object.freeze(value);
  }
  return value;
}

/** Instantiate the wasm module once per page; later calls share the same promise. */
function loadWasm(source: WasmSource): Promise<void> {
  if (loading) return loading;
  const pending = init({ module_or_path: source }).then(
    () => {
      loaded = true;
    },
    (cause: unknown) => {
      loading = null; // allow a retry
      throw new Error(`Could not load the physics module (${describe(source)}): ${messageOf(cause)}`);
    },
  );
  loading = pending;
  return pending;
}

/** The seated human's physics: a fixed torso with free limbs, muscles and two eyes. */
export class Simulation {
  private raw: WasmSimulation | null;
  /** Muscle names (cached: they change only with loadMuscles) and their index by name. */
  private names: string[] = [];
  private indexByName = new Map<string, number>();
  /** Whether each muscle group is switched on (set_group_active), by group name. */
  private readonly groupActive = new Map<string, boolean>();
  /** The sensorimotor cycle's queries and commands on this simulation (sim/sensorimotor.ts). */
  readonly sensorimotor: Sensorimotor;

  private constructor(raw: WasmSimulation) {
    this.raw = raw;
    this.sensorimotor = new Sensorimotor(() => this.live());
    this.cacheMuscleNames();
    for (const group of this.muscleGroupNames()) this.groupActive.set(group, true);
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
    if (typeof n !== 'number') throw new TypeError(`step: n must be a number, got ${safeString(n)} (${typeof n})`);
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
      throw new TypeError(`endEffector: limb must be one of ${LIMBS.join(', ')}, got ${safeString(limb)} (${typeof limb})`);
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

  // ---- Muscles (thesis 3.2.2; 352 in the default set) ----

  /** Number of muscles. */
  get muscleCount(): number {
    return this.live().muscle_count;
  }
  /** Muscle names in activation order, len muscleCount (a copy). */
  muscleNames(): string[] {
    return [...this.names];
  }
  /** Index of the muscle called `name`; throws an Error naming it when there is none. */
  muscleIndex(name: string): number {
    const index = typeof name === 'string' ? this.indexByName.get(name) : undefined;
    if (index === undefined) {
      const shown = typeof name === 'string' ? `'${name}'` : `${safeString(name)} (${typeof name})`;
      throw new Error(`Unknown muscle ${shown}: expected one of the ${this.names.length} names of muscleNames(), e.g. '${this.names[0] ?? ''}'`);
    }
    return index;
  }
  /** Group names (neck, left_arm, right_arm, left_leg, right_leg), indexed by muscleGroupIds(). */
  muscleGroupNames(): string[] {
    return guard(() => this.live().muscle_group_names());
  }
  /** Group index of each muscle, len muscleCount. */
  muscleGroupIds(): Uint32Array {
    return guard(() => this.live().muscle_group_ids());
  }
  /** Voluntary activations as set, in [0, 1], len muscleCount. */
  activations(): Float64Array {
    return guard(() => this.live().activations());
  }
  /** Total activations after the reflex (eqs. 3.8–3.10) from the last step, len muscleCount. */
  effectiveActivations(): Float64Array {
    return guard(() => this.live().effective_activations());
  }
  /** Set the voluntary activations (len muscleCount), clipped to [0, 1]; NaN throws, state kept. */
  setActivations(activations: Float64Array | number[]): void {
    guard(() => this.live().set_activations(activations));
  }
  /** Muscle lengths at the current pose, m, len muscleCount. */
  muscleLengths(): Float64Array {
    return guard(() => this.live().muscle_lengths());
  }
  /** Muscle tensions from the last step, N, len muscleCount. */
  muscleTensions(): Float64Array {
    return guard(() => this.live().muscle_tensions());
  }
  /** Start of each muscle's points in musclePaths() (in points), len muscleCount + 1. */
  musclePathOffsets(): Uint32Array {
    return guard(() => this.live().muscle_path_offsets());
  }
  /** World positions of every muscle path point at the current pose, m, 3 per point. */
  musclePaths(): Float64Array {
    return guard(() => this.live().muscle_paths());
  }
  /**
   * Hold `group` at the current pose: a static least-activation pattern balancing gravity
   * plus a reflex around the pose; switches the group on. Returns the largest torque
   * residual, N·m (≈ 0 when the pose can be held). Throws naming an unknown group.
   */
  holdPose(group: string): number {
    const residual = guard(() => this.live().hold_pose(checkedString('group', group)));
    this.groupActive.set(group, true);
    return residual;
  }
  /** Switch a muscle group off (its activations forced to 0) or back on. Throws naming a bad value. */
  setGroupActive(group: string, active: boolean): void {
    if (typeof active !== 'boolean') {
      throw new TypeError(`setGroupActive: active must be true or false, got ${safeString(active)} (${typeof active})`);
    }
    guard(() => this.live().set_group_active(checkedString('group', group), active));
    this.groupActive.set(group, active);
  }
  /** Whether `group` is switched on (as last set through this wrapper). */
  isGroupActive(group: string): boolean {
    const active = this.groupActive.get(group);
    if (active === undefined) throw new Error(`Unknown muscle group '${group}' (expected one of ${[...this.groupActive.keys()].join(', ')})`);
    return active;
  }
  /** Replace the muscle set from a muscle file's JSON text; throws naming the muscle and field. */
  loadMuscles(json: string): void {
    guard(() => this.live().load_muscles(checkedString('muscle file', json)));
    this.cacheMuscleNames();
  }

  // ---- Controllers (thesis 3.3: the oracle; 'external' is the DNN controller's) ----

  /** The active controller: 'none' (activations as set), 'oracle' or 'external'. */
  get controller(): string {
    return this.live().controller;
  }
  /** Choose the controller by its wasm name ('none', 'oracle', 'external'); throws naming anything else. */
  setController(name: string): void {
    guard(() => this.live().set_controller(checkedString('controller', name)));
  }
  /** Egocentric head target (rad): θ yaw (+ toward the human's left), φ pitch (+ up); within ±80°, ±60°. */
  setHeadTarget(theta: number, phi: number): void {
    guard(() => this.live().set_head_target(theta, phi));
  }
  /** The head target [θ, φ] (rad). */
  headTarget(): [number, number] {
    const [theta, phi] = guard(() => this.live().head_target());
    return [theta, phi];
  }
  /**
   * Point the head at world point p (m) from the eye midpoint (the Rust look-at): sets and
   * returns the head target [θ, φ] (rad, clamped to the limits). Throws naming a bad point.
   */
  setHeadTargetToward(p: readonly number[]): [number, number] {
    const [theta, phi] = guard(() => this.live().set_head_target_toward(Float64Array.from(p)));
    return [theta, phi];
  }
  /** The head target [θ, φ] (rad) that would look at world point p (m), without setting it. */
  headAnglesToward(p: readonly number[]): [number, number] {
    const [theta, phi] = guard(() => this.live().head_angles_toward(Float64Array.from(p)));
    return [theta, phi];
  }
  /** The head's egocentric orientation now [θ, φ] (rad). */
  headOrientation(): [number, number] {
    const [theta, phi] = guard(() => this.live().head_orientation());
    return [theta, phi];
  }
  /** Target of a limb's end effector (world point, m); throws naming a bad limb or point. */
  setLimbTarget(limb: string, p: readonly number[]): void {
    guard(() => this.live().set_limb_target(checkedString('limb', limb), Float64Array.from(p)));
  }
  /** The oracle's pace for a muscle group: the largest joint-space error (rad, in (0, π]) its PD law acts on per tick (0.3 by default); throws naming a bad group or angle. */
  setOracleStepLimit(group: string, rad: number): void {
    guard(() => this.live().set_oracle_step_limit(checkedString('group', group), rad));
  }
  /** A muscle group's oracle step limit (rad). */
  oracleStepLimit(group: string): number {
    return guard(() => this.live().oracle_step_limit(checkedString('group', group)));
  }
  /** Clear a limb's target: under the oracle it returns to its natural posture. */
  clearLimbTarget(limb: string): void {
    guard(() => this.live().clear_limb_target(checkedString('limb', limb)));
  }

  // ---- World and eyes (thesis 4.2) ----

  /**
   * Place the ball: centre (m), velocity (m/s, default at rest), radius (m, default the
   * current one). Throws naming a non-finite component or a bad radius; the ball is kept.
   */
  setBall(pos: readonly number[], vel: readonly number[] = [0, 0, 0], radius = this.ball().radius): void {
    guard(() => this.live().set_ball(Float64Array.from(pos), Float64Array.from(vel), radius));
  }
  /** The ball now. */
  ball(): BallState {
    const b = guard(() => this.live().ball());
    return { pos: [b[0], b[1], b[2]], vel: [b[3], b[4], b[5]], radius: b[6] };
  }
  /**
   * Fire the cannon (thesis 5.3.2): speed (m/s, in (0, 30]), yaw (rad, + toward the human's
   * left, |yaw| ≤ π/2), pitch (rad, + up, in [−0.5, 1.3]). The ball leaves the muzzle; a new
   * shot opens. Throws naming a bad value; the state is kept.
   */
  fireCannon(speed: number, yaw: number, pitch: number): void {
    guard(() => this.live().fire_cannon(speed, yaw, pitch));
  }
  /** Aim (not fire) the cannon so a ball at `speed` (m/s) passes through `point` (m): [yaw, pitch] (rad). Throws if out of range. */
  aimCannonAt(point: readonly number[], speed: number): [number, number] {
    const a = guard(() => this.live().aim_cannon_at(Float64Array.from(point), speed));
    return [a[0], a[1]];
  }
  /** The cannon's capsules, SHAPE_STRIDE (= 7: a, b, radius) numbers each, barrel last (m, world). */
  cannonShapes(): Float64Array {
    return guard(() => this.live().cannon_shapes());
  }
  /** The cannon's base, aim and muzzle. */
  cannonPose(): CannonPose {
    const p = guard(() => this.live().cannon_pose());
    return { base: [p[0], p[1], p[2]], yaw: p[3], pitch: p[4], muzzle: [p[5], p[6], p[7]] };
  }
  /** Whether the cannon stands in the scene (the retina sees it, the ball bounces off it). */
  get cannonPresent(): boolean {
    return guard(() => this.live().cannon_present);
  }
  set cannonPresent(present: boolean) {
    guard(() => (this.live().cannon_present = present));
  }
  /** The ball events since the last call (oldest first); the queue holds 256 (see ballEventsDropped). */
  takeBallEvents(): BallEvent[] {
    return guard(() => this.live().take_ball_events()) as BallEvent[];
  }
  /** Events lost because nobody took them in time. */
  ballEventsDropped(): number {
    return guard(() => this.live().ball_events_dropped);
  }
  /** The ball's colour [r, g, b] in [0, 1], as the retina sees it (default red). */
  ballColor(): [number, number, number] {
    const c = guard(() => this.live().ball_color());
    return [c[0], c[1], c[2]];
  }
  /** Set the ball's colour [r, g, b], each in [0, 1]; throws naming a bad component. */
  setBallColor(rgb: readonly number[]): void {
    guard(() => this.live().set_ball_color(Float64Array.from(rgb)));
  }
  /** [θ, φ] of an eye, rad: θ toward the human's left, φ up (0, 0 = straight ahead). */
  eyeAngles(eye: string): [number, number] {
    const [theta, phi] = guard(() => this.live().eye_angles(checkedString('eye', eye)));
    return [theta, phi];
  }
  /** Turn an eye to (θ, φ) at once (rad, within ±π/2). Throws naming a bad value. */
  setEyeAngles(eye: string, theta: number, phi: number): void {
    guard(() => this.live().set_eye_angles(checkedString('eye', eye), theta, phi));
  }
  /** Saccade target of an eye (rad); the steps turn it there by the eye motion (≤ 900°/s by default; setEyeMotion). */
  setEyeTarget(eye: string, theta: number, phi: number): void {
    guard(() => this.live().set_eye_target(checkedString('eye', eye), theta, phi));
  }
  /**
   * How both eyes move to their targets: 'thesis' (constant 900°/s, thesis 4.3.1; the default)
   * or 'main_sequence' (ballistic saccades whose duration and peak speed follow the human main
   * sequence; sim-wasm/src/retina/saccade.rs). Kept by reset.
   */
  get eyeMotion(): EyeMotion {
    return guard(() => this.live().eye_motion()) as EyeMotion;
  }
  /** Set the eye motion ('thesis' | 'main_sequence'); throws naming a bad value. A saccade in flight is dropped. */
  setEyeMotion(motion: EyeMotion): void {
    guard(() => this.live().set_eye_motion(checkedString('eye motion', motion)));
  }
  /** Retinal positions, 2 per photoreceptor (normalised: 1 = edge of the field of view). */
  retinaLayout(eye: string): Float64Array {
    return guard(() => this.live().retina_layout(checkedString('eye', eye)));
  }
  /**
   * The Optic Nerve Vector of an eye at the current pose and ball (a CPU raycast, a few ms):
   * RGB in [0, 1] per photoreceptor, len 3·RETINA_RINGS·RETINA_ANGLES, ring-major — which is
   * also the row-major layout of the rings × angles retino-cortical map.
   */
  onv(eye: string): Float32Array {
    return guard(() => this.live().onv(checkedString('eye', eye)));
  }
  /** The retino-cortical map: RETINA_RINGS rows × RETINA_ANGLES columns × RGB (the ONV reshaped). */
  corticalMap(eye: string): Float32Array {
    return guard(() => this.live().cortical_map(checkedString('eye', eye)));
  }
  /** World unit ray directions of every `stride`-th photoreceptor (stride ≥ 1), 3 each. */
  photoreceptorDirections(eye: string, stride: number): Float64Array {
    if (!Number.isInteger(stride) || stride < 1) {
      throw new RangeError(`photoreceptorDirections: stride must be an integer ≥ 1, got ${safeString(stride)}`);
    }
    return guard(() => this.live().photoreceptor_directions(checkedString('eye', eye), stride));
  }
  /** World position of an eye's pupil (the pinhole its rays start from), m. */
  pupil(eye: string): [number, number, number] {
    const [x, y, z] = guard(() => this.live().pupil(checkedString('eye', eye)));
    return [x, y, z];
  }
  /** Gaze direction of an eye: world unit vector along its optical axis (eye centre → pupil). */
  gaze(eye: string): [number, number, number] {
    const pupil = this.pupil(eye);
    const centres = this.eyes();
    const o = EYE_NAMES.indexOf(eye as EyeName) * EYE_STRIDE;
    const d = [pupil[0] - centres[o], pupil[1] - centres[o + 1], pupil[2] - centres[o + 2]];
    const length = Math.hypot(d[0], d[1], d[2]);
    return [d[0] / length, d[1] / length, d[2] / length];
  }

  /** Release the wasm memory; any later call throws. Safe to call twice. */
  free(): void {
    this.raw?.free();
    this.raw = null;
  }

  private cacheMuscleNames(): void {
    this.names = guard(() => this.live().muscle_names());
    this.indexByName = new Map(this.names.map((name, i) => [name, i]));
  }

  private live(): WasmSimulation {
    if (this.raw === null) throw new Error('This Simulation was freed; create a new one with Simulation.load()');
    return this.raw;
  }
}

function describe(source: WasmSource): string {
  if (typeof source === 'string') return source;
  if (source instanceof URL) return source.href;
  if ('byteLength' in source) return `${source.byteLength} bytes`;
  return source.url || 'a Response';
}
