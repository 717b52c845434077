/**
 * `window.homunculus`: the scripting surface of the app page (docs/api.md).
 * Installed at once with a pending `ready`; its methods work once the app is attached.
 */
import { checkVec3, type CannonControl, type FireOptions, type ThrowOptions } from './cannon_control';
import type { AvailableController } from './controller_choice';
import type { OracleFollows, ReachControl, TargetLimb } from './reach_control';
import type { DisplayParams } from './display';
import type { Emitter, Listener } from './events';
import type { SimulationLoop } from './loop';
import type { ActiveBackend } from '../render/renderer';
import { gazeError } from '../render/vision_view';
import type { ScenePhase } from '../scenes/scene';
import type { MuscleInfo } from '../sim/muscle_info';
import { describeMuscle } from '../sim/muscle_info';
import { safeString } from '../sim/show_value';
import { EYE_NAMES, type BallState, type EyeMotion, type Simulation } from '../sim/simulation';
import type { ViewController } from './view_controller';
import type { Vec3 } from '../math/vec3';
/** A point or direction in the world frame, m: [x, y, z] (math/vec3.ts). */
export type { Vec3 } from '../math/vec3';

/** Snapshot returned by `state()`. Times in s. */
export interface HomunculusState {
  time: number;
  /** Physics step, s (an extension: lets scripts reason in whole steps). */
  dt: number;
  paused: boolean;
  /** (An extension) Simulated s per wall-clock s: the GUI's "time scale", ?speed= (0.1–2, default 1). */
  timeScale: number;
  /** The running controller. */
  controller: AvailableController;
  /** The controller networks (an extension): loading, ready (with the manifest's config) or failed (with the message naming the file). */
  models: ModelsState;
  renderer: ActiveBackend;
  /** Contact points touching the seat or the floor after the last step. */
  contacts: number;
  /** Largest joint speed |q̇|, rad/s (an extension: tells whether the body has come to rest). */
  jointSpeed: number;
  /** (An extension) How often the simulation diverged and went back to its last good pose at rest; each is also a warning. */
  divergenceResets: number;
  warnings: string[];
  /** The running scene (?scene=). */
  scene: string;
  /** Id of the scene timeline's current phase (e.g. 'hold', 'neck-off', 'neck-on'), or null. */
  scenePhase: string | null;
  /** The ball: centre (m), velocity (m/s), radius (m). */
  ball: BallState;
  /** Eye angles (rad): θ toward the human's left, φ up. */
  eyes: Record<'left' | 'right', { theta: number; phi: number }>;
  /** (An extension) How the eyes move to their targets: 'thesis' (900°/s) or 'main_sequence' (setEyeMotion). */
  eyeMotion: EyeMotion;
  /** (An extension) Per eye, the angle (rad) between its optical axis and the line to the ball's centre; null without a ball. */
  gazeError: Record<'left' | 'right', number | null>;
  /** (An extension) The cannon: aim (rad), muzzle (m), the GUI's speed (m/s) and auto-fire. */
  cannon: CannonState;
  /** The head's egocentric orientation now (rad): θ toward the human's left, φ up. */
  head: { theta: number; phi: number };
  /** The reach target (see setTarget). */
  target: TargetState;
  /** The display toggles. */
  display: DisplayParams;
  /** The picked muscle's name, or null. */
  selectedMuscle: string | null;
}

/** The cannon's state (thesis 5.3.2). */
export interface CannonState {
  /** Barrel aim (rad): yaw + toward the human's left, pitch + up. */
  yaw: number;
  pitch: number;
  /** Centre of the muzzle (m, world). */
  muzzle: Vec3;
  /** Speed of the next shot unless fireCannon names one (m/s). */
  speed: number;
  /** Whether a shot leaves every `interval` s of simulated time. */
  autoFire: boolean;
  interval: number;
  /** Simulated time of the next auto-fired shot (s), or null. */
  nextShotTime: number | null;
}

/** Where the DNN controller's networks stand. */
export interface ModelsState {
  state: 'loading' | 'ready' | 'failed';
  /** The ModelLoadError message ('<file>: <problem>') when failed, else null. */
  error: string | null;
  /** The manifest's config (e.g. 'tiny', 'full') once ready, else null. */
  config: string | null;
}

