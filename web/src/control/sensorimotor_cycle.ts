/**
 * The sensorimotor cycle (thesis Fig. 4.13; DESIGN.md "Data flow of one control tick"): one
 * control tick of the controller, at a fixed rate in whole physics steps, never wall-clock.
 * No DOM: the page drives it (cycle_stepper.ts) and so can a headless Node runner.
 *
 * Modes:
 * - 'dnn': the 15 networks (the sim's controller is 'external'). One tick:
 *     1. raycast both retinas → ONV_L, ONV_R (10,800 values each);
 *     2. foveation nets 1 (left) / 6 (right) → (Δθ, Δφ) per eye: where the ball lies on the
 *        eye's retina (retinal angles, gaze.ts); saccade target of each eye = where those
 *        angles point from its current angles (`saccadeTarget`), clamped to ±90°;
 *     3. neck net 11 on [head error, a_neck, neck proprioception] → a_neck ← clamp(a + Δa, 0, 1),
 *        the head error = the mean over the two eyes' saccade targets: where
 *        the eyes will look after the saccade, in the skull frame (θ + left, φ + up), which
 *        is the head's error toward the ball once it is foveated. The thesis feeds the mean
 *        (Δθ, Δφ) alone; that is zero as soon as the eyes are on the ball, and the head then
 *        stops short of it (the neck scenario's target is the head on the ball). Beyond
 *        the thesis, a pursuit lead: the error is ahead by NECK_LEAD_S × the rate of the gaze
 *        target (head angles + that mean, from the last tick; both the body's own figures),
 *        which takes out most of the head's lag behind a moving ball; and the net gets
 *        NECK_GAIN × that error (a loop gain, as REACH_GAIN for the limbs: the head still
 *        comes to rest where the error is zero, but no longer trails a moving ball by 3–4°);
 *     4. limb perception nets, right eye 2–5 and left eye 7–10, on [ONV, posture] → end
 *        effector → ball per limb in the SKULL frame. The posture is what the body knows of
 *        its own pose as it looks: [θ_L, φ_L, θ_R, φ_R (sim.eyeAngles), q (sim.q())], as the
 *        training scenes recorded it (limb_perception.ts `limbPerceptionInput`; nets trained on the ONV alone,
 *        whose input is the ONV's width, get the ONV). The two eyes' answers are averaged per
 *        limb and turned into the world frame with the skull's rotation (world = R_skull · v).
 *        Beyond the thesis, the limbs then agree on one ball: the per-axis median of their
 *        end effectors + vectors (`limbConsensus`), and each limb's vector runs from its end
 *        effector to it (LIMB_PERCEPTION_SOURCES 'nets'). For diagnostics (`limbPerception`,
 *        `npm run eval -- --limb-perception`) each limb keeps its own nets' vector, or the
 *        truth or the eyes' vergence replaces them;
 *     5. the intercept, beyond the thesis: the perceived ball (the limbs' consensus) of the
 *        last INTERCEPT_WINDOW ticks is fitted to a ballistic flight (ball_track.ts), from
 *        INTERCEPT_MIN_TICKS on, and a new fit starts when the ball is perceived more than
 *        INTERCEPT_JUMP_M from where the fit puts it (a ball that appears); a tick whose
 *        foveation answers put the ball more than INTERCEPT_FOVEATED_DEG off either eye's
 *        gaze adds nothing (limb perception learnt foveated balls, and a ball the eyes have
 *        not yet reached is misjudged); when the fit says the ball comes at the human
 *        (−v_z) faster than INTERCEPT_MIN_SPEED, every limb's perceived vector is moved on by where
 *        the ball will cross the plane z = `interceptZ` less where it is now, as the oracle
 *        aims from the true state. Before the fit answers (`earlyAim`, EARLY_AIM_BEYOND_M), a
 *        foveated ball perceived far out in front is aimed at straight ahead of where it is:
 *        its x and y at the plane. Then the limb choice (below) picks the reaching limb, and
 *        its error is that vector — times INTERCEPT_URGENCY while the ball is coming (or aimed
 *        early), so the
 *        limb moves as if the target were that much farther along the same line (the motor
 *        nets learnt the oracle's pace toward targets held for 0.4 s, and a cannon ball
 *        leaves about 0.35 s), and times REACH_GAIN otherwise (a loop gain: the aim is the
 *        same point, and the error the net sees still goes to zero there, but the hand no
 *        longer stops short of it). Every other limb's error is rest end effector − current
 *        end effector (both known proprioceptively), so it returns to its rest posture;
 *     6. limb motor nets 12–15 on [Δ world, a_limb, limb proprioception] → a_limb ← clamp(a + Δa, 0, 1).
 *   Proprioception (sim.proprioception: the group's joint angles, then their speeds) is not in
 *   the thesis's motor input; the oracle's answer depends on them (sim-wasm/src/control/synth.rs).
 *   The activations go to the muscles as the training data were made: `reflexGain` (default
 *   0, DNN_REFLEX_GAIN in Rust: no reflex; the DNN gives no joint-space target for the
 *   setpoint method, and a reflex around the pose at the tick brakes every movement) around
 *   the pose at the tick; the Rust step runs the muscles and the dynamics.
 * - 'oracle': the eyes foveate the ball exactly (the Rust foveating angles), the head target
 *   is the look-at toward the ball, the chosen limb's target is where the ball will be: for a
 *   ball flying toward the human (faster than 0.5 m/s, v_z < 0), the point where its
 *   ballistic path (gravity, no bounce) crosses the plane z = `interceptZ` (default 0.3 m, in
 *   front of the knees and the chest), re-predicted every tick; else the ball itself (the
 *   others' targets cleared: natural posture). The Rust oracle (thesis 3.3) does the rest at
 *   the same rate. Aiming at the ball's current place leaves a limb ~0.2 s to move once the
 *   ball is within reach at 6–8 m/s, which the oracle cannot do (eval: 58 % → see README).
 * - 'none': nothing; activations stay as set.
 *
 * The limb choice, from the PERCEIVED end effector → ball vectors (the true ones under the
 * oracle), so it never peeks at the ball under the DNN:
 *   - ball height estimate h = mean over the four limbs of (end effector + vector).y;
 *   - candidates: the arms when h ≥ `legHeight` (default 0.6 m, about the seated knees),
 *     else the legs;
 *   - the candidate whose REST end effector is nearest the aimed point (end effector + vector)
 *     reaches, unless that distance is more than
 *     `maxReach` (default 1.5 m: a hanging hand is up to about that far from a ball it can still
 *     reach): then no limb reaches (all rest). From the rest posture, not from where each
 *     limb is: the reaching limb nears the aim, so by its current distance it stayed chosen
 *     as the aim moved across (figures at EARLY_AIM_BEYOND_M);
 *   - hysteresis: the limb reaching keeps reaching while its distance is within
 *     `switchMargin` (default 0.05 m) of the best candidate's, so the choice does not flicker.
 *
 * Units: SI (m, rad, s); world frame +Y up, the human faces +Z.
 */
