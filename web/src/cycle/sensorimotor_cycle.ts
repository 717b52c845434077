/**
 * The sensorimotor cycle (thesis Fig. 4.13; docs/design.md "One control tick",
 * docs/controllers.md for each stage): one control tick of the controller, at a fixed rate in
 * whole physics steps, never wall-clock. No DOM: the page drives it (cycle_stepper.ts) and so
 * does the headless evaluation. Every tunable is a field of CycleParams (params.ts).
 *
 * Modes:
 * - 'dnn': the 15 networks (the sim's controller is 'external'). One tick:
 *     1. both retinas → ONV_L, ONV_R (those of `visualLatencyS` ago, with the eye and body
 *        angles of then, when the cycle has a visual latency: visual_delay.ts);
 *     2. foveation nets → where the ball lies on each retina → each eye's saccade target (gaze.ts);
 *     3. the neck net on the head error — the mean of the eyes' saccade targets, led by the
 *        gaze target's rate and times a loop gain (neck_pursuit.ts);
 *     4. limb-perception nets on [ONV, posture] → end effector → ball per limb, the two eyes
 *        averaged, turned into the world frame, and the limbs agreeing on one ball
 *        (limb_perception.ts);
 *     5. the intercept: the perceived ball's fitted flight (ball_track.ts) moves every limb's
 *        vector on to where the ball will cross the plane z = interceptZ (sim/teacher.ts), or an
 *        early aim before the fit answers; the limb choice (sim/teacher.ts) picks the limb that
 *        reaches, whose error is that vector times a gain, and every other limb's error
 *        takes it back to its rest posture;
 *     6. the limb motor nets on [error, activations, proprioception] → new activations.
 *   The activations go to the muscles with `reflexGain` around the pose at the tick, as the
 *   motor training data were made; the Rust step runs the muscles and the dynamics.
 * - 'oracle': the teacher (sim-wasm/src/control/teacher.rs, through sim/teacher.ts) aims the
 *   eyes exactly at the ball and the head at it, and sends the chosen limb to where the ball
 *   will cross that limb's plane (the ball itself when it is not flying at the human),
 *   re-predicted every tick; the Rust oracle (thesis 3.3) does the rest at the same rate.
 * - 'none': nothing; activations stay as set.
 *
 * Units: SI (m, rad, s); world frame +Y up, the human faces +Z.
 */
import { saccadeTarget } from './gaze';
import { EYE_NAMES, LIMBS, simConstants, type EyeName, type Limb, type Simulation } from '../sim/simulation';
import { BallTrack } from './ball_track';
import { LIMB_PERCEPTION_SOURCES, limbConsensus, limbPerceptionInput, posture, vergencePoint, type LimbPerceptionSource } from './limb_perception';
import { chooseLimb, interceptPoint, teacherTick } from '../sim/teacher';
import { GazeRate } from './neck_pursuit';
import { DelayLine } from './visual_delay';
import { LIMB_CHOICES, cycleParams, type CycleParams } from './params';
import { add, scale, sub, type Vec3 } from '../math/vec3';
import type { NetworkSet } from '../models/network_set';
import { safeString } from '../sim/show_value';

export const CYCLE_MODES = ['dnn', 'oracle', 'none'] as const;
/** Longest visual latency accepted (s): beyond it a cannon ball has landed before it is seen. */
export const MAX_VISUAL_LATENCY_S = 1;
export type CycleMode = (typeof CYCLE_MODES)[number];

/** Foveation and limb-perception network names per eye (docs/design.md, the 15 networks). */
const FOVEATION_NET: Record<EyeName, string> = { left: 'foveation_left', right: 'foveation_right' };
const perceptionNet = (eye: EyeName, limb: Limb): string => `perception_${eye}_eye_${limb}`;
const motorNet = (group: 'neck' | Limb): string => `motor_${group}`;

/**
 * A cycle's options: any CycleParams field (params.ts; the rest keep their defaults), and
 * the two settings that are not tunables.
 */
