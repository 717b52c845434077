/**
 * `window.homunculus`: the scripting surface of the app page (shared/API.md).
 * Installed at once with a pending `ready`; its methods work once the app is attached.
 */
import type { Emitter, Listener } from './events';
import type { SimulationLoop } from './loop';
import type { ActiveBackend } from './render/renderer';
import type { Simulation } from './sim/simulation';

/** Snapshot returned by `state()`. Times in s. */
export interface HomunculusState {
  time: number;
  /** Physics step, s (an extension of API.md: lets scripts reason in whole steps). */
  dt: number;
  paused: boolean;
  controller: 'none';
  renderer: ActiveBackend;
  /** Contact points touching the seat or the floor after the last step. */
  contacts: number;
  /** Largest joint speed |q̇|, rad/s (an extension: tells whether the body has come to rest). */
  jointSpeed: number;
  warnings: string[];
}

/** A point or direction in the world frame, m: [x, y, z]. */
export type Vec3 = [number, number, number];

export interface HomunculusApi {
  /** Resolves when the wasm is loaded and the first frame can draw; rejects on failure. */
  readonly ready: Promise<void>;
  state(): HomunculusState;
  pause(): void;
  resume(): void;
  /** Advance exactly n physics steps (default 1) and redraw. Bad n throws naming it; state kept. */
  step(n?: number): void;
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
}

/** What the API drives once the app has started. */
export interface AttachedApp {
  sim: Simulation;
  loop: SimulationLoop;
  backend: ActiveBackend;
  warnings: readonly string[];
  /** Sync meshes to the sim and draw one frame now. */
  redraw(): void;
  /** Move the camera (validated points, m). */
  setView(position: Vec3, target: Vec3): void;
}

export interface PageApiHandle {
  api: HomunculusApi;
  attach(app: AttachedApp): void;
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
      const { sim, loop, backend, warnings } = attached();
      return {
        time: sim.time,
        dt: sim.dt,
        paused: loop.isPaused,
        controller: 'none',
        renderer: backend,
        contacts: sim.contacts,
        jointSpeed: sim.maxJointSpeed(),
        warnings: [...warnings],
      };
    },
    pause: () => attached().loop.pause(),
    resume: () => attached().loop.resume(),
    step(n = 1) {
      const current = attached();
      current.loop.step(n);
      current.redraw();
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
  };

  return {
    api,
    attach(started) {
      app = started;
      resolveReady();
    },
    fail: (error) => rejectReady(error),
  };
}

/** Accept a finite [x, y, z] (m) or throw naming the bad value. */
export function vec3(name: string, value: unknown): Vec3 {
  const finite = (v: unknown): boolean => typeof v === 'number' && Number.isFinite(v);
  if (!Array.isArray(value) || value.length !== 3 || !value.every(finite)) {
    const shown = JSON.stringify(value) ?? String(value);
    throw new TypeError(`${name} must be a finite [x, y, z] in metres, got ${shown}`);
  }
  return [value[0], value[1], value[2]];
}

declare global {
  interface Window {
    homunculus: HomunculusApi;
  }
}