/** The reach target: what the head looks at and the chosen limb reaches for under the oracle. */
export interface TargetState {
  /** World point, m. */
  position: Vec3;
  /** The limb reaching for it ('none': only the head follows). */
  limb: TargetLimb;
  /** Whether the marker is drawn (and draggable): under the oracle, or shown explicitly. */
  visible: boolean;
  /** The head target set toward it by the look-at (rad), from the eye midpoint. */
  headTarget: { theta: number; phi: number };
  /** What the oracle pursues: this target, or the ball (setOracleFollows). */
  oracleFollows: OracleFollows;
  /** The limb the sensorimotor cycle sends to the ball (under 'dnn', or the oracle following the ball), or null. */
  reachingLimb: string | null;
}

export interface HomunculusApi {
  /**
   * Resolves when the wasm is loaded, the first frame can draw and the controller networks
   * have loaded or failed to (state().models says which); rejects when the app cannot start.
   */
  readonly ready: Promise<void>;
  state(): HomunculusState;
  pause(): void;
  resume(): void;
  /**
   * Advance exactly n physics steps (default 1) and redraw. Bad n throws naming it; state
   * kept. Under 'oracle' and 'none' the steps have run on return; under 'dnn' (whose
   * networks answer asynchronously) await the returned promise.
   */
  step(n?: number): Promise<void>;
  reset(): void;
  /** Subscribe to 'contact' | 'miss' | 'warning' | 'error'; returns an unsubscribe function. */
  on(event: string, callback: Listener): () => void;
  /** For tests: a plain-array copy of body_poses() (7 per body: position m, quaternion xyzw). */
  bodyPoses(): number[];
  /** Body names in body_poses() order. */
  bodyNames(): string[];
  /**
   * World position (m) of a limb's end effector: limb is 'left_arm', 'right_arm',
   * 'left_leg' or 'right_leg'; anything else throws an Error naming it.
   */
  endEffector(limb: string): Vec3;
  /**
   * Place the camera at `position` looking at `target` (world, m) and redraw. Throws
   * naming a value that is not a finite [x, y, z].
   */
  setView(position: Vec3, target: Vec3): void;

  // Muscles (thesis 3.2.2)
  /** Muscle names in activation order (352 in the default set). */
  muscleNames(): string[];
  /** {name, group, length (m), force (N), activation, voluntary, groupActive} of one muscle; throws naming an unknown name. */
  muscleInfo(name: string): MuscleInfo;
  /** World points (m) of a muscle's path at the current pose: origin, via points, insertion. */
  musclePath(name: string): Vec3[];
  /** Show a muscle's card and highlight it (null: none). Returns its info. Throws naming an unknown name. */
  selectMuscle(name: string | null): MuscleInfo | null;
  /** Pick the muscle line nearest canvas point (x, y) (CSS px, top-left origin), as a click does; its name or null. */
  pickMuscleAt(x: number, y: number): string | null;
  /** Switch a muscle group (neck, left_arm, right_arm, left_leg, right_leg) off or back on. */
  setMuscleGroupActive(group: string, active: boolean): void;

  // World and eyes (thesis 4.2)
  /** Place the ball: centre (m), velocity (m/s, default at rest), radius (m, default unchanged); redraws. */
  setBall(pos: Vec3, vel?: Vec3, radius?: number): void;
  /** Turn an eye ('left' | 'right') to (θ, φ), rad within ±π/2; redraws. */
  setEyeAngles(eye: string, theta: number, phi: number): void;
  /**
   * (An extension) How both eyes move to their saccade targets: 'thesis' (constant 900°/s, the
   * default) or 'main_sequence' (saccades of human duration and peak speed; docs/fidelity.md).
   */
  setEyeMotion(motion: EyeMotion): void;

  // Shots (thesis 5.3.2): the ball's flights end in 'contact' and 'miss' events (on())
  /**
   * Fire the cannon: speed (m/s, in [0.5, 30]; default the Cannon folder's), yaw (rad, |yaw|
   * ≤ π/2, + toward the human's left) and pitch (rad, in [−0.5, 1.3], + up) default to the
   * current aim. The ball leaves the muzzle; a shot opens. Throws naming a bad value; nothing
   * changes then. Redraws; returns the shot fired.
   */
  fireCannon(options?: FireOptions): Required<FireOptions>;
  /**
   * Throw the ball by hand: from [x, y, z] (m), velocity [vx, vy, vz] (m/s), radius (m, in
   * (0, 0.5]; default the current ball's). A shot opens as for the cannon. Throws naming a
   * bad value; nothing changes then. Redraws.
   */
  throwBall(options: ThrowOptions): void;
  /**
   * (An extension) Turn the barrel, without firing, so a ball at `speed` m/s (default the
   * Cannon folder's) passes through `point` (m); returns {yaw, pitch} (rad). Throws naming an
   * unreachable point or a bad speed.
   */
  aimCannonAt(point: Vec3, speed?: number): { yaw: number; pitch: number };
  /** (An extension) Switch auto-fire on or off, optionally with a new interval (s of simulated time, in [0.2, 30]). */
  setAutoFire(enabled: boolean, interval?: number): CannonState;