import { saccadeTarget } from './gaze';
import { EYE_NAMES, LIMBS, type EyeName, type Limb, type Simulation } from '../sim/simulation';
import { BallTrack } from './ball_track';
import { LIMB_PERCEPTION_SOURCES, limbConsensus, limbPerceptionInput, posture, vergencePoint, type LimbPerceptionSource } from './limb_perception';
import { interceptPoint } from './intercept';
import { GazeRate, NECK_GAIN, NECK_LEAD_S } from './neck_pursuit';
import { add, scale, sub, type Vec3 } from './vec3';
import type { NetworkSet } from './network_set';

export const CYCLE_MODES = ['dnn', 'oracle', 'none'] as const;
export type CycleMode = (typeof CYCLE_MODES)[number];

export { MAX_EYE_ANGLE } from './gaze';
export { NECK_GAIN, NECK_LEAD_S, NECK_RATE_CAP_DEG_S, NECK_RATE_SMOOTHING } from './neck_pursuit';
/** Default control rate (Hz), as the Rust oracle's CONTROL_RATE_HZ. */
export const DEFAULT_CONTROL_RATE_HZ = 50;
/** Default reflex gain s under the DNN: 0, as the motor training data (Rust DNN_REFLEX_GAIN). */
export const DEFAULT_REFLEX_GAIN = 0;
/**
 * The DNN's intercept (header, step 5): ticks of perceived ball positions fitted to its
 * flight. Fewer ticks answer sooner, more scatter less. The perceived depth of a ball 2–3 m
 * away moves about a quarter as fast as the ball (a trace, seed 1: true z 2.74 → 2.36 m over
 * four ticks, perceived 2.55 → 2.46), so a fit over those first far ticks has the ball slow,
 * then falling short, and the limb choice sends a leg for a high ball. 8 ticks were chosen
 * when the perception's RMSE was 10–17 cm per axis; with the perception now (a median 4 cm
 * near the hands) 100 cannon shots (`npm run eval`, 2026-12-20, seeds 1–5) deflected 78, 76,
 * 76, 71, 76 with 8 ticks, 82, 77, 77, 75, 76 with 5 and 83, 78, 77, 74, 78 with 4 (390 of
 * 500); reach is the same with 4 and 8 (a still ball is not "coming" either way).
 */
