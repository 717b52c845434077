/**
 * Every tunable of the sensorimotor cycle in one typed object (after Rapier's
 * IntegrationParameters): `defaultCycleParams()` gives the defaults, and a SensorimotorCycle
 * takes any of them as options (`Partial<CycleParams>`). Each field says its unit, its
 * default and why it has that value; docs/controllers.md tells the stage each one belongs to,
 * and docs/journal/cycle-tunables.md the measurements behind the values.
 *
 * The control rate, the DNN's reflex gain and the teacher's settings (the planes, the limbs'
 * reach and speed, the flight threshold, the limb choice's) are the simulator's own
 * (`simConstants()`: the Rust CONTROL_RATE_HZ, DNN_REFLEX_GAIN and the constants of
 * sim-wasm/src/control/teacher.rs), so the defaults are read once the physics module is loaded.
 *
 * Units: SI (m, s, m/s) unless a name ends in Deg / DegS (degrees, degrees per second).
 */
import { simConstants } from '../sim/simulation';
import { LIMB_CHOICES, type LimbChoice } from '../sim/teacher';

/** How the reaching limb is chosen (CycleParams.limbChoice). */
export { LIMB_CHOICES, type LimbChoice };

export interface CycleParams {
  // ---- Rate and reflex ----

  /**
   * Control ticks per second (Hz, > 0; default the sim's CONTROL_RATE_HZ, 50): the rate the
   * Rust oracle and the motor training data run at. The period is round(1 / (rate · dt)) ≥ 1
   * physics steps.
   */
  controlRateHz: number;
  /**
   * Reflex gain s under the DNN (≥ 0; default the sim's DNN_REFLEX_GAIN, 0): the motor
   * training data had no reflex, and a reflex around the pose at the tick brakes every movement.
   */
  reflexGain: number;

  /**
   * Visual latency under the DNN (s, ≥ 0; default 0, the thesis's loop): the foveation and
   * limb-perception nets see the retinas of round(latency · rate) ticks ago, with the eye and
   * body angles of then (visual_delay.ts). A person's is 60–100 ms from retina to cortex, and
   * 180–200 ms from a target's appearing to the saccade; docs/fidelity.md measures its cost.
   */
  visualLatencyS: number;
  // ---- The intercept (DNN: where the reaching limb aims at a ball in flight) ----

  /**
   * The plane z (m, world; default the sim's INTERCEPT_Z, 0.3) where the limbs meet an incoming ball under the DNN,
   * and the oracle's nearest plane (oracleFarZ): in front of the knees and the chest, within
   * reach of the hands and the feet.
   */
  interceptZ: number;
  /**
   * Ticks of perceived ball positions fitted to its flight (integer ≥ 3, or 0: aim at the
   * perceived ball itself; default 4): few enough that the fit forgets the first far ticks,
   * whose perceived depth lags the ball, enough to average the perception's scatter.
   */
  interceptWindow: number;
  /**
   * The fit answers from this many ticks on (integer 3…interceptWindow; default 4): two
   * unknowns per axis and one to spare.
   */
  interceptMinTicks: number;
  /**
   * A perceived ball farther than this (m, > 0; default 0.5) from where the fit puts it starts a
   * new fit: a ball that appears or bounces. A cannon ball moves 0.12–0.16 m per tick, the
   * perception scatters by a few cm near the hands.
   */
  interceptJumpM: number;
  /**
   * A tick adds its perceived ball to the fit only when both foveation nets put the ball within
   * this of the gaze (deg, default 2): limb perception learnt foveated balls and misjudges one
   * the eyes have not reached.
   */
  interceptFoveatedDeg: number;
  /**
   * The DNN aims at the crossing only when the fit has the ball coming at the human (−v_z)
   * faster than this (m/s, default 3): cannon balls fly at 6–8 m/s, while the perception's
   * scatter on a still ball gives fitted speeds of 1–2 m/s.
   */
  interceptMinSpeed: number;
  /**
   * `interceptPoint` aims at where a ball crosses the plane only when it flies faster than this
   * (m/s, default the sim's FLIGHT_MIN_SPEED, 0.5), toward the human and in front of the plane; slower, at the ball itself.
   * The oracle reads the true state, so any throw counts, and a ball at rest does not.
   */
  flightMinSpeed: number;
  /**
   * A hand-written stage, off by default (1): the reaching limb's error is this times the aimed
   * vector while a ball is coming or aimed early (finite, ≥ 1). The limb motor nets learnt the
   * teacher's own reaching pace (training's limb_oracle_step_limit, the oracleStepLimit below),
   * so they need no urging; nets that learnt the unhurried 0.3 rad pace needed about 2.5.
   */
  interceptUrgency: number;
  /**
   * A hand-written stage, off by default (1): the reaching limb's error is this times the aimed
   * vector while no ball is coming (finite, ≥ 1), a loop gain: the aim is the same point, so the
   * error still goes to zero there. Nets of the unhurried pace stopped 1–6 cm short without 1.5.
   */
  reachGain: number;
  /**
   * Aim early at a far foveated ball before the fit answers (default true): the limb starts
   * at the first ticks after the muzzle, as the oracle's does, not 0.10–0.12 s later.
   */
  earlyAim: boolean;
  /**
   * The early aim takes a foveated ball perceived more than this (m, default 1.0) beyond the
   * plane z = interceptZ, and aims at its perceived x and y on the plane: a cannon ball is
   * still far away then, and a still ball within reach never qualifies.
   */
  earlyAimBeyondM: number;

