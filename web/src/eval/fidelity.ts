/**
 * The fidelity scenario of `npm run eval -- --scenario fidelity` (docs/fidelity.md): does the
 * human move like a person? Under one controller (dnn | oracle), with the simulator's eye
 * motion and the cycle's visual latency as the command line sets them, it measures against
 * published human figures (FIDELITY_HUMAN, each with its source):
 *
 * **Saccades** — trials of a target step: `restInHoldingPose`, the cycle in control, the ball
 * (radius 0.05 m, held still: re-placed before every step) straight ahead of the eye midpoint at `TARGET_DISTANCE_M` for
 * `FIXATE_S` (and a seeded part of a control period more, so the step falls anywhere between
 * two control ticks, as a target appears at any time) so both eyes fixate it, then the ball
 * jumps to `amplitude` degrees away from where the head points (in a seeded direction) at the
 * same distance, and every physics step for
 * `STEP_RECORD_S` records each eye's angles in the head (θ, φ) and the head's (yaw, pitch).
 * Per trial and eye: a saccade is a run of steps whose angular speed is over
 * `SACCADE_SPEED_DEG_S`, and the primary saccade the first one after the jump that covers at
 * least `PRIMARY_SHARE` of the step (a small correction already in flight at the jump is not
 * it); its amplitude (deg, start to end), peak speed (deg/s), duration (ms) and latency (ms
 * from the jump to its onset). The head's lag: its angular speed's first crossing of
 * `HEAD_SPEED_DEG_S` after the jump, minus the eyes' primary-saccade onset.
 * The main sequence is then the peak speeds and durations against amplitude.
 *
 * **Smooth pursuit** — trials of a ball moving at a constant angular speed (deg/s, one trial
 * per speed in `PURSUIT_SPEEDS_DEG_S`) horizontally around the eye midpoint at
 * `TARGET_DISTANCE_M`, from `PURSUIT_START_DEG` on the human's right toward its left,
 * kinematically (re-placed before every step with its path velocity). Gaze yaw in the world
 * (the mean of both eyes' gaze directions) and the target's yaw seen from the eyes where they
 * are then (the eyes move as the head turns) are sampled every step; the gain is the slope of
 * gaze yaw against time over the steady part (`PURSUIT_FROM_S` on) over the target's —
 * saccades included: the eyes have no separate smooth-pursuit system (thesis 4.3.1), so a
 * gain near 1 is reached by catch-up saccades, which the report counts (per second).
 *
 * **Reaches** — the reach scenario's placements (reach.ts `drawReachPoint`, the same seeded
 * stream), a still ball: the reaching arm's end-effector speed every step for
 * `REACH_TIME_S`. The movement runs from the first step whose speed is over
 * `REACH_ONSET_SHARE` of the peak to the last such step; over it: the straight distance D (m),
 * the duration T (s), the peak speed over D / T (minimum jerk: 1.875) and the correlation of
 * the speed profile (resampled to `PROFILE_SAMPLES` points) with the minimum-jerk profile
 * 30τ²(1 − τ)² of the same D and T.
 *
 * Units: SI (m, s) in the code; the JSON says deg, deg/s and ms in its keys.
 */
import { restInHoldingPose } from '../scenes/holding_pose';
import { EYE_NAMES, type Limb, type Simulation } from '../sim/simulation';
import { SensorimotorCycle } from '../cycle/sensorimotor_cycle';
import { add, distance, scale, sub, type Vec3 } from '../math/vec3';
import type { NetworkSet } from '../models/network_set';
import { startClock, type RunFigures } from './clock';
import { DEG, angleBetween, runTrials, settle, type EvalController, type ScenarioHooks, type ScenarioOptions } from './common';
import { eyeMidpoint, headDirection as direction } from './neck';
import { REACH_TIME_S, drawReachPoint } from './reach';
import { seededRandom } from './shots';
import { correlation, lineFit, mean, median } from './stats';

// ---- Scenario parameters ----