export const INTERCEPT_WINDOW = 4;
/** The fit answers from this many ticks on (a rough early aim starts the limb sooner). */
export const INTERCEPT_MIN_TICKS = 4;
/**
 * A perceived ball farther than this (m) from where the fit puts it starts a new fit (BallTrack
 * `jump`): a ball that appears, or bounces. A cannon ball moves 0.12–0.16 m per tick; the
 * perception's scatter is a few cm near the hands. Without the restart the answers for the
 * empty scene stayed in the fit and a ball's first ticks read as a fast approach, which with
 * the urgency hurried every start: reach 18 of 20 (seed 1; 17 with the restart), the cannon
 * 80 and 78 of 100 (seeds 1, 2; 78 and 76 with the restart).
 */
export const INTERCEPT_JUMP_M = 0.5;
/** A tick adds its perceived ball to the fit only when both foveation nets put the ball within this of the gaze (deg). */
export const INTERCEPT_FOVEATED_DEG = 2;
/**
 * The DNN aims at the crossing only when the fit has the ball coming at the human (−v_z)
 * faster than this (m/s): the cannon's balls fly at 6–8 m/s, and the perception's scatter
 * on a still ball within reach gives the fit speeds of about 1–2 m/s (README).
 */
export const INTERCEPT_MIN_SPEED = 3;
/**
 * The reaching limb's error is this times the aimed vector while the fit has a ball coming
 * (header, step 5): urgency. The motor nets bring a hand to a still ball in a median 0.65–0.71 s
 * (the oracle 0.34 s); a cannon ball crosses z = 0.3 m 0.33–0.44 s after the muzzle. 100 cannon
 * shots (`npm run eval`, the shipped nets, 2026-12-20), seeds 1, 2, 3: gain 2.5 deflected 78, 76,
 * 76, gain 1 70 (seed 1). Before the fit restarted on a jump (INTERCEPT_JUMP_M): gain 1 69, 67,
 * 66; 2: 78 (seed 1); 2.5: 80, 78, 76; 3: 80, 78, 75; 4: 83, 76, 74 — no gain from 2.5 to 4
 * beyond the seeds' spread. A still ball (reach) is not coming and keeps gain 1: a hand sent
 * past it would overshoot.
 */
