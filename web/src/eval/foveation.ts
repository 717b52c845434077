/**
 * The foveation scenario of `npm run eval` (scenarios.ts header: one controller, a seeded
 * stream, a fresh Simulation per trial; the pieces the scenarios share in common.ts).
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
 *      behind a knee as the network's miss. Nearly all redraws are low directions far away,
 *      below the floor: the placements are the cap's draws above the floor. The redraw
 *      count is reported;
 *   3. up to two saccades. A saccade: for each eye the controller's answer on the current view
 *      — dnn: the foveation net (`foveation_left` / `foveation_right`) on the eye's ONV,
 *      (Δθ, Δφ), where the ball lies on the retina, and the eye's target = where that
 *      points from the eye's angles (`saccadeTarget`, gaze.ts), clamped to ±π/2; oracle: the
 *      exact angles (sim.sensorimotor.retinalAngles), turned alike; none: no movement —
 *      both views taken before either eye moves, as in the cycle; then physics steps, the
 *      ball re-placed at rest before every step (it would fall), until both eyes are within
 *      1e-6 rad of their targets or 0.25 s have passed. After each saccade each eye's miss:
 *      the angle between its gaze and the direction from its pupil to the ball's centre
 *      (`gazeMissDeg`); a trial's miss is the worse eye's. Success: both eyes within 1° after saccade 1 or 2.
 *
 * Units: SI (m, s), angles in the JSON in degrees where the key says so.
 */
import { restInHoldingPose } from '../scenes/holding_pose';
import { EYE_NAMES, simConstants, type EyeName, type Simulation } from '../sim/simulation';
import { saccadeTarget } from '../cycle/gaze';
import { add, cross, dot, normalise, scale, sub, type Vec3 } from '../math/vec3';
import type { NetworkSet } from '../models/network_set';
import { startClock, type RunFigures } from './clock';
import { DEG, ballInPlainView, gazeMissDeg, lerp, runTrials, type EvalController, type ScenarioHooks, type ScenarioOptions } from './common';
import { seededRandom } from './shots';
import { quantiles, ratio, type Quantiles } from './stats';

// ---- Targets (the issues' thresholds) ----

/** Foveation: placements within this of the gaze (deg) … */
export const FOVEATION_ECCENTRICITY_DEG = 60;
/** … foveated to within this (deg, both eyes) … */
export const FOVEATION_WITHIN_DEG = 1;
/** … in at most this many saccades … */
export const FOVEATION_SACCADES = 2;
/** … for at least this share of placements. */
export const FOVEATION_RATE = 0.95;

// ---- Scenario parameters ----

/**
 * Foveation ball distance from the cyclopean pupil (m) and radius (m): the perception training
 * ranges (the sim's BALL_DISTANCE, BALL_RADIUS; the training's near share, 0.25–0.5 m, is
 * within reach, where the reach scenario scores it).
 */
export function foveationBallRanges(): { distance_m: readonly [number, number]; radius_m: readonly [number, number] } {
  const { BALL_DISTANCE, BALL_RADIUS } = simConstants();
  return { distance_m: BALL_DISTANCE, radius_m: BALL_RADIUS };
}
/** Longest saccade (s): 60° at 900°/s takes 67 ms. */
export const SACCADE_CAP_S = 0.25;
/** An eye within this of its target (rad) has arrived. */
export const SACCADE_ARRIVED_RAD = 1e-6;
/** Most redraws of one placement before giving up (a broken geometry, not bad luck). */
const MAX_REDRAWS = 1000;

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
  const r = sim.sensorimotor.skullRotation();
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
  const ranges = foveationBallRanges();
  const distance = lerp(ranges.distance_m, random());
  const radius = lerp(ranges.radius_m, random());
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
  placement: { eccentricity_deg: [0, number]; distance_m: readonly [number, number]; radius_m: readonly [number, number] };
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
  const records = await runTrials(newSimulation, shots, clock, hooks, (sim, index) => foveationTrial(sim, networks, controller, index, random));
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
    placement: { eccentricity_deg: [0, FOVEATION_ECCENTRICITY_DEG], ...foveationBallRanges() },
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
      target[e] = saccadeTarget(...sim.eyeAngles(e), ...delta[e]);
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

/** The controller's answer for an eye on its current view: where the ball lies on its retina (rad, gaze.ts). */
async function foveationAnswer(sim: Simulation, networks: NetworkSet | null, controller: EvalController, eye: EyeName, ball: Vec3): Promise<[number, number]> {
  if (controller === 'none') return [0, 0];
  if (controller === 'oracle') return sim.sensorimotor.retinalAngles(eye, ball);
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