/** Saccade trials: the target steps' amplitudes (deg); `--shots` trials of each. */
export const SACCADE_AMPLITUDES_DEG = [2.5, 5, 10, 15, 20, 30, 40] as const;
/** Smooth-pursuit trials: the target's angular speeds (deg/s). */
export const PURSUIT_SPEEDS_DEG_S = [5, 10, 20, 30, 40] as const;
/** The ball's distance from the eye midpoint in the saccade and pursuit trials (m). */
export const TARGET_DISTANCE_M = 1.5;
/** The ball's radius in the saccade and pursuit trials (m): small, as a fixation target. */
export const TARGET_RADIUS_M = 0.05;
/** Fixation before the step (s): both eyes on the first target. */
export const FIXATE_S = 0.4;
/** Recording after the step (s): long enough for the latency, the saccade and the head's turn. */
export const STEP_RECORD_S = 0.6;
/** A saccade: eye-in-head angular speed over this (deg/s), the usual velocity criterion. */
export const SACCADE_SPEED_DEG_S = 30;
/** The primary saccade covers at least this share of the target step. */
export const PRIMARY_SHARE = 0.5;
/** The head's movement onset: its angular speed over this (deg/s). */
export const HEAD_SPEED_DEG_S = 10;
/** Pursuit: the ball starts this far (deg) to the human's right and moves left. */
export const PURSUIT_START_DEG = 25;
/** Pursuit: trial length (s) and the start of its scored, steady part (s). */
export const PURSUIT_S = 1.2;
export const PURSUIT_FROM_S = 0.4;
/** Reach: the movement is where the speed is over this share of its peak. */
export const REACH_ONSET_SHARE = 0.05;
/** Reach: points the speed profile is resampled to for the correlation. */
export const PROFILE_SAMPLES = 50;

/**
 * The human figures each measure is held against (docs/fidelity.md gives the references).
 * Main sequence: duration ≈ 2.2 ms/° · A + 21 ms and peak speed saturating near 500–700°/s
 * (Carpenter 1988; Baloh et al. 1975; Bahill, Clark & Stark 1975); saccade latency 180–200 ms
 * (Carpenter 1988; Becker 1989); the head's lag behind the eyes in a gaze shift 20–40 ms
 * (Bizzi et al. 1971; Zangemeister & Stark 1982); pursuit gain ≈ 0.9 below 30°/s (Lisberger et
 * al. 1987; Meyer, Lasker & Robinson 1985); reaches bell-shaped, peak speed ≈ 1.875 · D / T
 * (Flash & Hogan 1985; Morasso 1981).
 */
export const FIDELITY_HUMAN = {
  saccade_duration_ms: { intercept_ms: 21, slope_ms_per_deg: 2.2, tolerance_ms: 10 },
  saccade_peak_deg_s: { saturation: [500, 700], vmax_deg_s: 700, c_deg: 14, tolerance: 0.25 },
  saccade_latency_ms: [150, 250],
  head_lag_ms: [20, 40],
  pursuit_gain: { below_deg_s: 30, range: [0.8, 1.0] },
  reach_peak_over_mean: { min_jerk: 1.875, range: [1.6, 2.1] },
  reach_profile_correlation_min: 0.95,
} as const;

// ---- Records ----

export interface SaccadeRecord {
  index: number;
  /** The target step (deg) and its direction in the head's frame (deg, 0 = toward the human's left, 90 = up). */
  stepDeg: number;
  directionDeg: number;
  /** Per eye: the first saccade after the step, or null when none was found. */
  eyes: Record<'left' | 'right', { amplitudeDeg: number; peakDegS: number; durationMs: number; latencyMs: number } | null>;
  /** The head's movement onset minus the eyes' (mean of the two) saccade onset (ms), or null. */
  headLagMs: number | null;
  /** The gaze's final error from the target (deg, mean of the eyes) at the end of the recording. */
  finalErrorDeg: number;
}

export interface PursuitRecord {
  speedDegS: number;
  /** Slope of the gaze yaw over the steady part / that of the target's yaw seen from the eyes. */
  gain: number;
  /** RMS of gaze yaw − target yaw over the steady part (deg). */
  rmsErrorDeg: number;
  /** Saccades per second over the steady part (runs of eye speed > SACCADE_SPEED_DEG_S). */
  saccadesPerS: number;
}

export interface ReachProfileRecord {
  index: number;
  limb: Limb | null;
  /** Straight distance (m), duration (s), peak speed (m/s) of the movement; null without one. */
  distanceM: number | null;
  durationS: number | null;
  peakSpeedMS: number | null;
  /** Peak speed / (D / T) (minimum jerk: 1.875). */
  peakOverMean: number | null;
  /** Correlation of the speed profile with the minimum-jerk one of the same D and T. */
  minJerkCorrelation: number | null;
  /** The speed profile, resampled (m/s, PROFILE_SAMPLES points over the movement). */
  profile: number[];
}

