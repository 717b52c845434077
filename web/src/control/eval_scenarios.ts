/**
 * The closed-loop scenarios of `npm run eval` besides the cannon (eval_runner.ts): foveation,
 * neck and reach, each against the target of its issue, under one controller (dnn | oracle |
 * none), from a seeded stream (mulberry32 from `--seed`; the same draws for every controller).
 * Every trial runs on a fresh Simulation from `newSimulation()` (freed after it), for the
 * reason the cannon's header gives: sim.reset() keeps what the user set. `--shots N` is the
 * number of trials of every scenario. No DOM, no rendering; Node and the browser alike.
 *
 * **foveation** — target: a ball anywhere within 60° of the gaze is foveated to within 1° in
 * at most two saccades for ≥ 95 % of placements. One placement:
 *   1. `restInHoldingPose` (arms hanging, every group holding it: the body stays put under
 *      the sim's controller 'none' — about 0.003 rad of drift in 1 s), both eyes at (0, 0);
 *   2. the ball, radius uniform in [0.08, 0.12] m (the training range), static at a direction
 *      within 60° of the cyclopean gaze (the mean of the two pupils and of the two gaze
 *      directions): cos of the angle uniform in [cos 60°, 1] (uniform over the spherical cap),
 *      azimuth uniform; distance uniform in [0.5, 4] m from the cyclopean pupil. A draw is
 *      redrawn when the ball would not be a fair target: its centre below one radius above
 *      the floor, its surface overlapping a capsule of the scene (body, torso, cannon), or its
 *      centre hidden from either pupil — the segment pupil → centre passing through a body,
 *      torso or cannon capsule or the stool's seat. That is the training data's rule (centre
 *      the first thing seen from both pupils, sim-wasm/src/retina/synth.rs) done in TS on the
 *      capsules the retina ray-traces (a capsule holding the pupil — the skull — is not seen,
 *      as in the raycaster); the stool's legs are left out (below the seat, behind the
 *      thighs). A cruder rule (y < r, z < 0.2 m) would count a ball in the cannon's barrel or
 *      behind a knee as the network's miss. In a check of 3,000 draws (2026-12-13) 15 % fell
 *      below the floor (low directions far away) and 5 were hidden or overlapping (3 at the
 *      cannon, 2 at the knees): the placements are the cap's draws above the floor. The
 *      redraw count is reported;
 *   3. up to two saccades. A saccade: for each eye the controller's answer on the current view
 *      — dnn: the foveation net (`foveation_left` / `foveation_right`) on the eye's ONV,
 *      (Δθ, Δφ); oracle: the exact angles (sim.foveatingAngles); none: no movement — both
 *      views taken before either eye moves, as in the cycle; the eye's target = its angles +
 *      Δ, clamped to ±π/2; then physics steps, the ball re-placed at rest before every step
 *      (it would fall), until both eyes are within 1e-6 rad of their targets or 0.25 s have
 *      passed. After each saccade each eye's miss: the angle between its gaze and the
 *      direction from its pupil to the ball's centre (`gazeMissDeg`); a trial's miss is the
 *      worse eye's. Success: both eyes within 1° after saccade 1 or 2.
 *
 * **neck** — target: the head follows a slowly moving target with RMS error ≤ 3°. One trial
 * (`--shots` of them, default 5): `restInHoldingPose`, the SensorimotorCycle
 * (sensorimotor_cycle.ts, all of it: eyes, neck and limbs) in the chosen mode, `SETTLE_S` of
 * control with no ball (as the cannon), then 10 s with the ball (radius 0.1) on a seeded Lissajous path 1.5 m from the eye
 * midpoint of the holding pose, at head angles θ(t) = 25° sin(2π t / 8 s + p₁),
 * φ(t) = 12° sin(2π t / 5 s + p₂) around straight ahead (peak ≈ 20°/s and 15°/s; p₁, p₂
 * uniform in [0, 2π)), direction (cos φ sin θ, sin φ, cos φ cos θ) — the convention of the
 * Rust head angles (control/task.rs, look_at.rs): θ + toward the human's left (+X), φ + up.
 * The ball moves kinematically: re-placed before every step with its path velocity. The
 * error, sampled after every step: the angle between the skull's forward axis (skullRotation
 * · +Z, the axis headOrientation reports as (θ, φ)) and the direction from the current eye
 * midpoint to the ball. That is the geometry itself, not sim.headAnglesToward, which aims
 * from the eye midpoint of the head pose its IK predicts (the oracle's own target) and clamps
 * to the head limits; the unit test checks the two agree once the head has settled. RMS over
 * t ∈ [2, 10] s (2 s to lock on). The limbs are left to the cycle, and it reaches at times:
 * the ball itself, 1.5 m from the eyes, is about 1.8 m from the hanging hands (beyond the limb
 * choice's 1.5 m `maxReach`), but its path speed, up to ≈ 0.6 m/s, is over the 0.5 m/s at
 * which the oracle takes a ball moving toward the body for a shot and aims at its predicted
 * crossing of z = 0.3 m, within reach; the DNN reaches by its perceived distances. The torso
 * is fixed, so an arm moving does not move the head, and the crossing point is far from the
 * ball (no contact); the share of control ticks with a limb reaching is reported.
 *
 * **reach** — target: a hand reaches a static reachable ball to within 3 cm within 1.0 s for
 * ≥ 90 % of trials. One trial: `restInHoldingPose`, the cycle in the chosen mode, `SETTLE_S`
 * with no ball, then the ball (radius 0.1) shown at a seeded point of `REACH_BOX` and held
 * there (re-placed at rest before every step) for 1.0 s. The box is in front of the chest,
 * within the arms' reach: shoulders at y ≈ 1.02 m, z ≈ −0.02 m, upper arm + forearm + hand to
 * the palm ≈ 0.64 m; the motor training targets (sample_limb_target: comfortable joint ranges,
 * holdable all the way from rest) are not exported to wasm, so the box was chosen by running
 * the oracle over it: 30 of 30 trials of seed 2 reached (2026-12-13); over the wider box
 * x ∈ [−0.35, 0.35], y ∈ [0.8, 1.3], z ∈ [0.3, 0.55] m only 22 of 30 (the misses high in
 * front of the face, or far out to a side). Success: the end effector of the REACHING hand
 * (the cycle's reaching limb after that step's tick) — the palm centre, 1 cm palmar of the
 * hand capsule's axis — within `REACH_WITHIN_M` of the ball's SURFACE (distance to the centre
 * − radius ≤ 3 cm) at some step. A hand that was not sent (the DNN's resting limb drifting
 * onto the ball) does not count; such trials are counted apart. The hand is not stopped by
 * the ball: contacts are impulses shared by the masses and an overlap is undone by moving the
 * light ball alone (world/ball_dynamics.rs), and the ball is put back every step, so a hand
 * pushing on it passes into it (under the oracle, which aims at the centre, the palm gets
 * ≈ 2 cm inside, the hand's capsule ≈ 4 cm). "Within 3 cm" is thus from outside or inside, i.e. a palm on (or in) the
 * ball; a touch with the fingertips alone leaves the palm ≈ 10 cm off. Also reported: the
 * least palm distances to the surface (< 0: inside) and the centre, the least gap between a
 * hand's capsule and the ball (< 0: overlapping), the time to reach, and which limb the
 * cycle chose (the one reaching at most control ticks).
 *
 * **all** (`runAllEval`) — the four in turn (cannon, foveation, neck, reach) under one
 * controller and seed, each from its own seeded stream as when run alone, with `ALL_SHOTS`
 * trials (the cannon's 100, its target's count) or one count for all; returns every
 * scenario's figures, its pass against its target (the cannon: rate ≥ `CANNON_TARGET.rate`)
 * and the cannon run's compute per control tick (eval_runner.ts header, control_tick).
 *
 * Units: SI (m, s), angles in the JSON in degrees where the key says so.
 */