  // Controllers (thesis 3.3) and the reach target
  /**
   * Choose the controller: 'dnn' (the 15 networks: the eyes foveate what they see, the
   * head and limbs follow; thesis Fig. 4.13), 'oracle' (IK + inverse dynamics + muscle
   * optimisation, toward the reach target) or 'none' (activations as set). 'dnn' before
   * the networks have loaded, or after they failed to (the reason is named), or any other
   * value, is shown in the status line and thrown as an Error; the current one is kept.
   */
  setController(name: 'oracle' | 'none' | 'dnn'): void;
  /**
   * Move the reach target to world point `position` (m; clamped to a box around the human)
   * and optionally pick the limb that reaches for it ('left_arm' | 'right_arm' | 'left_leg'
   * | 'right_leg' | 'none'). The head looks at it (the look-at, from the eye midpoint) and
   * the limb reaches for it whenever the oracle runs — as when the marker is dragged.
   * Redraws; returns the new target. Throws naming a bad point or limb; nothing changes.
   */
  setTarget(position: Vec3, options?: { limb?: TargetLimb }): TargetState;
  /**
   * What the oracle pursues: 'target' (the draggable target, the default) or 'ball' (the
   * eyes foveate the ball, the head looks at it, the nearest suitable limb reaches for it).
   * Throws naming anything else; nothing changes then.
   */
  setOracleFollows(follows: OracleFollows): void;
  /** Canvas pixel (CSS px, top-left origin) of the target marker's centre, or null when hidden: where to press to drag it. */
  targetOnCanvas(): [number, number] | null;

  // Display
  /** Change display toggles ({muscles, skin, photoreceptorRays, gazeLines, retinaPanels}: booleans); returns them all. */
  setDisplay(changes: Partial<DisplayParams>): DisplayParams;
  /** Canvas pixel (CSS px, top-left origin) where world point p (m) is drawn, or null behind the camera. */
  projectToCanvas(p: Vec3): [number, number] | null;
  /** The human's bounding box as drawn: the canvas rectangle (CSS px, top-left origin) its 3-D box's corners project into, or null when part of it is behind the camera. */
  humanOnCanvas(): { left: number; top: number; right: number; bottom: number } | null;
  /** Frame the human in the part of the view no panel covers, and keep it framed as the layout changes (key F). */
  frameHuman(): void;
  /**
   * For tests of recovery: lose the 3-D view's graphics device as a GPU reset would (WebGPU:
   * the device is destroyed; WebGL2: the context is lost and restored). The page draws again
   * with a new renderer and the simulation goes on; the status line says so once.
   */
  simulateDeviceLoss(): void;
}

/** What the API drives once the app has started. */
export interface AttachedApp {
  sim: Simulation;
  loop: SimulationLoop;
  backend: ActiveBackend;
  warnings: readonly string[];
  scene: string;
  /** The scene timeline's phase now, or null. */
  phase(): ScenePhase | null;
  view: ViewController;
  /** The controller choice and the reach target. */
  reach: ReachControl;
  /** Where the controller networks stand (default: ready, none needed). */
  models?(): ModelsState;
  /** Exactly n steps through the controller, resolving once run (default: loop.step). */
  stepExactly?(n: number): Promise<void>;
  /** The target marker's canvas pixel, or null (TargetDrag.markerOnCanvas). */
  targetOnCanvas(): [number, number] | null;
  /** Sync meshes and the retina panels to the sim now; the next animation frame draws the view. */
  redraw(): void;
  /** Move the camera (validated points, m). */
  setView(position: Vec3, target: Vec3): void;
  /** The human's projected box (HomunculusApi.humanOnCanvas). */
  humanOnCanvas?(): { left: number; top: number; right: number; bottom: number } | null;
  /** Frame the human now (HomunculusApi.frameHuman). */
  frameHuman?(): void;
  /** Lose the renderer's device on purpose (HomunculusApi.simulateDeviceLoss). */
  simulateDeviceLoss?(): void;
  /** The cannon and its auto-fire (none: fireCannon and throwBall throw). */
  cannon?: CannonControl;
  /** Deliver the queued ball events to on('contact' | 'miss') subscribers (after steps). */
  drainEvents?(): void;
}