export interface FidelityResult extends RunFigures {
  scenario: 'fidelity';
  controller: EvalController;
  seed: number;
  /** The simulator's eye motion and the cycle's visual latency (s) the figures are for. */
  eye_motion: string;
  visual_latency_s: number;
  human: typeof FIDELITY_HUMAN;
  saccades: {
    trials: SaccadeRecord[];
    /** Per step amplitude: medians over the trials' eyes. */
    main_sequence: Array<{ step_deg: number; amplitude_deg: number | null; peak_deg_s: number | null; duration_ms: number | null; latency_ms: number | null; n: number }>;
    /** Least-squares duration = intercept + slope · amplitude over every saccade (ms, ms/°). */
    duration_fit: { intercept_ms: number; slope_ms_per_deg: number } | null;
    latency_ms_median: number | null;
    head_lag_ms_median: number | null;
  };
  pursuit: { trials: PursuitRecord[]; gain_below_30_mean: number | null };
  reaches: { trials: ReachProfileRecord[]; peak_over_mean_median: number | null; min_jerk_correlation_median: number | null };
}

// ---- Geometry ----

/** Yaw of a world direction (rad, + toward +X). */
function yawOf(d: readonly number[]): number {
  return Math.atan2(d[0], d[2]);
}

/** Angular speeds (deg/s) of a sampled (θ, φ) series (rad) at step dt: |Δ| / dt, one per step after the first. */
function angularSpeeds(series: ReadonlyArray<readonly [number, number]>, dt: number): number[] {
  const out: number[] = [];
  for (let k = 1; k < series.length; k++) out.push(Math.hypot(series[k][0] - series[k - 1][0], series[k][1] - series[k - 1][1]) / DEG / dt);
  return out;
}

/** The first run of speeds over `threshold` (indices into `speeds`, inclusive), or null. */
function firstRun(speeds: readonly number[], threshold: number, from = 0): [number, number] | null {
  let start = -1;
  for (let k = from; k < speeds.length; k++) {
    if (speeds[k] > threshold) {
      if (start < 0) start = k;
    } else if (start >= 0) return [start, k - 1];
  }
  return start >= 0 ? [start, speeds.length - 1] : null;
}


// ---- Trials ----

async function saccadeTrial(sim: Simulation, cycle: SensorimotorCycle, controller: EvalController, index: number, stepDeg: number, directionDeg: number, phase: number): Promise<SaccadeRecord> {
  restInHoldingPose(sim);
  await settle(sim, cycle, controller);
  const origin = eyeMidpoint(sim);
  const first = add(origin, scale([0, 0, 1], TARGET_DISTANCE_M));
  await holdBall(sim, cycle, first, Math.round(FIXATE_S / sim.dt) + Math.floor(phase * cycle.periodSteps));
  // The step, about the head's direction: `amplitude` away from where the head points.
  const [h0, h1] = sim.headOrientation();
  const a = stepDeg * DEG;
  const dirDeg = directionDeg * DEG;
  const local = direction(h0 + a * Math.cos(dirDeg), h1 + a * Math.sin(dirDeg));
  const target = add(origin, scale(local, TARGET_DISTANCE_M));
  const steps = Math.round(STEP_RECORD_S / sim.dt);
  const eyes: Record<'left' | 'right', Array<[number, number]>> = { left: [sim.eyeAngles('left')], right: [sim.eyeAngles('right')] };
  const head: Array<[number, number]> = [sim.headOrientation()];
  for (let k = 0; k < steps; k++) {
    sim.setBall(target, [0, 0, 0], TARGET_RADIUS_M);
    await cycle.advance(1);
    sim.takeBallEvents();
    for (const eye of EYE_NAMES) eyes[eye].push(sim.eyeAngles(eye));
    head.push(sim.headOrientation());
  }
  const dt = sim.dt;
  const out = {} as SaccadeRecord['eyes'];
  const onsets: number[] = [];
  for (const eye of EYE_NAMES) {
    const speeds = angularSpeeds(eyes[eye], dt);
    const swept = ([s, e]: [number, number]) => Math.hypot(eyes[eye][e + 1][0] - eyes[eye][s][0], eyes[eye][e + 1][1] - eyes[eye][s][1]) / DEG;
    let run = firstRun(speeds, SACCADE_SPEED_DEG_S);
    while (run !== null && swept(run) < PRIMARY_SHARE * stepDeg) run = firstRun(speeds, SACCADE_SPEED_DEG_S, run[1] + 1);
    if (run === null) {
      out[eye] = null;
      continue;
    }
    const [s, e] = run;
    const from = eyes[eye][s];
    const to = eyes[eye][e + 1];
    // Speed k is over the step that ends at sample k + 1: the onset is the start of step s.
    onsets.push(s * dt);
    out[eye] = {
      amplitudeDeg: Math.hypot(to[0] - from[0], to[1] - from[1]) / DEG,
      peakDegS: Math.max(...speeds.slice(s, e + 1)),
      durationMs: (e - s + 1) * dt * 1e3,
      latencyMs: s * dt * 1e3,
    };
  }
  const headRun = firstRun(angularSpeeds(head, dt), HEAD_SPEED_DEG_S);
  const headLagMs = headRun !== null && onsets.length > 0 ? (headRun[0] * dt - mean(onsets)) * 1e3 : null;
  const finalErrorDeg = mean(EYE_NAMES.map((eye) => angleBetween(sim.gaze(eye), sub(target, sim.pupil(eye))) / DEG));
  return { index, stepDeg, directionDeg, eyes: out, headLagMs, finalErrorDeg };
}