export interface CycleOptions extends Partial<CycleParams> {
  /** DNN: where the limbs' end effector → ball vectors come from (default 'nets'; the others are diagnostics, see LIMB_PERCEPTION_SOURCES). */
  limbPerception?: LimbPerceptionSource;
  /**
   * What advances the physics (default the sim itself): the page passes its ScenePlayer,
   * so a scene's timeline still runs at its own simulated times.
   */
  stepper?: { step(n: number): void };
}

/** What the retinas saw at one tick, with the angles they saw it with (the visual delay line's entries). */
interface Sight {
  onv: Record<EyeName, Float32Array>;
  eyeAngles: Record<EyeName, [number, number]>;
  q: Float64Array;
  /** Skull → world rotation, row-major. */
  skull: ArrayLike<number>;
  effector: Record<Limb, Vec3>;
}

/** What the last control tick saw and decided (for tests, the runner and the UI). */
export interface TickReport {
  mode: CycleMode;
  /** Simulated time of the tick (s). */
  time: number;
  /** Foveation outputs per eye [Δθ, Δφ] (rad): retinal angles of the ball (gaze.ts), the nets' under the DNN, the exact ones under the oracle. */
  foveation: Record<EyeName, [number, number]>;
  /** Saccade targets set per eye [θ, φ] (rad). */
  eyeTargets: Record<EyeName, [number, number]>;
  /** Perceived end effector → ball per limb, world frame (m) (the true ones under the oracle). */
  limbToBall: Record<Limb, Vec3>;
  /** The end effectors (world, m) the tick read, before the step after it. */
  effector: Record<Limb, Vec3>;
  /** The limb reaching for the ball, or null (all rest). */
  reachingLimb: Limb | null;
  /** The error given to each limb's motor net (m, world), DNN only. */
  limbError: Partial<Record<Limb, Vec3>>;
  /** Raw outputs of every network run this tick, by name (DNN only). */
  outputs: Record<string, Float32Array>;
}

export class SensorimotorCycle {
  private current: CycleMode = 'none';
  /** Physics steps since the mode was chosen (or the last reset): ticks fall on multiples of the period. */
  private steps = 0;
  /** Bumped by reset and setMode, so a tick in flight does not apply to a new state. */
  private epoch = 0;
  private reaching: Limb | null = null;
  /** Each limb's end effector at rest (world, m): fixed for a body, read once per scene. */
  private rest: Record<Limb, Vec3> | null = null;
  /** The gaze target's rate for the neck's pursuit lead. */
  private readonly gazeRate: GazeRate;
  /** What the retinas saw, `visualLatencyS` behind (visual_delay.ts). */
  private readonly sights: DelayLine<Sight>;
  /** The perceived ball's fitted flight for the intercept (null: the intercept is off). */
  private readonly ballTrack: BallTrack | null;
  private readonly groupMuscles: Record<'neck' | Limb, number[]>;
  /** The tunables this cycle runs with (the defaults under the options given). */
  readonly params: Readonly<CycleParams>;
  private readonly limbPerception: LimbPerceptionSource;
  /** The sim's gravity (m/s², −Y): the ball's flight for the intercept. */
  private readonly gravity: number;
  private readonly stepper: { step(n: number): void };
  /** The last tick's report, or null before the first. */
  last: TickReport | null = null;