  // ---- The oracle's interception (the teacher; DNN cycles do not read these) ----

  /**
   * The oracle meets a flying ball on the farthest plane z ∈ [interceptZ, oracleFarZ] (m;
   * default the sim's TEACHER_FAR_Z, 0.6) that its limb reaches in time (teacher.rs
   * intercept_plane_z): a ball slowed by
   * a hand farther out has farther to go before the trunk, so fewer strike it afterwards.
   */
  oracleFarZ: number;
  /**
   * A plane's crossing counts as in reach within this share (0…1; default the sim's TEACHER_REACH_SHARE, 0.9) of the limb's
   * length from its shoulder or hip: at full stretch the inverse kinematics barely gets there.
   */
  oracleReachShare: number;
  /**
   * A plane counts as in time when the end effector, moving straight at this mean speed (m/s;
   * default the sim's TEACHER_HAND_SPEED, 3), gets to the crossing before the ball: about the speed the oracle's limbs reach
   * at oracleStepLimit from rest.
   */
  oracleHandSpeed: number;
  /**
   * The oracle's pace for the limbs (rad; default 1.0, the sim's ORACLE_STEP_LIMIT is 0.3):
   * the largest joint-space error its PD law acts on per tick, which caps a joint's speed near
   * 9 rad/s (0.3: 2.7 rad/s, too slow for a ball that crosses the plane 0.3–0.45 s after
   * the muzzle). Set on the sim whenever the cycle chooses 'oracle'.
   */
  oracleStepLimit: number;

  // ---- The limb choice (sim-wasm/src/control/teacher.rs choose_limb, via sim/teacher.ts) ----

  /**
   * Balls estimated at or above this height (m, default the sim's LEG_HEIGHT, 0.6: about the seated knees) go to the
   * arms, lower ones to the legs.
   */
  legHeight: number;
  /**
   * No limb reaches for an aimed point farther than this from the candidate's rest end
   * effector (m, default the sim's MAX_REACH, 1.5): a hanging hand is up to about that far from a ball it can reach.
   */
  maxReach: number;
  /**
   * Hysteresis (m, default the sim's SWITCH_MARGIN, 0.05): the limb reaching keeps reaching while its distance is within
   * this of the best candidate's, so the choice does not flicker between two near limbs.
   */
  switchMargin: number;
  /**
   * How the reaching limb is chosen (default 'rule'): 'rule' is the rule above;
   * 'nearest' is the simplest choice a loop needs, the limb whose current end effector is
   * nearest its aimed point, every tick, with no height split, reach limit or hysteresis: the
   * thesis does not say how its limb is chosen, and the ablation `limb-choice` (eval/ablations.ts)
   * measures what the rule adds over that.
   */
  limbChoice: LimbChoice;