/** `steps` physics steps with the ball held still at `at` (re-placed before every step: it would fall). */
async function holdBall(sim: Simulation, cycle: SensorimotorCycle, at: Vec3, steps: number): Promise<void> {
  for (let k = 0; k < steps; k++) {
    sim.setBall(at, [0, 0, 0], TARGET_RADIUS_M);
    await cycle.advance(1);
  }
  sim.takeBallEvents();
}

async function pursuitTrial(sim: Simulation, cycle: SensorimotorCycle, controller: EvalController, speedDegS: number): Promise<PursuitRecord> {
  restInHoldingPose(sim);
  await settle(sim, cycle, controller);
  const origin = eyeMidpoint(sim);
  const w = speedDegS * DEG;
  const yaw0 = -PURSUIT_START_DEG * DEG;
  const at = (t: number): Vec3 => add(origin, scale(direction(yaw0 + w * t, 0), TARGET_DISTANCE_M));
  const velocity = (t: number): Vec3 => scale([Math.cos(yaw0 + w * t), 0, -Math.sin(yaw0 + w * t)], TARGET_DISTANCE_M * w);
  await holdBall(sim, cycle, at(0), Math.round(FIXATE_S / sim.dt));
  const steps = Math.round(PURSUIT_S / sim.dt);
  const times: number[] = [];
  const gaze: number[] = [];
  const target: number[] = [];
  const eyeSeries: Array<[number, number]> = [];
  for (let k = 0; k < steps; k++) {
    const t = k * sim.dt;
    sim.setBall(at(t), velocity(t), TARGET_RADIUS_M);
    await cycle.advance(1);
    sim.takeBallEvents();
    const tEnd = (k + 1) * sim.dt;
    const g = EYE_NAMES.map((eye) => sim.gaze(eye));
    times.push(tEnd);
    gaze.push(yawOf(add(g[0], g[1])) / DEG);
    target.push(yawOf(sub(at(tEnd), eyeMidpoint(sim))) / DEG);
    eyeSeries.push(sim.eyeAngles('left'));
  }
  const from = times.findIndex((t) => t >= PURSUIT_FROM_S);
  const ts = times.slice(from);
  const { slope } = lineFit(ts, gaze.slice(from));
  const seen = lineFit(ts, target.slice(from)).slope;
  const errors = gaze.slice(from).map((g, i) => g - target[from + i]);
  let saccades = 0;
  const speeds = angularSpeeds(eyeSeries.slice(from), sim.dt);
  for (let k = 0; k < speeds.length; k++) if (speeds[k] > SACCADE_SPEED_DEG_S && (k === 0 || speeds[k - 1] <= SACCADE_SPEED_DEG_S)) saccades++;
  return {
    speedDegS,
    gain: slope / seen,
    rmsErrorDeg: Math.sqrt(mean(errors.map((e) => e * e))),
    saccadesPerS: saccades / (ts[ts.length - 1] - ts[0]),
  };
}