export interface PageApiHandle {
  api: HomunculusApi;
  /** The app is wired; `ready` resolves once `settled` (the networks' load) has too. */
  attach(app: AttachedApp, settled?: Promise<unknown>): void;
  fail(error: Error): void;
}

export function createPageApi(emitter: Emitter): PageApiHandle {
  let app: AttachedApp | null = null;
  let resolveReady!: () => void;
  let rejectReady!: (error: Error) => void;
  const ready = new Promise<void>((resolve, reject) => {
    resolveReady = resolve;
    rejectReady = reject;
  });
  // A failure is also shown in the status line; don't let an unawaited `ready`
  // turn it into an "uncaught (in promise)" console error too.
  ready.catch(() => {});

  const attached = (): AttachedApp => {
    if (app === null) throw new Error('homunculus is not ready yet: await homunculus.ready first');
    return app;
  };

  const api: HomunculusApi = {
    ready,
    state() {
      const { sim, loop, backend, warnings, scene, view } = attached();
      const eyes = Object.fromEntries(
        EYE_NAMES.map((eye) => {
          const [theta, phi] = sim.eyeAngles(eye);
          return [eye, { theta, phi }];
        }),
      ) as HomunculusState['eyes'];
      return {
        time: sim.time,
        dt: sim.dt,
        paused: loop.isPaused,
        timeScale: loop.timeScale,
        controller: attached().reach.controller,
        models: attached().models?.() ?? { state: 'ready', error: null, config: null },
        renderer: backend,
        contacts: sim.contacts,
        jointSpeed: sim.maxJointSpeed(),
        divergenceResets: sim.warnings,
        warnings: [...warnings],
        scene,
        scenePhase: attached().phase()?.id ?? null,
        ball: sim.ball(),
        eyes,
        eyeMotion: sim.eyeMotion,
        gazeError: Object.fromEntries(EYE_NAMES.map((eye) => [eye, gazeError(sim.pupil(eye), sim.gaze(eye), sim.ball())])) as HomunculusState['gazeError'],
        cannon: cannonOf(attached()),
        head: headOf(sim),
        target: targetOf(attached().reach),
        display: { ...view.display },
        selectedMuscle: view.selected,
      };
    },
    pause: () => attached().loop.pause(),
    resume: () => attached().loop.resume(),
    step(n = 1) {
      const current = attached();
      const drain = () => current.drainEvents?.();
      if (current.stepExactly === undefined) {
        current.loop.step(n);
        drain();
        current.redraw();
        return Promise.resolve();
      }
      const done = current.stepExactly(n); // throws at once for a bad n
      drain();
      current.redraw(); // the steps that already ran (all of them under 'oracle' and 'none')
      return done.then(() => {
        drain();
        current.redraw();
      });
    },
    reset() {
      const current = attached();
      current.loop.reset();
      current.redraw();
    },
    on: (event, callback) => emitter.on(event, callback),
    bodyPoses: () => Array.from(attached().sim.bodyPoses()),
    bodyNames: () => attached().sim.bodyNames(),
    endEffector: (limb) => attached().sim.endEffector(limb),
    setView(position, target) {
      const current = attached();
      current.setView(vec3('position', position), vec3('target', target));
      current.redraw();
    },

    muscleNames: () => attached().sim.muscleNames(),
    muscleInfo: (name) => describeMuscle(attached().sim, name),
    musclePath(name) {
      const { sim } = attached();
      const k = sim.muscleIndex(name);
      const offsets = sim.musclePathOffsets();
      const points = sim.musclePaths();
      const path: Vec3[] = [];
      for (let p = offsets[k]; p < offsets[k + 1]; p++) path.push([points[3 * p], points[3 * p + 1], points[3 * p + 2]]);
      return path;
    },
    selectMuscle(name) {
      if (name !== null && typeof name !== 'string') {
        throw new TypeError(`selectMuscle: name must be a muscle name or null, got ${safeString(name)} (${typeof name})`);
      }
      return attached().view.select(name);
    },
    pickMuscleAt: (x, y) => attached().view.pickAt(x, y),
    setMuscleGroupActive(group, active) {
      const current = attached();
      current.view.setGroupActive(group, active);
      current.redraw();
    },
    setBall(pos, vel = [0, 0, 0], radius) {
      const current = attached();
      const position = vec3('ball position', pos);
      const velocity = vec3('ball velocity', vel);
      if (radius !== undefined && !(typeof radius === 'number' && Number.isFinite(radius) && radius >= 0)) {
        throw new TypeError(`ball radius must be a finite number of metres ≥ 0, got ${safeString(radius)}`);
      }
      current.sim.setBall(position, velocity, radius);
      current.redraw();
    },
    setEyeAngles(eye, theta, phi) {
      const current = attached();
      // The wasm binding would turn '0.1', null or true into a number: only numbers pass.
      for (const [name, angle] of [['eye theta', theta], ['eye phi', phi]] as const) {
        if (typeof angle !== 'number') throw new TypeError(`${name} must be a finite angle in [−π/2, π/2] rad, got ${safeString(angle)} (${typeof angle})`);
      }
      current.sim.setEyeAngles(eye, theta, phi);
      current.redraw();
    },
    setEyeMotion(motion) {
      attached().sim.setEyeMotion(motion);
    },
    fireCannon(options) {
      const current = attached();
      const shot = cannonControl(current).fire(options);
      current.redraw();
      return shot;
    },
    throwBall(options) {
      const current = attached();
      cannonControl(current).throwBall(options);
      current.redraw();
    },
    aimCannonAt(point, speed) {
      const current = attached();
      const [yaw, pitch] = cannonControl(current).aimAt(vec3('aim point', point), speed);
      current.redraw();
      return { yaw, pitch };
    },
    setAutoFire(enabled, interval) {
      const current = attached();
      cannonControl(current).setAutoFire(enabled, interval);
      return cannonOf(current);
    },
    setController(name) {
      attached().reach.setController(name);
    },
    setTarget(position, options = {}) {
      const current = attached();
      if (typeof options !== 'object' || options === null) {
        throw new TypeError(`setTarget: options must be an object like {limb: 'right_arm'}, got ${safeString(options)}`);
      }
      current.reach.setTarget(vec3('target', position), options.limb);
      current.redraw();
      return targetOf(current.reach);
    },
    setOracleFollows(follows) {
      attached().reach.setOracleFollows(follows);
    },
    targetOnCanvas: () => attached().targetOnCanvas(),
    setDisplay(changes) {
      const current = attached();
      const display = current.view.setDisplay(changes);
      current.redraw();
      return display;
    },
    projectToCanvas: (p) => attached().view.project(vec3('point', p)),
    humanOnCanvas: () => attached().humanOnCanvas?.() ?? null,
    frameHuman() {
      const current = attached();
      current.frameHuman?.();
      current.redraw();
    },
    simulateDeviceLoss() {
      const current = attached();
      if (current.simulateDeviceLoss === undefined) throw new Error('simulateDeviceLoss: this app has no 3-D view to lose');
      current.simulateDeviceLoss();
    },
  };

  return {
    api,
    attach(started, settled = Promise.resolve()) {
      app = started;
      settled.then(
        () => resolveReady(),
        () => resolveReady(), // a failed network load leaves the other controllers: still ready
      );
    },
    fail: (error) => rejectReady(error),
  };
}