  constructor(
    private readonly sim: Simulation,
    private networks: NetworkSet | null,
    options: CycleOptions = {},
  ) {
    const { limbPerception, stepper, ...overrides } = options;
    this.params = cycleParams(overrides);
    this.limbPerception = limbPerception ?? 'nets';
    this.gravity = simConstants().GRAVITY;
    if (!(LIMB_PERCEPTION_SOURCES as readonly unknown[]).includes(this.limbPerception)) {
      throw new RangeError(`limbPerception must be one of ${LIMB_PERCEPTION_SOURCES.join(', ')}, got ${safeString(this.limbPerception)}`);
    }
    const { controlRateHz, reflexGain, neckLeadS } = this.params;
    if (!(Number.isFinite(controlRateHz) && controlRateHz > 0)) {
      throw new RangeError(`controlRateHz must be a finite number of Hz > 0, got ${safeString(controlRateHz)}`);
    }
    if (!(Number.isFinite(reflexGain) && reflexGain >= 0)) {
      throw new RangeError(`reflexGain must be a finite number ≥ 0, got ${safeString(reflexGain)}`);
    }
    const latency = this.params.visualLatencyS;
    if (!(Number.isFinite(latency) && latency >= 0 && latency <= MAX_VISUAL_LATENCY_S)) {
      throw new RangeError(`visualLatencyS must be a finite number of seconds in [0, ${MAX_VISUAL_LATENCY_S}], got ${safeString(latency)}`);
    }
    this.sights = new DelayLine(Math.round(latency * controlRateHz));
    if (!(Number.isFinite(neckLeadS) && neckLeadS >= 0)) {
      throw new RangeError(`neckLeadS must be a finite number of seconds ≥ 0, got ${safeString(neckLeadS)}`);
    }
    if (!(LIMB_CHOICES as readonly unknown[]).includes(this.params.limbChoice)) {
      throw new RangeError(`limbChoice must be one of ${LIMB_CHOICES.join(', ')}, got ${safeString(this.params.limbChoice)}`);
    }
    requireGain('neckGain', this.params.neckGain);
    requireGain('interceptUrgency', this.params.interceptUrgency);
    requireGain('reachGain', this.params.reachGain);
    const window = this.params.interceptWindow;
    if (!(window === 0 || (Number.isInteger(window) && window >= 3))) {
      throw new RangeError(`interceptWindow must be 0 (off) or an integer ≥ 3 ticks, got ${safeString(window)}`);
    }
    this.gazeRate = new GazeRate(this.params.neckRateSmoothing, this.params.neckRateCapDegS);
    this.ballTrack = window === 0 ? null : new BallTrack(this.gravity, window, Math.min(window, this.params.interceptMinTicks), this.params.interceptJumpM);
    this.stepper = stepper ?? sim;
    const names = sim.muscleGroupNames();
    const ids = sim.muscleGroupIds();
    const of = (group: string): number[] => {
      const g = names.indexOf(group);
      if (g < 0) throw new Error(`The muscle set has no group '${group}' (it has ${names.join(', ')})`);
      return [...ids.keys()].filter((i) => ids[i] === g);
    };
    this.groupMuscles = { neck: of('neck'), left_arm: of('left_arm'), right_arm: of('right_arm'), left_leg: of('left_leg'), right_leg: of('right_leg') };
  }

  /** The running mode. */
  get mode(): CycleMode {
    return this.current;
  }
  /** Physics steps per control tick: round(1 / (rate · dt)), at least 1. */
  get periodSteps(): number {
    return Math.max(1, Math.round(1 / (this.params.controlRateHz * this.sim.dt)));
  }
  /** Why 'dnn' cannot run (no networks), or null when it can. */
  get dnnUnavailable(): string | null {
    return this.networks === null ? 'the controller networks are not loaded' : null;
  }
  /** The limb reaching for the ball now, or null. */
  get reachingLimb(): Limb | null {
    return this.reaching;
  }

  /** Give (or take away, null) the networks; 'dnn' falls back to 'none' without them. */
  setNetworks(networks: NetworkSet | null): void {
    this.networks = networks;
    if (networks === null && this.current === 'dnn') this.setMode('none');
  }