async function reachTrial(sim: Simulation, cycle: SensorimotorCycle, controller: EvalController, index: number, ball: Vec3): Promise<ReachProfileRecord> {
  restInHoldingPose(sim);
  await settle(sim, cycle, controller);
  const steps = Math.round(REACH_TIME_S / sim.dt);
  const ticks = new Map<Limb, number>();
  const path: Record<'left_arm' | 'right_arm', Vec3[]> = { left_arm: [sim.endEffector('left_arm')], right_arm: [sim.endEffector('right_arm')] };
  for (let k = 0; k < steps; k++) {
    sim.setBall(ball, [0, 0, 0], 0.1);
    await cycle.advance(1);
    sim.takeBallEvents();
    const reaching = cycle.reachingLimb;
    if (reaching !== null) ticks.set(reaching, (ticks.get(reaching) ?? 0) + 1);
    for (const arm of ['left_arm', 'right_arm'] as const) path[arm].push(sim.endEffector(arm));
  }
  let limb: Limb | null = null;
  for (const [l, n] of ticks) if (limb === null || n > (ticks.get(limb) ?? 0)) limb = l;
  const none: ReachProfileRecord = { index, limb, distanceM: null, durationS: null, peakSpeedMS: null, peakOverMean: null, minJerkCorrelation: null, profile: [] };
  if (limb !== 'left_arm' && limb !== 'right_arm') return none;
  const p = path[limb];
  const speed = p.slice(1).map((x, k) => distance(x, p[k]) / sim.dt);
  const peak = Math.max(...speed);
  if (!(peak > 0)) return none;
  const over = speed.map((v, k) => (v > REACH_ONSET_SHARE * peak ? k : -1)).filter((k) => k >= 0);
  const [s, e] = [over[0], over[over.length - 1]];
  const durationS = (e - s + 1) * sim.dt;
  const distanceM = distance(p[e + 1], p[s]);
  const profile: number[] = [];
  const minJerk: number[] = [];
  for (let i = 0; i < PROFILE_SAMPLES; i++) {
    const tau = (i + 0.5) / PROFILE_SAMPLES;
    const x = s + tau * (e - s + 1) - 0.5;
    const k = Math.min(e, Math.max(s, Math.floor(x)));
    const k1 = Math.min(e, k + 1);
    const f = Math.min(1, Math.max(0, x - k));
    profile.push(speed[k] * (1 - f) + speed[k1] * f);
    minJerk.push((30 * tau * tau * (1 - tau) * (1 - tau) * distanceM) / durationS);
  }
  return {
    index,
    limb,
    distanceM,
    durationS,
    peakSpeedMS: peak,
    peakOverMean: peak / (distanceM / durationS),
    minJerkCorrelation: correlation(profile, minJerk),
    profile,
  };
}

// ---- The scenario ----

/**
 * Run the fidelity scenario (module header): `options.shots` saccade trials per amplitude, one
 * pursuit trial per speed, `options.shots` reaches; `eyeMotion` is what the caller set on every
 * simulation (reported, not set here), `visualLatencyS` the cycle's (from options.cycle).
 */