  // ---- The neck's pursuit (neck_pursuit.ts) ----

  /**
   * The neck's pursuit lead (s, ≥ 0; default 0.15): the head error is ahead of where the eyes
   * will look by this times the gaze target's rate, which takes out most of the head's lag
   * behind a moving ball (the neck net learnt targets that hold still for 0.4 s).
   */
  neckLeadS: number;
  /**
   * The neck net's error is this times the led error (finite, ≥ 1; default 1.5): a loop gain,
   * so the head comes to rest where the error is zero but no longer trails a moving ball.
   */
  neckGain: number;
  /**
   * Smoothing of the gaze target's rate per tick (exponential, weight of the new difference,
   * 0…1; default 0.3): the foveation answers scatter from tick to tick.
   */
  neckRateSmoothing: number;
  /**
   * The gaze target's rate is capped at this (deg/s, default 60): a saccade to a new ball is a
   * jump, not a pursuit.
   */
  neckRateCapDegS: number;
}

/** The fields whose defaults are the simulator's constants (defaultCycleParams). */
type SimDefaults = 'controlRateHz' | 'reflexGain' | 'interceptZ' | 'flightMinSpeed' | 'oracleFarZ' | 'oracleReachShare' | 'oracleHandSpeed' | 'legHeight' | 'maxReach' | 'switchMargin';

/** The defaults that are the cycle's own (not read from the simulator). */
const CYCLE_DEFAULTS: Readonly<Omit<CycleParams, SimDefaults>> = Object.freeze({
  visualLatencyS: 0,
  interceptWindow: 4,
  interceptMinTicks: 4,
  interceptJumpM: 0.5,
  interceptFoveatedDeg: 2,
  interceptMinSpeed: 3,
  interceptUrgency: 1,
  reachGain: 1,
  earlyAim: true,
  earlyAimBeyondM: 1.0,
  oracleStepLimit: 1.0,
  limbChoice: 'rule',
  neckLeadS: 0.15,
  neckGain: 1.5,
  neckRateSmoothing: 0.3,
  neckRateCapDegS: 60,
});

let defaults: Readonly<CycleParams> | null = null;

/**
 * The default CycleParams (frozen, the same object every call). Needs the physics module
 * loaded (`Simulation.load`), for the control rate, the reflex gain and the teacher's settings.
 */
export function defaultCycleParams(): Readonly<CycleParams> {
  if (defaults === null) {
    const sim = simConstants();
    const fromSim: Pick<CycleParams, SimDefaults> = {
      controlRateHz: sim.CONTROL_RATE_HZ,
      reflexGain: sim.DNN_REFLEX_GAIN,
      interceptZ: sim.INTERCEPT_Z,
      flightMinSpeed: sim.FLIGHT_MIN_SPEED,
      oracleFarZ: sim.TEACHER_FAR_Z,
      oracleReachShare: sim.TEACHER_REACH_SHARE,
      oracleHandSpeed: sim.TEACHER_HAND_SPEED,
      legHeight: sim.LEG_HEIGHT,
      maxReach: sim.MAX_REACH,
      switchMargin: sim.SWITCH_MARGIN,
    };
    defaults = Object.freeze({ ...fromSim, ...CYCLE_DEFAULTS });
  }
  return defaults;
}

/** The defaults with `overrides` over them (undefined or null entries keep the default), frozen. */
export function cycleParams(overrides: Partial<CycleParams> = {}): Readonly<CycleParams> {
  const params: CycleParams = { ...defaultCycleParams() };
  for (const key of Object.keys(params) as (keyof CycleParams)[]) {
    const value = overrides[key];
    if (value !== undefined && value !== null) (params as unknown as Record<string, unknown>)[key] = value;
  }
  return Object.freeze(params);
}