  /**
   * Choose the mode; the sim's controller follows ('dnn' → 'external', 'oracle' → 'oracle',
   * 'none' → 'none'; not re-set when it is already right, so a scene's holding pattern under
   * 'none' keeps its reflex — except the oracle, whose ticks restart with this mode's).
   * Ticks then fall every periodSteps from here. Throws naming a bad mode or, for 'dnn',
   * why it is not available; the mode is kept then.
   */
  setMode(mode: CycleMode): void {
    if (!(CYCLE_MODES as readonly unknown[]).includes(mode)) {
      const shown = typeof mode === 'string' ? `'${mode}'` : `${safeString(mode)} (${typeof mode})`;
      throw new Error(`Unknown cycle mode ${shown}: expected one of ${CYCLE_MODES.join(', ')}`);
    }
    if (mode === 'dnn' && this.dnnUnavailable !== null) {
      throw new Error(`Controller 'dnn' is not available: ${this.dnnUnavailable}`);
    }
    const simName = mode === 'dnn' ? 'external' : mode;
    if (mode === 'oracle' || this.sim.controller !== simName) this.sim.setController(simName);
    // The oracle's limbs move at the cycle's pace; under the other modes the sim's default
    // stays for anyone driving the Rust oracle directly (a scene's holding pattern).
    const limit = mode === 'oracle' ? this.params.oracleStepLimit : simConstants().ORACLE_STEP_LIMIT;
    for (const limb of LIMBS) this.sim.setOracleStepLimit(limb, limit);
    this.current = mode;
    this.reaching = null;
    this.restartTicks();
  }

  /** Restart the tick count (after a sim reset: ticks fall on the same steps as at the start). */
  restartTicks(): void {
    this.steps = 0;
    this.sim.sensorimotor.teacherReset();
    this.rest = null;
    this.epoch++;
    this.gazeRate.reset();
    this.ballTrack?.reset();
    this.sights.reset();
  }

  /**
   * Advance exactly n physics steps (integer ≥ 1) through the stepper, running a control
   * tick before every step whose index since the mode was chosen is a multiple of the
   * period (as the Rust oracle does). Resolves when done; under 'none' and 'oracle' all the
   * work is synchronous and done before the promise is returned.
   */
  async advance(n: number): Promise<void> {
    if (!Number.isInteger(n) || n < 1) throw new RangeError(`advance: n must be an integer ≥ 1, got ${safeString(n)}`);
    if (this.current === 'none') {
      this.stepper.step(n);
      this.steps += n;
      return;
    }
    let left = n;
    while (left > 0) {
      const period = this.periodSteps;
      if (this.steps % period === 0) {
        const epoch = this.epoch;
        if (this.current === 'dnn') await this.tickDnn();
        else this.tickOracle();
        if (epoch !== this.epoch) return; // reset or a new mode meanwhile: the rest is void
      }
      const chunk = Math.min(left, period - (this.steps % period));
      this.stepper.step(chunk);
      this.steps += chunk;
      left -= chunk;
    }
  }

  /** One control tick now, in the current mode (without stepping). */
  async tick(): Promise<TickReport | null> {
    if (this.current === 'dnn') return this.tickDnn();
    if (this.current === 'oracle') return this.tickOracle();
    return null;
  }

  // ---- DNN ----