export async function runFidelityEval(
  newSimulation: () => Promise<Simulation>,
  networks: NetworkSet | null,
  options: ScenarioOptions,
  hooks: ScenarioHooks<string> = {},
): Promise<FidelityResult> {
  const { shots, seed, controller } = options;
  if (controller === 'none') throw new Error("fidelity: the passive body does not move its eyes: use --controller dnn or oracle");
  const clock = startClock(hooks);
  const random = seededRandom(seed);
  const cycleFor = (sim: Simulation) => new SensorimotorCycle(sim, networks, options.cycle?.(sim));
  let eyeMotion = '';
  let latency = 0;
  const note = (sim: Simulation, cycle: SensorimotorCycle) => {
    eyeMotion = sim.eyeMotion;
    latency = cycle.params.visualLatencyS;
    return cycle;
  };
  const steps = SACCADE_AMPLITUDES_DEG.flatMap((a) => Array.from({ length: shots }, () => ({ a, dir: 360 * random(), phase: random() })));
  const saccades = await runTrials(newSimulation, steps.length, clock, {}, async (sim, i) => {
    const record = await saccadeTrial(sim, note(sim, cycleFor(sim)), controller, i, steps[i].a, steps[i].dir, steps[i].phase);
    hooks.onTrial?.(describeSaccade(record), i + 1, steps.length);
    return record;
  });
  const pursuit = await runTrials(newSimulation, PURSUIT_SPEEDS_DEG_S.length, clock, {}, async (sim, i) => {
    const record = await pursuitTrial(sim, note(sim, cycleFor(sim)), controller, PURSUIT_SPEEDS_DEG_S[i]);
    hooks.onTrial?.(`pursuit ${record.speedDegS}°/s: gain ${record.gain.toFixed(2)}, RMS ${record.rmsErrorDeg.toFixed(2)}°, ${record.saccadesPerS.toFixed(1)} saccades/s`, i + 1, PURSUIT_SPEEDS_DEG_S.length);
    return record;
  });
  const reachRandom = seededRandom(seed);
  const reaches = await runTrials(newSimulation, shots, clock, {}, async (sim, i) => {
    const record = await reachTrial(sim, note(sim, cycleFor(sim)), controller, i, drawReachPoint(reachRandom));
    hooks.onTrial?.(`reach ${i + 1}: ${record.limb ?? 'no limb'}, peak/mean ${record.peakOverMean?.toFixed(2) ?? '—'}, min-jerk r ${record.minJerkCorrelation?.toFixed(3) ?? '—'}`, i + 1, shots);
    return record;
  });
  const all = saccades.flatMap((t) => EYE_NAMES.flatMap((eye) => (t.eyes[eye] === null ? [] : [t.eyes[eye]!])));
  const fit = all.length >= 2 ? lineFit(all.map((s) => s.amplitudeDeg), all.map((s) => s.durationMs)) : null;
  const medianOr = (xs: number[]) => (xs.length > 0 ? median(xs) : null);
  const lags = saccades.flatMap((t) => (t.headLagMs === null ? [] : [t.headLagMs]));
  const slow = pursuit.filter((p) => p.speedDegS < FIDELITY_HUMAN.pursuit_gain.below_deg_s);
  const reached = reaches.filter((r) => r.peakOverMean !== null);
  return {
    scenario: 'fidelity',
    controller,
    seed,
    eye_motion: eyeMotion,
    visual_latency_s: latency,
    human: FIDELITY_HUMAN,
    saccades: {
      trials: saccades,
      main_sequence: SACCADE_AMPLITUDES_DEG.map((a) => {
        const of = saccades.filter((t) => t.stepDeg === a).flatMap((t) => EYE_NAMES.flatMap((eye) => (t.eyes[eye] === null ? [] : [t.eyes[eye]!])));
        return {
          step_deg: a,
          amplitude_deg: medianOr(of.map((s) => s.amplitudeDeg)),
          peak_deg_s: medianOr(of.map((s) => s.peakDegS)),
          duration_ms: medianOr(of.map((s) => s.durationMs)),
          latency_ms: medianOr(of.map((s) => s.latencyMs)),
          n: of.length,
        };
      }),
      duration_fit: fit === null ? null : { intercept_ms: fit.intercept, slope_ms_per_deg: fit.slope },
      latency_ms_median: medianOr(all.map((s) => s.latencyMs)),
      head_lag_ms_median: medianOr(lags),
    },
    pursuit: { trials: pursuit, gain_below_30_mean: slow.length > 0 ? mean(slow.map((p) => p.gain)) : null },
    reaches: {
      trials: reaches,
      peak_over_mean_median: medianOr(reached.map((r) => r.peakOverMean!)),
      min_jerk_correlation_median: medianOr(reached.map((r) => r.minJerkCorrelation!)),
    },
    ...clock.figures(),
  };
}

/** One line of progress for a saccade trial. */
export function describeSaccade(r: SaccadeRecord): string {
  const e = r.eyes.left;
  const eye = e === null ? 'no saccade' : `${e.amplitudeDeg.toFixed(1)}°, peak ${e.peakDegS.toFixed(0)}°/s, ${e.durationMs.toFixed(0)} ms, latency ${e.latencyMs.toFixed(0)} ms`;
  return `step ${r.stepDeg}° at ${r.directionDeg.toFixed(0)}°: left eye ${eye}; head lag ${r.headLagMs === null ? '—' : `${r.headLagMs.toFixed(0)} ms`}; final error ${r.finalErrorDeg.toFixed(2)}°`;
}