function headOf(sim: Simulation): { theta: number; phi: number } {
  const [theta, phi] = sim.headOrientation();
  return { theta, phi };
}

function cannonControl(app: AttachedApp): CannonControl {
  if (app.cannon === undefined) throw new Error('this page has no cannon control');
  return app.cannon;
}

function cannonOf(app: AttachedApp): CannonState {
  const pose = app.sim.cannonPose();
  const params = app.cannon?.params;
  return {
    yaw: pose.yaw,
    pitch: pose.pitch,
    muzzle: pose.muzzle,
    speed: params?.speed ?? 0,
    autoFire: params?.autoFire ?? false,
    interval: params?.interval ?? 0,
    nextShotTime: app.cannon?.nextShotTime ?? null,
  };
}

function targetOf(reach: ReachControl): TargetState {
  const [theta, phi] = reach.headTarget;
  return {
    position: reach.target,
    limb: reach.params.limb,
    visible: reach.markerVisible,
    headTarget: { theta, phi },
    oracleFollows: reach.params.oracleFollows,
    reachingLimb: reach.reachingLimb,
  };
}

/** Accept a finite [x, y, z] (m) or throw naming the bad value: the one check of the page's points. */
export function vec3(name: string, value: unknown): Vec3 {
  return checkVec3(name, value);
}

declare global {
  interface Window {
    homunculus: HomunculusApi;
  }
}