export const INTERCEPT_URGENCY = 2.5;
/**
 * The early aim (header, step 5; `earlyAim`): while the fit has no answer yet (fewer than
 * INTERCEPT_MIN_TICKS foveated ticks of this ball), a foveated ball perceived more than this
 * (m) beyond the plane z = `interceptZ` is aimed at where it would cross the plane flying
 * straight at the human (its perceived x and y), with the urgency. The oracle's limb starts at
 * the first tick after the muzzle; the DNN's waited for the fit, 0.10–0.12 s later, with a
 * cannon ball 0.4–0.6 s in the air (a trace of seed 1's shot 2: the oracle's hand rose from
 * t = 0.20 s, the DNN's from 0.32 s). 100 cannon shots (`npm run eval`, seeds 1–5,
 * 2026-12-21, the shipped arms, fine-tuned on limb data version 2): with the early aim and
 * the limb choice from the rest posture 421 of 500; the choice from rest alone 390; neither
 * 391; the early aim with the choice by each limb's current distance 380, the left arm taking
 * 37–48 of each seed's deflections and the right 6–15. The arms shipped before (limb data
 * version 1) gained nothing from the two (384 against 382). A ball at rest far away gets
 * those few ticks of a start before the fit says it is not coming; a still ball within reach
 * (z ≤ interceptZ + this) never.
 */
export const EARLY_AIM_BEYOND_M = 1.0;
/**
 * The reaching limb's error is this times the aimed vector while no ball is coming (header,
 * step 5): a loop gain on the motor nets, which bring the palm toward a still ball and stop
 * 1–6 cm short of where the oracle's palm goes (3 of the 20 reach trials of seed 1 ended
 * 3.6–6.2 cm from the surface, their hand's capsule touching the ball). The aim is unchanged,
 * so the error the net sees is zero there as before. Reach (`npm run eval -- --scenario reach`,
 * 20 trials, the shipped nets, 2026-12-20), seeds 1–5: gain 1 17, 20, 20, 18, 19 (94 of 100);
 * 1.5 20 in each (100 of 100; the palm's median distance to the surface at 1.0 s 0.2–1.1 cm);
 * seed 1 with 1.2, 1.3, 2: 16, 19, 20. The cannon is unchanged with 1.5 (seeds 1, 2: 78, 76):
 * a cannon ball is "coming" from the fit's first ticks.
 */
export const REACH_GAIN = 1.5;

/** Foveation and limb-perception network names per eye (DESIGN.md table). */
const FOVEATION_NET: Record<EyeName, string> = { left: 'foveation_left', right: 'foveation_right' };
const perceptionNet = (eye: EyeName, limb: Limb): string => `perception_${eye}_eye_${limb}`;
const motorNet = (group: 'neck' | Limb): string => `motor_${group}`;


