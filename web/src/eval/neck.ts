/**
 * The neck scenario of `npm run eval` (scenarios.ts header: one controller, a seeded
 * stream, a fresh Simulation per trial; the pieces the scenarios share in common.ts).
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
 * Units: SI (m, s), angles in the JSON in degrees where the key says so.
 */
import { restInHoldingPose } from '../scenes/holding_pose';
import type { Simulation } from '../sim/simulation';
import { SensorimotorCycle } from '../cycle/sensorimotor_cycle';
import { sub, type Vec3 } from '../math/vec3';
import type { NetworkSet } from '../models/network_set';
import { startClock, type RunFigures } from './clock';
import { DEG, angleBetween, runTrials, settle, type EvalController, type ScenarioHooks, type ScenarioOptions } from './common';
import { seededRandom } from './shots';
import { mean, ratio } from './stats';

// ---- Targets (the issues' thresholds) ----

/** Neck: RMS error of the head's direction (deg, mean over trials) at most this. */
export const NECK_RMS_DEG = 3;

// ---- Scenario parameters ----

/** Neck: the ball's path (distance from the eyes, amplitudes, periods), trial length, scoring start. */
export const NECK_PATH = { distance_m: 1.5, amplitude_deg: [25, 12], period_s: [8, 5], radius_m: 0.1 } as const;
export const NECK_DURATION_S = 10;
export const NECK_SCORED_FROM_S = 2;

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
  const r = sim.sensorimotor.skullRotation();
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
  const records = await runTrials(newSimulation, shots, clock, hooks, (sim, index) =>
    neckTrial(sim, new SensorimotorCycle(sim, networks, options.cycle?.(sim)), controller, index, drawNeckPath(random), duration),
  );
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