  private async tickDnn(): Promise<TickReport> {
    const nets = this.networks;
    if (nets === null) throw new Error(`Controller 'dnn' is not available: ${this.dnnUnavailable}`);
    const sim = this.sim;
    const epoch = this.epoch;
    const time = sim.time;
    const effector = Object.fromEntries(LIMBS.map((limb) => [limb, sim.endEffector(limb)])) as Record<Limb, Vec3>;
    const now: Sight = {
      onv: { left: sim.onv('left'), right: sim.onv('right') },
      eyeAngles: { left: sim.eyeAngles('left'), right: sim.eyeAngles('right') },
      q: sim.q(),
      skull: sim.sensorimotor.skullRotation(),
      effector,
    };
    const seen = this.sights.push(now);
    const onv = seen.onv;
    const outputs: Record<string, Float32Array> = {};
    const run = async (name: string, input: Float32Array): Promise<Float32Array> => {
      const out = await nets.run(name, input);
      outputs[name] = out;
      return out;
    };
    // Runs one after another: onnxruntime-web's wasm backend does one run at a time anyway.
    const foveation = {} as Record<EyeName, [number, number]>;
    for (const eye of EYE_NAMES) {
      const d = await run(FOVEATION_NET[eye], onv[eye]);
      foveation[eye] = [d[0], d[1]];
    }
    const eyeAngles = seen.eyeAngles;
    const skull: Record<Limb, Vec3> = {} as Record<Limb, Vec3>;
    const pose = posture(eyeAngles, seen.q);
    const rows = {} as Record<EyeName, Float32Array>; // [ONV, posture] per eye, shared by its four nets
    for (const eye of EYE_NAMES) {
      const name = perceptionNet(eye, LIMBS[0]);
      rows[eye] = limbPerceptionInput(name, nets.inputWidth(name), onv[eye], pose);
    }
    for (const limb of LIMBS) {
      const sum: Vec3 = [0, 0, 0];
      for (const eye of EYE_NAMES) {
        const v = await run(perceptionNet(eye, limb), rows[eye]);
        for (let c = 0; c < 3; c++) sum[c] += v[c] / EYE_NAMES.length;
      }
      skull[limb] = sum;
    }
    const eyeTargets = {} as Record<EyeName, [number, number]>;
    for (const eye of EYE_NAMES) eyeTargets[eye] = saccadeTarget(...eyeAngles[eye], ...foveation[eye]);
    const lookAfter = (c: 0 | 1) => EYE_NAMES.reduce((sum, eye) => sum + eyeTargets[eye][c] / EYE_NAMES.length, 0);
    // The pursuit lead (step 3): the gaze target's direction = head angles + where the eyes will look.
    const head = sim.headOrientation();
    const look: [number, number] = [lookAfter(0), lookAfter(1)];
    const rate = this.gazeRate.update([head[0] + look[0], head[1] + look[1]], this.steps, this.periodSteps, sim.dt);
    const { neckLeadS: lead, neckGain: gain } = this.params;
    const neckInput = this.motorInput('neck', [gain * (look[0] + lead * rate[0]), gain * (look[1] + lead * rate[1])]);
    const neckDelta = await run(motorNet('neck'), neckInput.input);

    // Proprioception and the limb errors, then the limb nets. A perceived vector runs from
    // the end effector as it was when the retinas saw the ball (the same one without a latency).
    const r = seen.skull;
    const limbToBall = {} as Record<Limb, Vec3>;
    const source = this.limbPerception;
    const ball = source === 'truth' ? sim.ball().pos : source === 'vergence' ? vergencePoint(sim.pupil('left'), sim.gaze('left'), sim.pupil('right'), sim.gaze('right')) : null;
    for (const limb of LIMBS) {
      const v = skull[limb];
      const moved = sub(seen.effector[limb], effector[limb]);
      limbToBall[limb] = ball !== null ? sub(ball as Vec3, effector[limb]) : ([0, 1, 2].map((i) => r[3 * i] * v[0] + r[3 * i + 1] * v[1] + r[3 * i + 2] * v[2] + moved[i]) as Vec3);
    }
    // The perceived ball: the limbs' consensus (for 'truth' and a met 'vergence', the one ball).
    const perceived = limbConsensus(effector, limbToBall);
    if (source === 'nets') for (const limb of LIMBS) limbToBall[limb] = sub(perceived, effector[limb]);
    // The intercept (step 5): each limb's vector moved on to where the ball will cross.
    const p = this.params;
    const foveated = EYE_NAMES.every((eye) => Math.hypot(...foveation[eye]) <= (p.interceptFoveatedDeg * Math.PI) / 180);
    const fit = this.ballTrack?.update(foveated ? perceived : null, this.steps, this.periodSteps, sim.dt) ?? null;
    const coming = fit !== null && -fit.velocity[2] > p.interceptMinSpeed;
    const interceptZ = p.interceptZ;
    const early = p.earlyAim && fit === null && foveated && perceived[2] > interceptZ + p.earlyAimBeyondM;
    const ahead: Vec3 = coming
      ? sub(interceptPoint(fit.position, fit.velocity, interceptZ, this.gravity, p.flightMinSpeed), fit.position)
      : early ? [0, 0, interceptZ - perceived[2]] : [0, 0, 0];
    const toAim = {} as Record<Limb, Vec3>;
    for (const limb of LIMBS) toAim[limb] = [0, 1, 2].map((c) => limbToBall[limb][c] + ahead[c]) as Vec3;
    const aimed = Object.fromEntries(LIMBS.map((limb) => [limb, add(effector[limb], toAim[limb])])) as Record<Limb, Vec3>;
    const rest = (this.rest ??= sim.sensorimotor.restEndEffectors());
    const reaching = chooseLimb(aimed, rest, this.reaching, p, effector);
    const limbError: Partial<Record<Limb, Vec3>> = {};
    const limbResults: Array<[Limb, ReturnType<SensorimotorCycle['motorInput']>, Float32Array]> = [];
    const reachingGain = coming || early ? p.interceptUrgency : p.reachGain;
    for (const limb of LIMBS) {
      const error = limb !== reaching ? sub(rest[limb], effector[limb]) : scale(toAim[limb], reachingGain);
      limbError[limb] = error;
      const input = this.motorInput(limb, error);
      limbResults.push([limb, input, await run(motorNet(limb), input.input)]);
    }
    if (epoch !== this.epoch) return this.report('dnn', time, foveation, eyeTargets, limbToBall, effector, reaching, limbError, outputs);

    // Apply: saccade targets, then every group's activations with the reflex.
    for (const eye of EYE_NAMES) sim.setEyeTarget(eye, ...eyeTargets[eye]);
    sim.sensorimotor.setGroupVoluntary('neck', addClamped(neckInput.activations, neckDelta), p.reflexGain);
    for (const [limb, input, delta] of limbResults) {
      sim.sensorimotor.setGroupVoluntary(limb, addClamped(input.activations, delta), p.reflexGain);
    }
    this.reaching = reaching;
    return this.report('dnn', time, foveation, eyeTargets, limbToBall, effector, reaching, limbError, outputs);
  }

