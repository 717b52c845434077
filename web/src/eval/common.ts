/**
 * What the closed-loop scenarios of `npm run eval` share (cannon.ts, foveation.ts, neck.ts,
 * reach.ts; scenarios.ts dispatches): the scenario and controller names, their options and
 * hooks, the capsules of the scene the retina ray-traces (the foveation placement rule, the
 * reaching hand's capsule), the settling before a trial, the gaze miss, segment distance and
 * angles (the vector helpers are in math/vec3.ts, the statistics in stats.ts, the clocks in
 * clock.ts). No DOM, no rendering; Node and the browser alike.
 *
 * Units: SI (m, s), angles in the JSON in degrees where the key says so.
 */
import { type CycleMode, type CycleOptions, type SensorimotorCycle } from '../cycle/sensorimotor_cycle';
import { add, cross, distance, dot, scale, sub, type Vec3 } from '../math/vec3';
import { angleToPoint } from '../sim/gaze';
import { EYE_NAMES, POSE_STRIDE, SHAPE_STRIDE, SUPPORT_STRIDE, type Simulation } from '../sim/simulation';
import type { ClockHooks } from './clock';
import { SETTLE_S } from './shots';

export const DEG = Math.PI / 180;

export const EVAL_SCENARIOS = ['cannon', 'foveation', 'neck', 'reach'] as const;
export type EvalScenario = (typeof EVAL_SCENARIOS)[number];
/** 'none' is an extra baseline: what the passive, holding body does by itself. */
export const EVAL_CONTROLLERS = ['dnn', 'oracle', 'none'] as const;
export type EvalController = (typeof EVAL_CONTROLLERS)[number];

export interface ScenarioOptions {
  /** Trials (placements) to run. */
  shots: number;
  seed: number;
  controller: EvalController;
  /** The SensorimotorCycle's options for a trial's sim (neck, reach; default its defaults). */
  cycle?: (sim: Simulation) => CycleOptions;
  /** Neck trial length (s, > NECK_SCORED_FROM_S; default NECK_DURATION_S): the command line keeps the default, tests shorten it. */
  neckDurationS?: number;
  /**
   * Whether scenarios.ts also runs the cannon's and the reach's trials under 'none', the
   * passive baseline (default true; never under 'none' itself): the command line keeps it.
   */
  passive?: boolean;
}

export interface ScenarioHooks<R> extends ClockHooks {
  /** Called after every trial (progress). */
  onTrial?: (record: R, done: number, total: number) => void;
}

// ---- Geometry: the capsules the retina ray-traces, for the placement rule ----

/** A capsule (segment a → b, radius; m, world). */
interface Capsule {
  a: Vec3;
  b: Vec3;
  radius: number;
}

/** The body's capsules (moving and fixed) and the cannon's, world frame, at the current pose. */
function sceneCapsules(sim: Simulation): Capsule[] {
  const capsules: Capsule[] = [];
  const poses = sim.bodyPoses();
  const shapes = sim.bodyShapes();
  for (let i = 0; (i + 1) * SHAPE_STRIDE <= shapes.length; i++) {
    if (shapes[i * SHAPE_STRIDE + 6] > 0) capsules.push(bodyCapsule(poses, shapes, i));
  }
  const fixed = sim.fixedShapes();
  const cannon = sim.cannonPresent ? sim.cannonShapes() : new Float64Array(0);
  for (const list of [fixed, cannon]) {
    for (let s = 0; s + SHAPE_STRIDE <= list.length; s += SHAPE_STRIDE) {
      if (!(list[s + 6] > 0)) continue;
      capsules.push({ a: [list[s], list[s + 1], list[s + 2]], b: [list[s + 3], list[s + 4], list[s + 5]], radius: list[s + 6] });
    }
  }
  return capsules;
}

/** Moving body i's capsule in the world, from bodyPoses() and bodyShapes(). */
export function bodyCapsule(poses: Float64Array, shapes: Float64Array, i: number): Capsule {
  const s = i * SHAPE_STRIDE;
  const p = i * POSE_STRIDE;
  const origin: Vec3 = [poses[p], poses[p + 1], poses[p + 2]];
  const place = (o: number): Vec3 => add(rotate(poses, p + 3, [shapes[o], shapes[o + 1], shapes[o + 2]]), origin);
  return { a: place(s), b: place(s + 3), radius: shapes[s + 6] };
}

/**
 * Whether a ball (centre c, radius r) is a fair foveation target at the current pose
 * (foveation.ts header, step 2): above the floor by its radius, clear of every capsule,
 * and its centre seen from both pupils (no capsule that does not hold the pupil, nor the
 * stool's seat, on the segment pupil → centre).
 */