export interface CycleOptions {
  /** Control ticks per second (default 50); the period is round(1 / (rate · dt)) ≥ 1 steps. */
  controlRateHz?: number;
  /** Reflex gain s under the DNN (≥ 0, default 0.2). */
  reflexGain?: number;
  /** Limb choice: balls estimated below this height (m) go to the legs (default 0.6). */
  legHeight?: number;
  /** Limb choice: no limb reaches for a ball perceived farther than this (m, default 1.5). */
  maxReach?: number;
  /** Limb choice hysteresis (m, default 0.05). */
  switchMargin?: number;
  /** The plane z (m, world) where the limbs intercept an incoming ball (default 0.3; the DNN's when interceptWindow > 0). */
  interceptZ?: number;
  /** DNN: ticks fitted to the perceived ball's flight for the intercept (integer ≥ 3, default INTERCEPT_WINDOW); 0 aims at the perceived ball itself. */
  interceptWindow?: number;
  /** DNN: the reaching limb's error gain while a ball is coming (finite, ≥ 1; default INTERCEPT_URGENCY; 1 = the aimed vector itself). */
  interceptUrgency?: number;
  /** DNN: aim early at a far foveated ball before the fit answers (default true; header, step 5, EARLY_AIM_BEYOND_M). */
  earlyAim?: boolean;
  /** DNN: the reaching limb's error gain while no ball is coming (finite, ≥ 1; default REACH_GAIN; 1 = the aimed vector itself). */
  reachGain?: number;
  /** DNN: the neck's pursuit lead (s, ≥ 0, default NECK_LEAD_S): the head error is ahead by this times the gaze target's rate. */
  neckLeadS?: number;
  /** DNN: the neck net's error gain (finite, ≥ 1; default NECK_GAIN; 1 = the led error itself). */
  neckGain?: number;
  /** DNN: where the limbs' end effector → ball vectors come from (default 'nets'; the others are diagnostics, see LIMB_PERCEPTION_SOURCES). */
  limbPerception?: LimbPerceptionSource;
  /**
   * What advances the physics (default the sim itself): the page passes its ScenePlayer,
   * so a scene's timeline still runs at its own simulated times.
   */
  stepper?: { step(n: number): void };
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
  /** The gaze target's rate for the neck's pursuit lead. */
  private readonly gazeRate = new GazeRate();
  /** The perceived ball's fitted flight for the intercept (null: the intercept is off). */
  private readonly ballTrack: BallTrack | null;
  private readonly groupMuscles: Record<'neck' | Limb, number[]>;
  private readonly opts: Required<Omit<CycleOptions, 'stepper'>>;
  private readonly stepper: { step(n: number): void };
  /** The last tick's report, or null before the first. */
  last: TickReport | null = null;