import { restInHoldingPose } from '../scenes/holding_pose';
import { EYE_NAMES, LIMBS, POSE_STRIDE, SHAPE_STRIDE, SUPPORT_STRIDE, type EyeName, type Limb, type Simulation } from '../sim/simulation';
import {
  ALL_SHOTS,
  CANNON_TARGET,
  EVAL_SCENARIOS,
  SETTLE_S,
  describeShot,
  distance,
  gazeMissDeg,
  mean,
  median,
  processCpuSeconds,
  runCannonEval,
  seededRandom,
  type ControlTickCompute,
  type EvalController,
  type EvalResult,
  type EvalScenario,
} from './eval_runner';
import type { NetworkSet } from './network_set';
import { MAX_EYE_ANGLE, SensorimotorCycle, type CycleMode, type CycleOptions } from './sensorimotor_cycle';

type Vec3 = [number, number, number];

const DEG = Math.PI / 180;

// ---- Targets (the issues' thresholds) ----

/** Foveation: placements within this of the gaze (deg) … */
export const FOVEATION_ECCENTRICITY_DEG = 60;
/** … foveated to within this (deg, both eyes) … */
export const FOVEATION_WITHIN_DEG = 1;
/** … in at most this many saccades … */
export const FOVEATION_SACCADES = 2;
/** … for at least this share of placements. */
export const FOVEATION_RATE = 0.95;
/** Neck: RMS error of the head's direction (deg, mean over trials) at most this. */
export const NECK_RMS_DEG = 3;
/** Reach: the palm within this of the ball's surface (m) … */
export const REACH_WITHIN_M = 0.03;
/** … within this time of the ball appearing (s) … */
export const REACH_TIME_S = 1.0;
/** … for at least this share of trials. */
export const REACH_RATE = 0.9;

// ---- Scenario parameters ----

/** Foveation ball distance from the cyclopean pupil (m) and radius (m): the training ranges. */
export const FOVEATION_DISTANCE_M = [0.5, 4] as const;
export const FOVEATION_RADIUS_M = [0.08, 0.12] as const;
/** Longest saccade (s): 60° at 900°/s takes 67 ms. */
export const SACCADE_CAP_S = 0.25;
/** An eye within this of its target (rad) has arrived. */
export const SACCADE_ARRIVED_RAD = 1e-6;
/** Neck: the ball's path (distance from the eyes, amplitudes, periods), trial length, scoring start. */
export const NECK_PATH = { distance_m: 1.5, amplitude_deg: [25, 12], period_s: [8, 5], radius_m: 0.1 } as const;
export const NECK_DURATION_S = 10;
export const NECK_SCORED_FROM_S = 2;
/** Reach: ball centres (m, world), in front of the chest within the arms' reach; ball radius (m). */
export const REACH_BOX = { x: [-0.3, 0.3], y: [0.8, 1.2], z: [0.3, 0.45] } as const;
export const REACH_RADIUS_M = 0.1;
/** Most redraws of one placement before giving up (a broken geometry, not bad luck). */
const MAX_REDRAWS = 1000;

export interface ScenarioOptions {
  /** Trials (placements) to run. */
  shots: number;
  seed: number;
  controller: EvalController;
  /** The SensorimotorCycle's options for a trial's sim (neck, reach; default its defaults). */
  cycle?: (sim: Simulation) => CycleOptions;
  /** Neck trial length (s, > NECK_SCORED_FROM_S; default NECK_DURATION_S): the command line keeps the default, tests shorten it. */
  neckDurationS?: number;
}