export function ballInPlainView(sim: Simulation, c: readonly number[], r: number): boolean {
  if (c[1] < r) return false;
  const capsules = sceneCapsules(sim);
  if (capsules.some((k) => segmentDistance(c, c, k.a, k.b) < k.radius + r)) return false;
  const supports = sim.supports();
  const seats: Array<[number, number, number, number]> = [];
  for (let s = 0; s + SUPPORT_STRIDE <= supports.length; s += SUPPORT_STRIDE) {
    if (Number.isFinite(supports[s + 3])) seats.push([supports[s], supports[s + 1], supports[s + 2], supports[s + 3]]);
  }
  for (const eye of EYE_NAMES) {
    const pupil = sim.pupil(eye);
    for (const k of capsules) {
      if (segmentDistance(pupil, pupil, k.a, k.b) <= k.radius) continue; // inside: not seen (geometry.rs)
      if (segmentDistance(pupil, c, k.a, k.b) < k.radius) return false;
    }
    for (const [height, x, z, radius] of seats) {
      if ((pupil[1] - height) * (c[1] - height) >= 0) continue;
      const f = (height - pupil[1]) / (c[1] - pupil[1]);
      if (Math.hypot(pupil[0] + f * (c[0] - pupil[0]) - x, pupil[2] + f * (c[2] - pupil[2]) - z) <= radius) return false;
    }
  }
  return true;
}

// ---- Shared pieces ----

/** SETTLE_S of control in `controller`'s mode with no ball, as before a cannon shot. */
export async function settle(sim: Simulation, cycle: SensorimotorCycle, controller: EvalController): Promise<void> {
  sim.setBall([0, 1.1, 2], [0, 0, 0], 0);
  cycle.setMode(controller as CycleMode);
  await cycle.advance(Math.max(1, Math.round(SETTLE_S / sim.dt)));
  sim.takeBallEvents();
}

/**
 * Run `shots` trials, each on a fresh Simulation from `newSimulation()` (freed after it): the
 * clock adds each sim's time and warnings, `hooks.onTrial` hears of every record.
 */
export async function runTrials<R>(
  newSimulation: () => Promise<Simulation>,
  shots: number,
  clock: { simulated: number; warnings: number },
  hooks: ScenarioHooks<R>,
  trial: (sim: Simulation, index: number) => Promise<R>,
): Promise<R[]> {
  const records: R[] = [];
  for (let index = 0; index < shots; index++) {
    const sim = await newSimulation();
    try {
      const record = await trial(sim, index);
      clock.simulated += sim.time;
      clock.warnings += sim.warnings;
      records.push(record);
      hooks.onTrial?.(record, index + 1, shots);
    } finally {
      sim.free();
    }
  }
  return records;
}

/**
 * Least distance (m) between segments p0–p1 and q0–q1 (either may be a point): the
 * closest-point computation of Ericson, Real-Time Collision Detection §5.1.9.
 */
export function segmentDistance(p0: readonly number[], p1: readonly number[], q0: readonly number[], q1: readonly number[]): number {
  const d1 = sub(p1, p0);
  const d2 = sub(q1, q0);
  const r = sub(p0, q0);
  const a = dot(d1, d1);
  const e = dot(d2, d2);
  const f = dot(d2, r);
  const eps = 1e-18;
  let s = 0;
  let t = 0;
  if (a <= eps && e <= eps) return Math.hypot(...r);
  if (a <= eps) t = clamp01(f / e);
  else {
    const c = dot(d1, r);
    if (e <= eps) s = clamp01(-c / a);
    else {
      const b = dot(d1, d2);
      const denom = a * e - b * b;
      s = denom > 0 ? clamp01((b * f - c * e) / denom) : 0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = clamp01(-c / a);
      } else if (t > 1) {
        t = 1;
        s = clamp01((b - c) / a);
      }
    }
  }
  return distance(add(p0, scale(d1, s)), add(q0, scale(d2, t)));
}

function clamp01(x: number): number {
  return Math.min(1, Math.max(0, x));
}

export function lerp(range: readonly [number, number], u: number): number {
  return range[0] + (range[1] - range[0]) * u;
}

/** Rotate v by the unit quaternion (x, y, z, w) at q[o…o+3]. */
function rotate(q: ArrayLike<number>, o: number, v: Vec3): Vec3 {
  const u: Vec3 = [q[o], q[o + 1], q[o + 2]];
  const w = q[o + 3];
  const t = scale(cross(u, v), 2);
  return add(add(v, scale(t, w)), cross(u, t));
}

/** The angle (rad, 0…π) between two vectors. */
export function angleBetween(a: readonly number[], b: readonly number[]): number {
  // atan2(|a × b|, a · b): exact for small angles, where acos of the cosine loses digits.
  return Math.atan2(Math.hypot(...cross(a, b)), dot(a, b));
}

/** Angle (deg) between an eye's gaze and the direction from its pupil to p. */
export function gazeMissDeg(sim: Simulation, eye: string, p: readonly number[]): number {
  return ((angleToPoint(sim.pupil(eye), sim.gaze(eye), p) ?? 0) * 180) / Math.PI;
}