  constructor(
    private readonly sim: Simulation,
    private networks: NetworkSet | null,
    options: CycleOptions = {},
  ) {
    this.opts = {
      controlRateHz: options.controlRateHz ?? DEFAULT_CONTROL_RATE_HZ,
      reflexGain: options.reflexGain ?? DEFAULT_REFLEX_GAIN,
      legHeight: options.legHeight ?? 0.6,
      maxReach: options.maxReach ?? 1.5,
      switchMargin: options.switchMargin ?? 0.05,
      interceptZ: options.interceptZ ?? 0.3,
      neckLeadS: options.neckLeadS ?? NECK_LEAD_S,
      neckGain: options.neckGain ?? NECK_GAIN,
      interceptWindow: options.interceptWindow ?? INTERCEPT_WINDOW,
      interceptUrgency: options.interceptUrgency ?? INTERCEPT_URGENCY,
      reachGain: options.reachGain ?? REACH_GAIN,
      earlyAim: options.earlyAim ?? true,
      limbPerception: options.limbPerception ?? 'nets',
    };
    if (!(LIMB_PERCEPTION_SOURCES as readonly unknown[]).includes(this.opts.limbPerception)) {
      throw new RangeError(`limbPerception must be one of ${LIMB_PERCEPTION_SOURCES.join(', ')}, got ${String(this.opts.limbPerception)}`);
    }
    const { controlRateHz, reflexGain } = this.opts;
    if (!(Number.isFinite(controlRateHz) && controlRateHz > 0)) {
      throw new RangeError(`controlRateHz must be a finite number of Hz > 0, got ${String(controlRateHz)}`);
    }
    if (!(Number.isFinite(reflexGain) && reflexGain >= 0)) {
      throw new RangeError(`reflexGain must be a finite number ≥ 0, got ${String(reflexGain)}`);
    }
    if (!(Number.isFinite(this.opts.neckLeadS) && this.opts.neckLeadS >= 0)) {
      throw new RangeError(`neckLeadS must be a finite number of seconds ≥ 0, got ${String(this.opts.neckLeadS)}`);
    }
    requireGain('neckGain', this.opts.neckGain);
    requireGain('interceptUrgency', this.opts.interceptUrgency);
    requireGain('reachGain', this.opts.reachGain);
    const window = this.opts.interceptWindow;
    if (!(window === 0 || (Number.isInteger(window) && window >= 3))) {
      throw new RangeError(`interceptWindow must be 0 (off) or an integer ≥ 3 ticks, got ${String(window)}`);
    }
    this.ballTrack = window === 0 ? null : new BallTrack(window, Math.min(window, INTERCEPT_MIN_TICKS), INTERCEPT_JUMP_M);
    this.stepper = options.stepper ?? sim;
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
    return Math.max(1, Math.round(1 / (this.opts.controlRateHz * this.sim.dt)));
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
      const shown = typeof mode === 'string' ? `'${mode}'` : `${String(mode)} (${typeof mode})`;
      throw new Error(`Unknown cycle mode ${shown}: expected one of ${CYCLE_MODES.join(', ')}`);
    }
    if (mode === 'dnn' && this.dnnUnavailable !== null) {
      throw new Error(`Controller 'dnn' is not available: ${this.dnnUnavailable}`);
    }
    const simName = mode === 'dnn' ? 'external' : mode;
    if (mode === 'oracle' || this.sim.controller !== simName) this.sim.setController(simName);
    this.current = mode;
    this.reaching = null;
    this.restartTicks();
  }

  /** Restart the tick count (after a sim reset: ticks fall on the same steps as at the start). */
  restartTicks(): void {
    this.steps = 0;
    this.epoch++;
    this.gazeRate.reset();
    this.ballTrack?.reset();
  }

  /**
   * Advance exactly n physics steps (integer ≥ 1) through the stepper, running a control
   * tick before every step whose index since the mode was chosen is a multiple of the
   * period (as the Rust oracle does). Resolves when done; under 'none' and 'oracle' all the
   * work is synchronous and done before the promise is returned.
   */
  async advance(n: number): Promise<void> {
    if (!Number.isInteger(n) || n < 1) throw new RangeError(`advance: n must be an integer ≥ 1, got ${String(n)}`);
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
    const onv = { left: sim.onv('left'), right: sim.onv('right') } as Record<EyeName, Float32Array>;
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
    const eyeAngles = { left: sim.eyeAngles('left'), right: sim.eyeAngles('right') } as Record<EyeName, [number, number]>;
    const skull: Record<Limb, Vec3> = {} as Record<Limb, Vec3>;
    const pose = posture(eyeAngles, sim.q());
    const seen = {} as Record<EyeName, Float32Array>; // [ONV, posture] per eye, shared by its four nets
    for (const eye of EYE_NAMES) {
      const name = perceptionNet(eye, LIMBS[0]);
      seen[eye] = limbPerceptionInput(name, nets.inputWidth(name), onv[eye], pose);
    }
    for (const limb of LIMBS) {
      const sum: Vec3 = [0, 0, 0];
      for (const eye of EYE_NAMES) {
        const v = await run(perceptionNet(eye, limb), seen[eye]);
        for (let c = 0; c < 3; c++) sum[c] += v[c] / EYE_NAMES.length;
      }
      skull[limb] = sum;
    }
    const eyeTargets = {} as Record<EyeName, [number, number]>;
    for (const eye of EYE_NAMES) eyeTargets[eye] = saccadeTarget(...eyeAngles[eye], ...foveation[eye]);
    const lookAfter = (c: 0 | 1) => EYE_NAMES.reduce((sum, eye) => sum + eyeTargets[eye][c] / EYE_NAMES.length, 0);
    // The pursuit lead (header, step 3): the gaze target's direction = head angles + where the eyes will look.
    const head = sim.headOrientation();
    const look: [number, number] = [lookAfter(0), lookAfter(1)];
    const rate = this.gazeRate.update([head[0] + look[0], head[1] + look[1]], this.steps, this.periodSteps, sim.dt);
    const { neckLeadS: lead, neckGain: gain } = this.opts;
    const neckInput = this.motorInput('neck', [gain * (look[0] + lead * rate[0]), gain * (look[1] + lead * rate[1])]);
    const neckDelta = await run(motorNet('neck'), neckInput.input);

    // Proprioception and the limb errors, then the limb nets.
    const r = sim.skullRotation();
    const limbToBall = {} as Record<Limb, Vec3>;
    const effector = {} as Record<Limb, Vec3>;
    const source = this.opts.limbPerception;
    const ball = source === 'truth' ? sim.ball().pos : source === 'vergence' ? vergencePoint(sim.pupil('left'), sim.gaze('left'), sim.pupil('right'), sim.gaze('right')) : null;
    for (const limb of LIMBS) {
      const v = skull[limb];
      effector[limb] = sim.endEffector(limb);
      limbToBall[limb] = ball !== null ? sub(ball as Vec3, effector[limb]) : ([0, 1, 2].map((i) => r[3 * i] * v[0] + r[3 * i + 1] * v[1] + r[3 * i + 2] * v[2]) as Vec3);
    }
    // The perceived ball: the limbs' consensus (for 'truth' and a met 'vergence', the one ball).
    const perceived = limbConsensus(effector, limbToBall);
    if (source === 'nets') for (const limb of LIMBS) limbToBall[limb] = sub(perceived, effector[limb]);
    // The intercept (header, step 5): each limb's vector moved on to where the ball will cross.
    const foveated = EYE_NAMES.every((eye) => Math.hypot(...foveation[eye]) <= (INTERCEPT_FOVEATED_DEG * Math.PI) / 180);
    const fit = this.ballTrack?.update(foveated ? perceived : null, this.steps, this.periodSteps, sim.dt) ?? null;
    const coming = fit !== null && -fit.velocity[2] > INTERCEPT_MIN_SPEED;
    const interceptZ = this.opts.interceptZ;
    const early = this.opts.earlyAim && fit === null && foveated && perceived[2] > interceptZ + EARLY_AIM_BEYOND_M;
    const ahead: Vec3 = coming ? sub(interceptPoint(fit.position, fit.velocity, interceptZ), fit.position) : early ? [0, 0, interceptZ - perceived[2]] : [0, 0, 0];
    const toAim = {} as Record<Limb, Vec3>;
    for (const limb of LIMBS) toAim[limb] = [0, 1, 2].map((c) => limbToBall[limb][c] + ahead[c]) as Vec3;
    const reaching = this.chooseLimb(Object.fromEntries(LIMBS.map((limb) => [limb, add(effector[limb], toAim[limb])])) as Record<Limb, Vec3>);
    const limbError: Partial<Record<Limb, Vec3>> = {};
    const limbResults: Array<[Limb, ReturnType<SensorimotorCycle['motorInput']>, Float32Array]> = [];
    const reachingGain = coming || early ? this.opts.interceptUrgency : this.opts.reachGain;
    for (const limb of LIMBS) {
      const error = limb !== reaching ? sub(sim.restEndEffector(limb), effector[limb]) : scale(toAim[limb], reachingGain);
      limbError[limb] = error;
      const input = this.motorInput(limb, error);
      limbResults.push([limb, input, await run(motorNet(limb), input.input)]);
    }
    if (epoch !== this.epoch) return this.report('dnn', time, foveation, eyeTargets, limbToBall, effector, reaching, limbError, outputs);

    // Apply: saccade targets, then every group's activations with the reflex.
    for (const eye of EYE_NAMES) sim.setEyeTarget(eye, ...eyeTargets[eye]);
    sim.setGroupVoluntary('neck', addClamped(neckInput.activations, neckDelta), this.opts.reflexGain);
    for (const [limb, input, delta] of limbResults) {
      sim.setGroupVoluntary(limb, addClamped(input.activations, delta), this.opts.reflexGain);
    }
    this.reaching = reaching;
    return this.report('dnn', time, foveation, eyeTargets, limbToBall, effector, reaching, limbError, outputs);
  }

  /** A motor net's input row [error…, a_group…, proprioception…] and the group's current activations. */
  private motorInput(group: 'neck' | Limb, error: readonly number[]): { input: Float32Array; activations: Float64Array } {
    const muscles = this.groupMuscles[group];
    const all = this.sim.activations();
    const activations = Float64Array.from(muscles, (i) => all[i]);
    const proprioception = this.sim.proprioception(group);
    const input = new Float32Array(error.length + muscles.length + proprioception.length);
    input.set(error);
    input.set(activations, error.length);
    input.set(proprioception, error.length + muscles.length);
    return { input, activations };
  }

  // ---- Oracle ----

  private tickOracle(): TickReport {
    const sim = this.sim;
    const ball = sim.ball();
    const foveation = {} as Record<EyeName, [number, number]>;
    const eyeTargets = {} as Record<EyeName, [number, number]>;
    const limbToBall = {} as Record<Limb, Vec3>;
    const effector = {} as Record<Limb, Vec3>;
    const aim = interceptPoint(ball.pos, ball.vel, this.opts.interceptZ);
    for (const limb of LIMBS) {
      effector[limb] = sim.endEffector(limb);
      limbToBall[limb] = sub(aim, effector[limb]);
    }
    let reaching: Limb | null = null;
    if (ball.radius > 0) {
      for (const eye of EYE_NAMES) {
        const target = sim.foveatingAngles(eye, ball.pos);
        sim.setEyeTarget(eye, target[0], target[1]);
        foveation[eye] = sim.retinalAngles(eye, ball.pos);
        eyeTargets[eye] = target;
      }
      try {
        sim.setHeadTargetToward(ball.pos);
      } catch {
        // The ball at the eyes: no direction to look in; keep the last head target.
      }
      reaching = this.chooseLimb({ left_arm: aim, right_arm: aim, left_leg: aim, right_leg: aim });
    }
    for (const limb of LIMBS) {
      if (limb === reaching) sim.setLimbTarget(limb, aim);
      else sim.clearLimbTarget(limb);
    }
    this.reaching = reaching;
    return this.report('oracle', sim.time, foveation, eyeTargets, limbToBall, effector, reaching, {}, {});
  }

  // ---- The limb choice (see the module header) ----


  /** The reaching limb for each limb's aimed point (world, m), or null (header: the limb choice). */
  private chooseLimb(aimed: Record<Limb, Vec3>): Limb | null {
    const { legHeight, maxReach, switchMargin } = this.opts;
    const height = LIMBS.reduce((sum, limb) => sum + aimed[limb][1], 0) / LIMBS.length;
    const candidates: Limb[] = height >= legHeight ? ['left_arm', 'right_arm'] : ['left_leg', 'right_leg'];
    // From the rest end effector (header), once per candidate: each is a forward-kinematics pass in the sim.
    const away = {} as Record<Limb, number>;
    for (const limb of candidates) away[limb] = Math.hypot(...sub(aimed[limb], this.sim.restEndEffector(limb)));
    let best = candidates[0];
    for (const limb of candidates) if (away[limb] < away[best]) best = limb;
    if (!(away[best] <= maxReach)) return null;
    const kept = this.reaching;
    if (kept !== null && candidates.includes(kept) && away[kept] <= away[best] + switchMargin) return kept;
    return best;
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
  if (!(Number.isFinite(value) && value >= 1)) throw new RangeError(`${name} must be a finite gain ≥ 1, got ${String(value)}`);
}

/** clamp(a + Δa, 0, 1) per muscle. */
function addClamped(a: Float64Array, delta: Float32Array): Float64Array {
  return Float64Array.from(a, (v, i) => Math.min(1, Math.max(0, v + delta[i])));
}