export interface ScenarioHooks<R> {
  /** Called after every trial (progress). */
  onTrial?: (record: R, done: number, total: number) => void;
  /** Wall clock in ms (default performance.now). */
  now?: () => number;
  /** CPU seconds of this process (default Node's process.cpuUsage; NaN elsewhere). */
  cpuSeconds?: () => number;
}

/** The run's bookkeeping every scenario reports. */
interface RunFigures {
  simulated_s: number;
  wall_s: number;
  cpu_s: number;
  sim_warnings: number;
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
function bodyCapsule(poses: Float64Array, shapes: Float64Array, i: number): Capsule {
  const s = i * SHAPE_STRIDE;
  const p = i * POSE_STRIDE;
  const origin: Vec3 = [poses[p], poses[p + 1], poses[p + 2]];
  const place = (o: number): Vec3 => add(rotate(poses, p + 3, [shapes[o], shapes[o + 1], shapes[o + 2]]), origin);
  return { a: place(s), b: place(s + 3), radius: shapes[s + 6] };
}

/**
 * Whether a ball (centre c, radius r) is a fair foveation target at the current pose
 * (module header): above the floor by its radius, clear of every capsule, and its centre
 * seen from both pupils (no capsule that does not hold the pupil, nor the stool's seat, on
 * the segment pupil → centre).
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

// ---- Foveation ----

/** The cyclopean eye: the mean of the pupils, the mean gaze, and left/up axes orthogonal to it. */
export interface CyclopeanEye {
  origin: Vec3;
  gaze: Vec3;
  left: Vec3;
  up: Vec3;
}

/** The cyclopean eye now; left and up from the skull's +X, +Y made orthogonal to the gaze. */
export function cyclopeanEye(sim: Simulation): CyclopeanEye {
  const [pl, pr] = EYE_NAMES.map((e) => sim.pupil(e));
  const [gl, gr] = EYE_NAMES.map((e) => sim.gaze(e));
  const origin = scale(add(pl, pr), 0.5);
  const gaze = normalise(add(gl, gr));
  const r = sim.skullRotation();
  const skullUp: Vec3 = [r[1], r[4], r[7]];
  const up = normalise(sub(skullUp, scale(gaze, dot(skullUp, gaze))));
  return { origin, gaze, left: cross(up, gaze), up };
}

/** One foveation placement: ball centre (m), radius (m), angle from the gaze (deg), distance (m). */
export interface FoveationPlacement {
  centre: Vec3;
  radius: number;
  eccentricityDeg: number;
  azimuthDeg: number;
  distance: number;
}

/** The next draw of the placement distribution (module header, step 2), before the redraw rule. */
export function drawFoveationPlacement(random: () => number, eye: CyclopeanEye): FoveationPlacement {
  const cosMin = Math.cos(FOVEATION_ECCENTRICITY_DEG * DEG);
  const cosE = cosMin + (1 - cosMin) * random();
  const azimuth = 2 * Math.PI * random();
  const distance = lerp(FOVEATION_DISTANCE_M, random());
  const radius = lerp(FOVEATION_RADIUS_M, random());
  const sinE = Math.sqrt(Math.max(0, 1 - cosE * cosE));
  const direction = add(add(scale(eye.left, sinE * Math.cos(azimuth)), scale(eye.up, sinE * Math.sin(azimuth))), scale(eye.gaze, cosE));
  return {
    centre: add(eye.origin, scale(direction, distance)),
    radius,
    eccentricityDeg: Math.acos(Math.min(1, cosE)) / DEG,
    azimuthDeg: azimuth / DEG,
    distance,
  };
}

/** One placement's outcome. */
export interface FoveationRecord {
  index: number;
  placement: FoveationPlacement;
  /** Draws rejected by the placement rule before this one. */
  redraws: number;
  /** Worse eye's miss (deg) after saccade 1 and 2. */
  missDeg: [number, number];
  /** Per eye, after each saccade (deg). */
  missByEye: Record<EyeName, [number, number]>;
  /** Both eyes within FOVEATION_WITHIN_DEG after saccade 1 or 2. */
  foveated: boolean;
  /** 1 or 2 (the saccade that first had both eyes within), or null. */
  saccades: number | null;
  /** Saccades whose eyes had not reached their targets in SACCADE_CAP_S. */
  capped: number;
}

export interface FoveationResult extends RunFigures {
  scenario: 'foveation';
  controller: EvalController;
  seed: number;
  trials: number;
  foveated: number;
  rate: number;
  rate_after_1_saccade: number;
  miss_deg_after_saccade_1: Quantiles;
  miss_deg_after_saccade_2: Quantiles;
  pass: boolean;
  thresholds: { eccentricity_deg: number; within_deg: number; saccades: number; rate: number };
  placement: { eccentricity_deg: [0, number]; distance_m: typeof FOVEATION_DISTANCE_M; radius_m: typeof FOVEATION_RADIUS_M };
  redraws: number;
  capped_saccades: number;
}

/** Run the foveation scenario (module header). Networks are needed for 'dnn'. */
export async function runFoveationEval(
  newSimulation: () => Promise<Simulation>,
  networks: NetworkSet | null,
  options: ScenarioOptions,
  hooks: ScenarioHooks<FoveationRecord> = {},
): Promise<FoveationResult> {
  const { shots, seed, controller } = options;
  if (controller === 'dnn' && networks === null) throw new Error("Controller 'dnn' is not available: the controller networks are not loaded");
  const clock = startClock(hooks);
  const random = seededRandom(seed);
  const records: FoveationRecord[] = [];
  for (let index = 0; index < shots; index++) {
    const sim = await newSimulation();
    try {
      const record = await foveationTrial(sim, networks, controller, index, random);
      clock.simulated += sim.time;
      clock.warnings += sim.warnings;
      records.push(record);
      hooks.onTrial?.(record, index + 1, shots);
    } finally {
      sim.free();
    }
  }
  const foveated = records.filter((r) => r.foveated).length;
  const rate = ratio(foveated, records.length);
  return {
    scenario: 'foveation',
    controller,
    seed,
    trials: records.length,
    foveated,
    rate,
    rate_after_1_saccade: ratio(records.filter((r) => r.saccades === 1).length, records.length),
    miss_deg_after_saccade_1: quantiles(records.map((r) => r.missDeg[0])),
    miss_deg_after_saccade_2: quantiles(records.map((r) => r.missDeg[1])),
    pass: rate >= FOVEATION_RATE,
    thresholds: { eccentricity_deg: FOVEATION_ECCENTRICITY_DEG, within_deg: FOVEATION_WITHIN_DEG, saccades: FOVEATION_SACCADES, rate: FOVEATION_RATE },
    placement: { eccentricity_deg: [0, FOVEATION_ECCENTRICITY_DEG], distance_m: FOVEATION_DISTANCE_M, radius_m: FOVEATION_RADIUS_M },
    redraws: records.reduce((s, r) => s + r.redraws, 0),
    capped_saccades: records.reduce((s, r) => s + r.capped, 0),
    ...clock.figures(),
  };
}

async function foveationTrial(sim: Simulation, networks: NetworkSet | null, controller: EvalController, index: number, random: () => number): Promise<FoveationRecord> {
  restInHoldingPose(sim); // the sim's controller is 'none': the holding pattern holds the body
  for (const eye of EYE_NAMES) sim.setEyeAngles(eye, 0, 0);
  const eye = cyclopeanEye(sim);
  let placement = drawFoveationPlacement(random, eye);
  let redraws = 0;
  while (!ballInPlainView(sim, placement.centre, placement.radius)) {
    if (++redraws > MAX_REDRAWS) throw new Error(`foveation: no placement in plain view in ${MAX_REDRAWS} draws`);
    placement = drawFoveationPlacement(random, eye);
  }
  const { centre, radius } = placement;
  const holdBall = () => sim.setBall(centre, [0, 0, 0], radius);
  holdBall();
  const missByEye = { left: [0, 0], right: [0, 0] } as Record<EyeName, [number, number]>;
  let capped = 0;
  for (let saccade = 0; saccade < FOVEATION_SACCADES; saccade++) {
    const delta = {} as Record<EyeName, [number, number]>;
    for (const e of EYE_NAMES) delta[e] = await foveationAnswer(sim, networks, controller, e, centre);
    const target = {} as Record<EyeName, [number, number]>;
    for (const e of EYE_NAMES) {
      const [theta, phi] = sim.eyeAngles(e);
      target[e] = [clampEye(theta + delta[e][0]), clampEye(phi + delta[e][1])];
      sim.setEyeTarget(e, target[e][0], target[e][1]);
    }
    const arrived = () =>
      EYE_NAMES.every((e) => {
        const [theta, phi] = sim.eyeAngles(e);
        return Math.abs(theta - target[e][0]) <= SACCADE_ARRIVED_RAD && Math.abs(phi - target[e][1]) <= SACCADE_ARRIVED_RAD;
      });
    const cap = Math.round(SACCADE_CAP_S / sim.dt);
    let steps = 0;
    while (!arrived() && steps < cap) {
      holdBall();
      sim.step(1);
      steps++;
    }
    if (!arrived()) capped++;
    holdBall();
    sim.takeBallEvents();
    for (const e of EYE_NAMES) missByEye[e][saccade] = gazeMissDeg(sim, e, centre);
  }
  const missDeg: [number, number] = [0, 1].map((s) => Math.max(missByEye.left[s], missByEye.right[s])) as [number, number];
  const first = missDeg.findIndex((m) => m <= FOVEATION_WITHIN_DEG);
  return { index, placement, redraws, missDeg, missByEye, foveated: first >= 0, saccades: first >= 0 ? first + 1 : null, capped };
}

/** The controller's (Δθ, Δφ) for an eye on its current view (rad). */
async function foveationAnswer(sim: Simulation, networks: NetworkSet | null, controller: EvalController, eye: EyeName, ball: Vec3): Promise<[number, number]> {
  if (controller === 'none') return [0, 0];
  if (controller === 'oracle') {
    const [theta, phi] = sim.eyeAngles(eye);
    const [t, p] = sim.foveatingAngles(eye, ball);
    return [t - theta, p - phi];
  }
  const out = await (networks as NetworkSet).run(`foveation_${eye}`, sim.onv(eye));
  return [out[0], out[1]];
}

/** One line of progress for a placement. */
export function describeFoveationTrial(r: FoveationRecord, done: number, total: number): string {
  const p = r.placement;
  const outcome = r.foveated ? `foveated after ${r.saccades} saccade${r.saccades === 1 ? '' : 's'}` : 'not foveated';
  return (
    `placement ${done}/${total}: ball r ${p.radius.toFixed(3)} m at ${p.distance.toFixed(2)} m, ${p.eccentricityDeg.toFixed(1)}° from the gaze (azimuth ${p.azimuthDeg.toFixed(0)}°)` +
    `${r.redraws > 0 ? ` after ${r.redraws} redraw${r.redraws === 1 ? '' : 's'}` : ''} → miss ${r.missDeg[0].toFixed(2)}° then ${r.missDeg[1].toFixed(2)}° ` +
    `(left ${r.missByEye.left.map((m) => m.toFixed(2)).join(', ')}; right ${r.missByEye.right.map((m) => m.toFixed(2)).join(', ')}); ${outcome}` +
    `${r.capped > 0 ? `; ${r.capped} saccade(s) capped at ${SACCADE_CAP_S} s` : ''}`
  );
}

// ---- Neck ----

/** The seeded part of a neck trial: the phases of the Lissajous path (rad). */
export interface NeckPath {
  phaseTheta: number;
  phasePhi: number;
}

export function drawNeckPath(random: () => number): NeckPath {
  return { phaseTheta: 2 * Math.PI * random(), phasePhi: 2 * Math.PI * random() };
}

/** The head angles (rad) of the path at t (s) and their rates (rad/s). */
export function neckPathAngles(path: NeckPath, t: number): { theta: number; phi: number; thetaRate: number; phiRate: number } {
  const [at, ap] = NECK_PATH.amplitude_deg.map((a) => a * DEG);
  const [wt, wp] = NECK_PATH.period_s.map((T) => (2 * Math.PI) / T);
  return {
    theta: at * Math.sin(wt * t + path.phaseTheta),
    phi: ap * Math.sin(wp * t + path.phasePhi),
    thetaRate: at * wt * Math.cos(wt * t + path.phaseTheta),
    phiRate: ap * wp * Math.cos(wp * t + path.phasePhi),
  };
}

/** The ball on the path at t (s) around `centre` (m): position (m) and velocity (m/s). */
export function neckBallAt(path: NeckPath, centre: readonly number[], t: number): { pos: Vec3; vel: Vec3 } {
  const { theta, phi, thetaRate, phiRate } = neckPathAngles(path, t);
  const d = NECK_PATH.distance_m;
  const [st, ct, sp, cp] = [Math.sin(theta), Math.cos(theta), Math.sin(phi), Math.cos(phi)];
  const pos: Vec3 = [centre[0] + d * cp * st, centre[1] + d * sp, centre[2] + d * cp * ct];
  const vel: Vec3 = [d * (cp * ct * thetaRate - sp * st * phiRate), d * cp * phiRate, d * (-cp * st * thetaRate - sp * ct * phiRate)];
  return { pos, vel };
}

/** Unit direction of head angles (θ, φ) (rad): (cos φ sin θ, sin φ, cos φ cos θ), the Rust convention. */
export function headDirection(theta: number, phi: number): Vec3 {
  return [Math.cos(phi) * Math.sin(theta), Math.sin(phi), Math.cos(phi) * Math.cos(theta)];
}

/** The eye midpoint now (m, world): the mean of the eye centres. */
export function eyeMidpoint(sim: Simulation): Vec3 {
  const e = sim.eyes();
  return [(e[0] + e[4]) / 2, (e[1] + e[5]) / 2, (e[2] + e[6]) / 2];
}

/** Angle (deg) between the skull's forward axis and the direction from the eye midpoint to p. */
export function headErrorDeg(sim: Simulation, p: readonly number[]): number {
  const r = sim.skullRotation();
  return angleBetween([r[2], r[5], r[8]], sub(p, eyeMidpoint(sim))) / DEG;
}

/** One neck trial's outcome. */
export interface NeckRecord {
  index: number;
  path: NeckPath;
  /** Trial length (s). */
  durationS: number;
  /** RMS of the head error over the scored window (deg). */
  rmsDeg: number;
  /** Largest head error over the scored window (deg). */
  maxDeg: number;
  /** Share of control ticks (whole trial) at which a limb was reaching. */
  reachingShare: number;
}

export interface NeckResult extends RunFigures {
  scenario: 'neck';
  controller: EvalController;
  seed: number;
  trials: number;
  rms_deg: number[];
  rms_deg_mean: number;
  rms_deg_max: number;
  max_error_deg: number;
  pass: boolean;
  thresholds: { rms_deg: number };
  path: typeof NECK_PATH & { duration_s: number; scored_from_s: number };
  reaching_share: number;
}

/** Run the neck scenario (module header). */
export async function runNeckEval(
  newSimulation: () => Promise<Simulation>,
  networks: NetworkSet | null,
  options: ScenarioOptions,
  hooks: ScenarioHooks<NeckRecord> = {},
): Promise<NeckResult> {
  const { shots, seed, controller } = options;
  const duration = options.neckDurationS ?? NECK_DURATION_S;
  if (!(duration > NECK_SCORED_FROM_S)) throw new RangeError(`neckDurationS must be > ${NECK_SCORED_FROM_S} s (the scored window starts there), got ${String(duration)}`);
  const clock = startClock(hooks);
  const random = seededRandom(seed);
  const records: NeckRecord[] = [];
  for (let index = 0; index < shots; index++) {
    const sim = await newSimulation();
    try {
      const cycle = new SensorimotorCycle(sim, networks, options.cycle?.(sim));
      const record = await neckTrial(sim, cycle, controller, index, drawNeckPath(random), duration);
      clock.simulated += sim.time;
      clock.warnings += sim.warnings;
      records.push(record);
      hooks.onTrial?.(record, index + 1, shots);
    } finally {
      sim.free();
    }
  }
  const rms = records.map((r) => r.rmsDeg);
  const rmsMean = mean(rms);
  return {
    scenario: 'neck',
    controller,
    seed,
    trials: records.length,
    rms_deg: rms,
    rms_deg_mean: rmsMean,
    rms_deg_max: Math.max(...rms),
    max_error_deg: Math.max(...records.map((r) => r.maxDeg)),
    pass: rmsMean <= NECK_RMS_DEG,
    thresholds: { rms_deg: NECK_RMS_DEG },
    path: { ...NECK_PATH, duration_s: duration, scored_from_s: NECK_SCORED_FROM_S },
    reaching_share: mean(records.map((r) => r.reachingShare)),
    ...clock.figures(),
  };
}

async function neckTrial(sim: Simulation, cycle: SensorimotorCycle, controller: EvalController, index: number, path: NeckPath, duration: number): Promise<NeckRecord> {
  restInHoldingPose(sim);
  const centre = eyeMidpoint(sim); // the head level and straight ahead here
  await settle(sim, cycle, controller);
  const steps = Math.round(duration / sim.dt);
  const scoredFrom = Math.round(NECK_SCORED_FROM_S / sim.dt);
  let sumSquares = 0;
  let scored = 0;
  let maxDeg = 0;
  let ticks = 0;
  let reaching = 0;
  for (let k = 0; k < steps; k++) {
    const ball = neckBallAt(path, centre, k * sim.dt);
    sim.setBall(ball.pos, ball.vel, NECK_PATH.radius_m);
    const before = cycle.last;
    await cycle.advance(1);
    if (cycle.last !== before) {
      ticks++;
      if (cycle.reachingLimb !== null) reaching++;
    }
    sim.takeBallEvents();
    if (k + 1 >= scoredFrom) {
      // The error after the step, against where the ball was during it (the step's end time
      // is (k + 1)·dt: compare the head with the ball at the same time).
      const error = headErrorDeg(sim, neckBallAt(path, centre, (k + 1) * sim.dt).pos);
      sumSquares += error * error;
      scored++;
      maxDeg = Math.max(maxDeg, error);
    }
  }
  return { index, path, durationS: duration, rmsDeg: Math.sqrt(sumSquares / Math.max(1, scored)), maxDeg, reachingShare: ratio(reaching, ticks) };
}

export function describeNeckTrial(r: NeckRecord, done: number, total: number): string {
  return (
    `trial ${done}/${total}: phases ${(r.path.phaseTheta / DEG).toFixed(0)}°, ${(r.path.phasePhi / DEG).toFixed(0)}° → head error RMS ${r.rmsDeg.toFixed(2)}°, ` +
    `max ${r.maxDeg.toFixed(2)}° over ${NECK_SCORED_FROM_S}…${r.durationS} s; a limb reaching at ${(100 * r.reachingShare).toFixed(0)} % of the ticks`
  );
}

// ---- Reach ----

/** The next reach target: a ball centre uniform over REACH_BOX (m). */
export function drawReachPoint(random: () => number): Vec3 {
  return [lerp(REACH_BOX.x, random()), lerp(REACH_BOX.y, random()), lerp(REACH_BOX.z, random())];
}

/** One reach trial's outcome. */
export interface ReachRecord {
  index: number;
  ball: Vec3;
  /** The reaching hand's palm within REACH_WITHIN_M of the ball's surface at some step. */
  reached: boolean;
  /** Seconds from the ball appearing to that step, or null. */
  timeToReach: number | null;
  /** The hand that reached, or null. */
  hand: Limb | null;
  /** The hand whose palm came closest to the ball (reaching or not). */
  closestHand: Limb;
  /** Least palm → ball-surface distance over the trial (m; < 0: inside the held ball), that hand. */
  closestSurface: number;
  /** Least palm → ball-centre distance (m), that hand. */
  closestCentre: number;
  /** Least gap between either hand's capsule and the ball (m; ≤ 0 touching). */
  closestHandGap: number;
  /** The limb reaching at most control ticks (null: no limb reached at any tick). */
  chosen: Limb | null;
  /** Not reached, but a hand that was not reaching came within REACH_WITHIN_M. */
  byOtherHand: boolean;
}

export interface ReachResult extends RunFigures {
  scenario: 'reach';
  controller: EvalController;
  seed: number;
  trials: number;
  reached: number;
  rate: number;
  time_to_reach_s_median: number | null;
  closest_surface_m_median: number;
  closest_centre_m_median: number;
  closest_hand_gap_m_median: number;
  /** The limb the cycle chose per trial (the one reaching at most ticks). */
  by_limb: Record<Limb | 'none', number>;
  /** Trials not reached in which a hand that was not reaching came within REACH_WITHIN_M. */
  within_by_other_hand: number;
  pass: boolean;
  thresholds: { within_m: number; time_s: number; rate: number };
  ball_box_m: typeof REACH_BOX;
  ball_radius_m: number;
}

/** Run the reach scenario (module header). */
export async function runReachEval(
  newSimulation: () => Promise<Simulation>,
  networks: NetworkSet | null,
  options: ScenarioOptions,
  hooks: ScenarioHooks<ReachRecord> = {},
): Promise<ReachResult> {
  const { shots, seed, controller } = options;
  const clock = startClock(hooks);
  const random = seededRandom(seed);
  const records: ReachRecord[] = [];
  for (let index = 0; index < shots; index++) {
    const sim = await newSimulation();
    try {
      const cycle = new SensorimotorCycle(sim, networks, options.cycle?.(sim));
      const record = await reachTrial(sim, cycle, controller, index, drawReachPoint(random));
      clock.simulated += sim.time;
      clock.warnings += sim.warnings;
      records.push(record);
      hooks.onTrial?.(record, index + 1, shots);
    } finally {
      sim.free();
    }
  }
  const reached = records.filter((r) => r.reached);
  const rate = ratio(reached.length, records.length);
  const byLimb = Object.fromEntries([...LIMBS, 'none'].map((l) => [l, 0])) as Record<Limb | 'none', number>;
  for (const r of records) byLimb[r.chosen ?? 'none']++;
  return {
    scenario: 'reach',
    controller,
    seed,
    trials: records.length,
    reached: reached.length,
    rate,
    time_to_reach_s_median: reached.length > 0 ? median(reached.map((r) => r.timeToReach as number)) : null,
    closest_surface_m_median: median(records.map((r) => r.closestSurface)),
    closest_centre_m_median: median(records.map((r) => r.closestCentre)),
    closest_hand_gap_m_median: median(records.map((r) => r.closestHandGap)),
    by_limb: byLimb,
    within_by_other_hand: records.filter((r) => r.byOtherHand).length,
    pass: rate >= REACH_RATE,
    thresholds: { within_m: REACH_WITHIN_M, time_s: REACH_TIME_S, rate: REACH_RATE },
    ball_box_m: REACH_BOX,
    ball_radius_m: REACH_RADIUS_M,
    ...clock.figures(),
  };
}

const ARMS = ['left_arm', 'right_arm'] as const satisfies readonly Limb[];
const HAND_BODY: Record<(typeof ARMS)[number], string> = { left_arm: 'left_hand', right_arm: 'right_hand' };

async function reachTrial(sim: Simulation, cycle: SensorimotorCycle, controller: EvalController, index: number, ball: Vec3): Promise<ReachRecord> {
  restInHoldingPose(sim);
  await settle(sim, cycle, controller);
  const names = sim.bodyNames();
  const handBodies = ARMS.map((arm) => {
    const i = names.indexOf(HAND_BODY[arm]);
    if (i < 0) throw new Error(`reach: the body has no '${HAND_BODY[arm]}'`);
    return i;
  });
  const r = REACH_RADIUS_M;
  const steps = Math.round(REACH_TIME_S / sim.dt);
  const surface = [Infinity, Infinity];
  let gap = Infinity;
  let timeToReach: number | null = null;
  let hand: Limb | null = null;
  let byOther = false;
  const ticksBy = new Map<Limb, number>();
  for (let k = 0; k < steps; k++) {
    sim.setBall(ball, [0, 0, 0], r);
    const before = cycle.last;
    await cycle.advance(1);
    const reaching = cycle.reachingLimb;
    if (cycle.last !== before && reaching !== null) ticksBy.set(reaching, (ticksBy.get(reaching) ?? 0) + 1);
    sim.takeBallEvents();
    const poses = sim.bodyPoses();
    const shapes = sim.bodyShapes();
    for (const [h, arm] of ARMS.entries()) {
      const d = distance(sim.endEffector(arm), ball) - r;
      surface[h] = Math.min(surface[h], d);
      const capsule = bodyCapsule(poses, shapes, handBodies[h]);
      gap = Math.min(gap, segmentDistance(ball, ball, capsule.a, capsule.b) - capsule.radius - r);
      if (d > REACH_WITHIN_M || timeToReach !== null) continue;
      if (arm === reaching) {
        timeToReach = (k + 1) * sim.dt;
        hand = arm;
      } else byOther = true;
    }
  }
  const h = surface[0] <= surface[1] ? 0 : 1;
  let chosen: Limb | null = null;
  for (const [limb, n] of ticksBy) if (chosen === null || n > (ticksBy.get(chosen) ?? 0)) chosen = limb;
  return {
    index,
    ball,
    reached: timeToReach !== null,
    timeToReach,
    hand,
    closestHand: ARMS[h],
    closestSurface: surface[h],
    closestCentre: surface[h] + r,
    closestHandGap: gap,
    chosen,
    byOtherHand: timeToReach === null && byOther,
  };
}

export function describeReachTrial(r: ReachRecord, done: number, total: number): string {
  const at = r.ball.map((v) => v.toFixed(2)).join(', ');
  const outcome =
    r.timeToReach !== null && r.hand !== null
      ? `reached by the ${r.hand.replace('_arm', ' hand')} at ${r.timeToReach.toFixed(3)} s`
      : `not reached${r.byOtherHand ? ' (a hand that was not reaching came within it)' : ''}`;
  return (
    `trial ${done}/${total}: ball at (${at}) m → ${outcome}; closest palm ${(100 * r.closestSurface).toFixed(1)} cm from the surface ` +
    `(${r.closestHand}, ${(100 * r.closestCentre).toFixed(1)} cm from the centre), hand–ball gap ${(100 * r.closestHandGap).toFixed(1)} cm; cycle chose ${r.chosen ?? 'no limb'}`
  );
}

// ---- Dispatch (scripts/eval.mjs) ----

export type ScenarioResult = EvalResult | FoveationResult | NeckResult | ReachResult;

/** Run `scenario` under `options` and return its figures; `onProgress` gets one line per shot or trial. */
export async function runEvalScenario(
  scenario: EvalScenario,
  newSimulation: () => Promise<Simulation>,
  networks: NetworkSet | null,
  options: ScenarioOptions,
  onProgress: (line: string) => void = () => {},
): Promise<ScenarioResult> {
  switch (scenario) {
    case 'cannon':
      return runCannonEval(newSimulation, networks, options, { onShot: (s, done, total) => onProgress(describeShot(s, done, total)) });
    case 'foveation':
      return runFoveationEval(newSimulation, networks, options, { onTrial: (r, done, total) => onProgress(describeFoveationTrial(r, done, total)) });
    case 'neck':
      return runNeckEval(newSimulation, networks, options, { onTrial: (r, done, total) => onProgress(describeNeckTrial(r, done, total)) });
    case 'reach':
      return runReachEval(newSimulation, networks, options, { onTrial: (r, done, total) => onProgress(describeReachTrial(r, done, total)) });
  }
}

// ---- All four (scripts/eval.mjs --scenario all) ----

export interface AllOptions extends Omit<ScenarioOptions, 'shots'> {
  /** One trial count for every scenario, or null: each scenario's ALL_SHOTS. */
  shots: number | null;
}

export interface AllResult {
  scenario: 'all';
  controller: EvalController;
  seed: number;
  /** Trials run per scenario. */
  trials: Record<EvalScenario, number>;
  /** Each scenario against its target. */
  pass: Record<EvalScenario, boolean>;
  targets: {
    cannon: typeof CANNON_TARGET;
    foveation: FoveationResult['thresholds'];
    neck: NeckResult['thresholds'];
    reach: ReachResult['thresholds'];
  };
  /** The cannon run's control_tick, with its realtime_factor_cpu (null figures under 'none'). */
  compute_per_control_tick: ControlTickCompute & { measured_in: 'cannon'; realtime_factor_cpu: number };
  scenarios: { cannon: EvalResult; foveation: FoveationResult; neck: NeckResult; reach: ReachResult };
  /** Wall and CPU seconds of the four runs together. */
  wall_s: number;
  cpu_s: number;
}

/** Trials per scenario under 'all': `shots` for every one, or null: ALL_SHOTS. */
export function allTrials(shots: number | null): Record<EvalScenario, number> {
  return Object.fromEntries(EVAL_SCENARIOS.map((s) => [s, shots ?? ALL_SHOTS[s]])) as Record<EvalScenario, number>;
}

/** Run the four scenarios in turn (module header, all); `onProgress` gets each scenario's lines, prefixed by its name. */
export async function runAllEval(
  newSimulation: () => Promise<Simulation>,
  networks: NetworkSet | null,
  options: AllOptions,
  onProgress: (line: string) => void = () => {},
): Promise<AllResult> {
  const trials = allTrials(options.shots);
  const results: Partial<Record<EvalScenario, ScenarioResult>> = {};
  let [wall, cpu] = [0, 0];
  for (const scenario of EVAL_SCENARIOS) {
    onProgress(`${scenario}: ${trials[scenario]} trials, seed ${options.seed}, controller ${options.controller}`);
    const result = await runEvalScenario(scenario, newSimulation, networks, { ...options, shots: trials[scenario] }, (line) => onProgress(`${scenario}: ${line}`));
    wall += result.wall_s;
    cpu += result.cpu_s;
    results[scenario] = result;
  }
  const scenarios = results as AllResult['scenarios'];
  const { cannon, foveation, neck, reach } = scenarios;
  return {
    scenario: 'all',
    controller: options.controller,
    seed: options.seed,
    trials,
    pass: { cannon: cannon.rate >= CANNON_TARGET.rate, foveation: foveation.pass, neck: neck.pass, reach: reach.pass },
    targets: {
      cannon: CANNON_TARGET,
      foveation: { eccentricity_deg: FOVEATION_ECCENTRICITY_DEG, within_deg: FOVEATION_WITHIN_DEG, saccades: FOVEATION_SACCADES, rate: FOVEATION_RATE },
      neck: { rms_deg: NECK_RMS_DEG },
      reach: { within_m: REACH_WITHIN_M, time_s: REACH_TIME_S, rate: REACH_RATE },
    },
    compute_per_control_tick: { ...cannon.control_tick, measured_in: 'cannon', realtime_factor_cpu: cannon.realtime_factor_cpu },
    scenarios,
    wall_s: wall,
    cpu_s: cpu,
  };
}

// ---- Shared pieces ----

/** SETTLE_S of control in `controller`'s mode with no ball, as before a cannon shot. */
async function settle(sim: Simulation, cycle: SensorimotorCycle, controller: EvalController): Promise<void> {
  sim.setBall([0, 1.1, 2], [0, 0, 0], 0);
  cycle.setMode(controller as CycleMode);
  await cycle.advance(Math.max(1, Math.round(SETTLE_S / sim.dt)));
  sim.takeBallEvents();
}

function startClock(hooks: Pick<ScenarioHooks<never>, 'now' | 'cpuSeconds'>) {
  const now = hooks.now ?? (() => performance.now());
  const cpuSeconds = hooks.cpuSeconds ?? processCpuSeconds;
  const start = now();
  const cpuStart = cpuSeconds();
  const clock = {
    simulated: 0,
    warnings: 0,
    figures: (): RunFigures => ({ simulated_s: clock.simulated, wall_s: (now() - start) / 1000, cpu_s: cpuSeconds() - cpuStart, sim_warnings: clock.warnings }),
  };
  return clock;
}

/** Median, mean and 95th percentile (linear between order statistics); NaN for none. */
export interface Quantiles {
  median: number;
  mean: number;
  p95: number;
}

export function quantiles(values: readonly number[]): Quantiles {
  return { median: median(values), mean: mean(values), p95: quantile(values, 0.95) };
}

/** The q-quantile (0 ≤ q ≤ 1), linear between order statistics (NaN for no values). */
export function quantile(values: readonly number[], q: number): number {
  if (values.length === 0) return Number.NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const at = q * (sorted.length - 1);
  const lo = Math.floor(at);
  const hi = Math.min(sorted.length - 1, lo + 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - lo);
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

function clampEye(x: number): number {
  return Math.min(MAX_EYE_ANGLE, Math.max(-MAX_EYE_ANGLE, x));
}

function clamp01(x: number): number {
  return Math.min(1, Math.max(0, x));
}

function lerp(range: readonly [number, number], u: number): number {
  return range[0] + (range[1] - range[0]) * u;
}

function ratio(n: number, of: number): number {
  return of > 0 ? n / of : 0;
}

/** Rotate v by the unit quaternion (x, y, z, w) at q[o…o+3]. */
function rotate(q: ArrayLike<number>, o: number, v: Vec3): Vec3 {
  const u: Vec3 = [q[o], q[o + 1], q[o + 2]];
  const w = q[o + 3];
  const t = scale(cross(u, v), 2);
  return add(add(v, scale(t, w)), cross(u, t));
}

function angleBetween(a: readonly number[], b: readonly number[]): number {
  const cos = dot(a, b) / (Math.hypot(a[0], a[1], a[2]) * Math.hypot(b[0], b[1], b[2]));
  return Math.acos(Math.min(1, Math.max(-1, cos)));
}

function add(a: readonly number[], b: readonly number[]): Vec3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

function sub(a: readonly number[], b: readonly number[]): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

function scale(a: readonly number[], k: number): Vec3 {
  return [a[0] * k, a[1] * k, a[2] * k];
}

function dot(a: readonly number[], b: readonly number[]): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

function cross(a: readonly number[], b: readonly number[]): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

function normalise(a: readonly number[]): Vec3 {
  return scale(a, 1 / Math.hypot(a[0], a[1], a[2]));
}