  /** A motor net's input row [error…, a_group…, proprioception…] and the group's current activations. */
  private motorInput(group: 'neck' | Limb, error: readonly number[]): { input: Float32Array; activations: Float64Array } {
    const muscles = this.groupMuscles[group];
    const all = this.sim.activations();
    const activations = Float64Array.from(muscles, (i) => all[i]);
    const proprioception = this.sim.sensorimotor.proprioception(group);
    const input = new Float32Array(error.length + muscles.length + proprioception.length);
    input.set(error);
    input.set(activations, error.length);
    input.set(proprioception, error.length + muscles.length);
    return { input, activations };
  }

  // ---- Oracle ----

  private tickOracle(): TickReport {
    const tick = teacherTick(this.sim, this.params);
    const foveation = {} as Record<EyeName, [number, number]>;
    const eyeTargets = {} as Record<EyeName, [number, number]>;
    for (const eye of EYE_NAMES) {
      if (tick.eyes === null) continue;
      foveation[eye] = tick.eyes[eye].retinal;
      eyeTargets[eye] = tick.eyes[eye].target;
    }
    const limbToBall = Object.fromEntries(LIMBS.map((limb) => [limb, sub(tick.aims[limb], tick.effectors[limb])])) as Record<Limb, Vec3>;
    this.reaching = tick.reaching;
    return this.report('oracle', this.sim.time, foveation, eyeTargets, limbToBall, tick.effectors, tick.reaching, {}, {});
  }

  private report(
    mode: CycleMode,
    time: number,
    foveation: Record<EyeName, [number, number]>,
    eyeTargets: Record<EyeName, [number, number]>,
    limbToBall: Record<Limb, Vec3>,
    effector: Record<Limb, Vec3>,
    reachingLimb: Limb | null,
    limbError: Partial<Record<Limb, Vec3>>,
    outputs: Record<string, Float32Array>,
  ): TickReport {
    this.last = { mode, time, foveation, eyeTargets, limbToBall, effector, reachingLimb, limbError, outputs };
    return this.last;
  }
}

/** A gain option must be finite and ≥ 1 (1: the error itself). */
function requireGain(name: string, value: number): void {
  if (!(Number.isFinite(value) && value >= 1)) throw new RangeError(`${name} must be a finite gain ≥ 1, got ${safeString(value)}`);
}

/** clamp(a + Δa, 0, 1) per muscle. */
function addClamped(a: Float64Array, delta: Float32Array): Float64Array {
  return Float64Array.from(a, (v, i) => Math.min(1, Math.max(0, v + delta[i])));
}
