/**
 * The cannon scenario of `npm run eval`: cannon shots at the seated human, the sensorimotor
 * cycle (cycle/sensorimotor_cycle.ts, the same module the page runs) in control, no
 * rendering. Node-compatible, no DOM: the caller gives it a Simulation and, for 'dnn', the
 * loaded networks (scripts/eval.mjs reads both from disk).
 *
 * One shot, independent of the others:
 *   1. a fresh Simulation from `newSimulation()` (a few ms once the wasm is loaded), not a
 *      reset: sim.reset() keeps by design what the user set (the head and limb targets,
 *      activations, reflex settings), and any of it would make a shot's outcome depend on
 *      the shots before it; then `restInHoldingPose` (arms hanging, every group holding that
 *      pose), the ball hidden (radius 0), the controller chosen (`cycle.setMode`), then
 *      `SETTLE_S` of control with no ball so the body is in the controller's own posture when
 *      the shot comes;
 *   2. an aim point and a speed drawn from the seeded stream (shots.ts), `aimCannonAt` then
 *      `fireCannon` (the ball gets the default radius, 0.1 m);
 *   3. the cycle advances one physics step at a time while the shot is open, its ball events
 *      read by deflection.ts (`DeflectionWatch`; the strict and the lenient rule are in that
 *      file's header). The shot closes on the sim's `miss` event (behind / out_of_bounds /
 *      rest / timeout: no limb touched the ball before it); or, once a limb has touched it (the
 *      sim closes its own shot there and sends nothing more), 'decided' as soon as neither rule
 *      can change (a limb touched, and the strict rule already lost: the first contact was not
 *      distal, or the torso, neck or head was touched after it), else when the ball's centre
 *      passes behind the sim's miss plane (`MISS_PLANE_Z`, 'behind') or `MAX_SHOT_TIME` after
 *      firing ('timeout'): until then a later torso, neck or head touch still undoes a strict
 *      deflection; and `SHOT_CAP_MARGIN_S` after MAX_SHOT_TIME as a backstop (reason 'cap').
 *
 * Measures (per shot, then aggregated):
 *   - foveation error (deg): the mean over the two eyes of the angle between the eye's gaze
 *     and the direction from its pupil to the ball's centre, `FOVEATION_SAMPLE_S` after
 *     firing, or when the shot closes if that is earlier;
 *   - time to foveate (s): the first step after firing at which both eyes are within
 *     `FOVEATED_DEG` of the ball (shots that never get there are counted, not averaged);
 *   - the first body contact: which segment, when (s after firing), the ball's speed at the
 *     end of the step before it and of the step of it (m/s), and the approach speed along the
 *     contact normal; whether the torso, neck or head was touched after it;
 *   - closest approach (m): the least distance between any hand or foot and the ball's centre
 *     from firing until the ball's first contact with the body (the whole shot when there is
 *     none): why a shot is missed, the limb not there in time, or not at all;
 *   - realtime_factor: simulated seconds over wall seconds spent in `cycle.advance` (the
 *     closed loop itself; the runner's own measurements are excluded), and
 *     realtime_factor_total over the whole run, measurements and resets included, and
 *     realtime_factor_cpu: simulated seconds over the process's CPU seconds in `cycle.advance`
 *     (what one dedicated core would give: on shared cores the wall-clock figures fall with
 *     other load, this one does not; onnxruntime runs one thread in Node); cpu_s is the
 *     process's CPU time for the whole run;
 *   - control_tick: the compute of one control tick, measured directly in the closed loop
 *     (clock.ts `TickTimer`). The settling before each shot (several steps per call) is not
 *     counted.
 */
import { restInHoldingPose } from '../scenes/holding_pose';
import { EYE_NAMES, LIMBS, simConstants, type Limb, type Simulation } from '../sim/simulation';
import type { NetworkSet } from '../models/network_set';
import { SensorimotorCycle, type CycleMode, type CycleOptions } from '../cycle/sensorimotor_cycle';
import { distance, type Vec3 } from '../math/vec3';
import { TickTimer, processCpuSeconds, type ClockHooks, type ControlTickCompute } from './clock';
import { gazeMissDeg, type EvalController, type EvalScenario } from './common';
import { DEFLECTION_RULE, DeflectionWatch, SHOT_OUTCOMES, checkDistalSegments, type ShotOutcome } from './deflection';
import { AIM_BOX, SETTLE_S, SPEED_RANGE, drawShot, seededRandom } from './shots';
import { mean, median, ratio } from './stats';

/** The cannon's target: at least this share of shots deflected (the strict rule), over this many shots. */
export const CANNON_TARGET = { rate: 0.8, shots: 100 } as const;
/** Backstop on one shot: this long (s) after the sim's own shot timeout (MAX_SHOT_TIME) closes it as 'cap'. */
export const SHOT_CAP_MARGIN_S = 0.05;
/** When the foveation error is sampled (s after firing). */
export const FOVEATION_SAMPLE_S = 0.3;
/** Both eyes within this of the ball (deg) = foveated. */
export const FOVEATED_DEG = 2;

/** The ball's first contact with the body in a shot, as the shot's record gives it. */
export interface FirstTouch {
  /** The body name ('right_forearm', 'skull', …; 'torso' for the fixed capsules). */
  segment: string;
  /** Its part: a limb, 'head' or 'torso'. */
  part: string;
  /** Seconds after firing (the end of the step of the contact). */
  time: number;
  /** |ball velocity| at the end of the step before the contact and of the step of it (m/s). */
  speedBefore: number;
  speedAfter: number;
  /** Approach speed along the contact normal (m/s). */
  approachSpeed: number;
}

/** One shot's outcome. */
export interface ShotRecord {
  index: number;
  aim: Vec3;
  speed: number;
  yaw: number;
  pitch: number;
  /** The limb that deflected the ball under the strict rule (deflection.ts), or null. */
  limb: Limb | null;
  /** The limb of the first arm or leg touch before a miss (the lenient rule), or null. */
  lenientLimb: Limb | null;
  /** The strict rule's outcome (deflection.ts `SHOT_OUTCOMES`). */
  outcome: ShotOutcome;
  /** Why the shot closed: a miss reason (behind | out_of_bounds | rest | timeout), 'decided' or 'cap' (module header, step 3). */
  reason: string;
  /** Seconds from firing to the close. */
  duration: number;
  /** The ball's first contact with the body, or null. */
  firstTouch: FirstTouch | null;
  /** The first torso, neck or head segment touched after the first body contact, or null. */
  coreAfter: string | null;
  /** The first thing other than the body the ball touched before the body (floor, stool_seat, cannon, …), or null. */
  firstOther: string | null;
  foveationErrorDeg: number;
  /** Seconds from firing until both eyes were within FOVEATED_DEG, or null. */
  timeToFoveate: number | null;
  /** Least hand/foot → ball-centre distance from firing to the first body contact (m). */
  closestApproach: number;
  /** The limbs the cycle sent toward the ball during the shot. */
  reached: Limb[];
}

/** A shot as the JSON gives it (`shot_records`), the same fields in snake case. */
export interface ShotRecordJson {
  index: number;
  aim_m: Vec3;
  speed_m_s: number;
  outcome: ShotOutcome;
  limb: Limb | null;
  lenient_limb: Limb | null;
  reason: string;
  duration_s: number;
  first_touch: { segment: string; part: string; time_s: number; speed_before_m_s: number; speed_after_m_s: number; approach_speed_m_s: number } | null;
  core_after: string | null;
  first_other: string | null;
}

/** The passive body's figures on the same shots (controller 'none'; scenarios.ts measures them). */
export interface CannonPassive {
  controller: 'none';
  shots: number;
  deflected: number;
  rate: number;
  by_outcome: Record<ShotOutcome, number>;
  lenient: { deflected: number; rate: number };
  wall_s: number;
  cpu_s: number;
}

/** The figures printed as the last line (the keys docs/api.md lists first). */
export interface EvalResult {
  shots: number;
  /** Shots deflected under the strict rule (deflection.ts), the headline. */
  deflected: number;
  rate: number;
  /** Strict deflections by limb. */
  by_limb: Record<Limb, number>;
  /** The same shots under the lenient rule; `lift` as the top level's. */
  lenient: { deflected: number; rate: number; by_limb: Record<Limb, number>; lift: number | null };
  /** The passive body on the same shots, or null (not measured: the controller is 'none', or runCannonEval alone). */
  passive: CannonPassive | null;
  /** rate − passive.rate, or null without the passive run. */
  lift: number | null;
  /** The two rules as the eval applies them. */
  rule: typeof DEFLECTION_RULE;
  /** Shots per strict outcome (SHOT_OUTCOMES). */
  by_outcome: Record<ShotOutcome, number>;
  /** Strict deflections: median seconds from firing to the deflecting touch, and the ball's speed before and after it (m/s); null without any. */
  deflection_time_s_median: number | null;
  deflection_speed_m_s_median: { before: number; after: number } | null;
  foveation_error_deg: number;
  time_to_foveate_s: number | null;
  realtime_factor: number;
  scenario: EvalScenario;
  controller: EvalController;
  seed: number;
  /** Shots per close reason (module header, step 3). */
  by_reason: Record<string, number>;
  /** Shots not deflected (strict) by the first body segment they touched ('none': the body was not touched). */
  first_contact_of_misses: Record<string, number>;
  foveated_shots: number;
  foveation_error_deg_median: number;
  closest_approach_m_median_of_misses: number | null;
  simulated_s: number;
  wall_s: number;
  realtime_factor_total: number;
  /** CPU seconds of the process over the run (NaN where unknown; null in the JSON). */
  cpu_s: number;
  /** Simulated seconds per CPU second spent in cycle.advance: the closed loop's rate on one dedicated core, unaffected by other load on shared cores. */
  realtime_factor_cpu: number;
  sim_warnings: number;
  aim_box_m: typeof AIM_BOX;
  speed_range_m_s: typeof SPEED_RANGE;
  /** Compute per control tick (clock.ts); null figures where nothing was measured. */
  control_tick: ControlTickCompute;
  /** Every shot (ShotRecordJson), in order. */
  shot_records: ShotRecordJson[];
}

export interface EvalHooks extends ClockHooks {
  /** Called after every shot (progress). */
  onShot?: (shot: ShotRecord, done: number, total: number) => void;
}

/**
 * Run `shots` cannon shots under `controller` (networks needed for 'dnn') from `seed`, each on
 * its own simulation from `newSimulation` (freed after the shot), and return the figures;
 * `cycle(sim)` gives the SensorimotorCycle's options for a shot's sim (default its defaults).
 */
export async function runCannonEval(
  newSimulation: () => Promise<Simulation>,
  networks: NetworkSet | null,
  options: { shots: number; seed: number; controller: EvalController; cycle?: (sim: Simulation) => CycleOptions },
  hooks: EvalHooks = {},
): Promise<EvalResult> {
  const now = hooks.now ?? (() => performance.now());
  const cpuSeconds = hooks.cpuSeconds ?? processCpuSeconds;
  const { shots, seed, controller } = options;
  const random = seededRandom(seed);
  const records: ShotRecord[] = [];
  let advanceMs = 0;
  let advanceCpu = 0;
  let simulated = 0;
  let warnings = 0;
  const ticks = new TickTimer();
  const start = now();
  const cpuStart = cpuSeconds();

  for (let index = 0; index < shots; index++) {
    const sim = await newSimulation();
    try {
      const cycle = new SensorimotorCycle(sim, networks, options.cycle?.(sim));
      ticks.controlRateHz = 1 / (cycle.periodSteps * sim.dt);
      const advance = async (n: number) => {
        const before = cycle.last;
        const [t, c] = [now(), cpuSeconds()];
        await cycle.advance(n);
        const [wallMs, cpuS] = [now() - t, cpuSeconds() - c];
        advanceMs += wallMs;
        advanceCpu += cpuS;
        simulated += n * sim.dt;
        if (n === 1 && controller !== 'none') ticks.add(cycle.last !== before, cpuS, wallMs);
      };
      const record = await runShot(sim, cycle, controller, index, random, advance);
      warnings += sim.warnings;
      records.push(record);
      hooks.onShot?.(record, index + 1, shots);
    } finally {
      sim.free();
    }
  }
  const wall = (now() - start) / 1000;
  const cpu = cpuSeconds() - cpuStart;
  return summarise(records, { scenario: 'cannon', controller, seed, simulated, advanceS: advanceMs / 1000, advanceCpu, wall, cpu, warnings, tick: ticks.figures() });
}

/** The sim's miss plane (m): a ball centre at z below it has passed behind the human. */
function missPlaneZ(): number {
  const z = simConstants().MISS_PLANE_Z;
  if (typeof z !== 'number' || !Number.isFinite(z)) throw new Error(`the sim's MISS_PLANE_Z is ${JSON.stringify(z)}, not a number`);
  return z;
}

/** One shot on a fresh simulation (module header, steps 1–3). */
async function runShot(
  sim: Simulation,
  cycle: SensorimotorCycle,
  controller: EvalController,
  index: number,
  random: () => number,
  advance: (n: number) => Promise<void>,
): Promise<ShotRecord> {
  checkDistalSegments(sim.bodyNames());
  restInHoldingPose(sim);
  sim.setBall([0, 1.1, 2], [0, 0, 0], 0); // no ball while settling
  cycle.setMode(controller as CycleMode);
  await advance(Math.max(1, Math.round(SETTLE_S / sim.dt)));
  sim.takeBallEvents();

  let draw = drawShot(random);
  let aim: [number, number] | null = null;
  for (let tries = 0; aim === null; tries++) {
    try {
      aim = sim.aimCannonAt(draw.aim, draw.speed);
    } catch (error) {
      if (tries >= 1000) throw error;
      draw = drawShot(random);
    }
  }
  const [yaw, pitch] = aim;
  sim.fireCannon(draw.speed, yaw, pitch);
  const fired = sim.time;
  let stepsSinceFired = 0; // the cap counts steps, so it holds whatever a stepper does to sim.time
  const { MAX_SHOT_TIME } = simConstants();
  const shotCap = MAX_SHOT_TIME + SHOT_CAP_MARGIN_S;
  const behindZ = missPlaneZ();

  const watch = new DeflectionWatch();
  let firstTouch: FirstTouch | null = null;
  let reason = '';
  let foveationErrorDeg = Number.NaN;
  let timeToFoveate: number | null = null;
  let closestApproach = Infinity;
  const reached = new Set<Limb>();
  let speedBefore = Math.hypot(...sim.ball().vel);
  while (reason === '') {
    await advance(1);
    stepsSinceFired++;
    const elapsed = stepsSinceFired * sim.dt;
    const ball = sim.ball();
    const speedNow = Math.hypot(...ball.vel);
    if (watch.first === null) for (const l of LIMBS) closestApproach = Math.min(closestApproach, distance(sim.endEffector(l), ball.pos));
    if (cycle.reachingLimb !== null) reached.add(cycle.reachingLimb);
    watch.take(sim.takeBallEvents());
    if (firstTouch === null && watch.first !== null) {
      const f = watch.first;
      firstTouch = { segment: f.segment, part: f.part, time: f.time - fired, speedBefore, speedAfter: speedNow, approachSpeed: f.approachSpeed };
    }
    speedBefore = speedNow;
    if (watch.miss !== null) reason = watch.miss;
    else if (watch.lenientLimb !== null) {
      // The sim closed its shot at the limb touch: the eval watches on (module header, step 3).
      if (watch.decided) reason = 'decided';
      else if (ball.pos[2] < behindZ) reason = 'behind';
      else if (elapsed >= MAX_SHOT_TIME - 1e-9) reason = 'timeout';
    }
    if (reason === '' && elapsed >= shotCap) reason = 'cap';
    const misses = EYE_NAMES.map((eye) => gazeMissDeg(sim, eye, ball.pos));
    if (timeToFoveate === null && misses.every((m) => m <= FOVEATED_DEG)) timeToFoveate = elapsed;
    if (Number.isNaN(foveationErrorDeg) && (elapsed >= FOVEATION_SAMPLE_S - 1e-9 || reason !== '')) {
      foveationErrorDeg = (misses[0] + misses[1]) / 2;
    }
  }
  return {
    index,
    aim: draw.aim,
    speed: draw.speed,
    yaw,
    pitch,
    limb: watch.strictLimb,
    lenientLimb: watch.lenientLimb,
    outcome: watch.outcome,
    reason,
    duration: sim.time - fired,
    firstTouch,
    coreAfter: watch.coreAfter,
    firstOther: watch.firstOther,
    foveationErrorDeg,
    timeToFoveate,
    closestApproach,
    reached: [...reached],
  };
}

/** A shot record as the JSON gives it. */
export function shotJson(r: ShotRecord): ShotRecordJson {
  const f = r.firstTouch;
  return {
    index: r.index,
    aim_m: r.aim,
    speed_m_s: r.speed,
    outcome: r.outcome,
    limb: r.limb,
    lenient_limb: r.lenientLimb,
    reason: r.reason,
    duration_s: r.duration,
    first_touch:
      f === null
        ? null
        : { segment: f.segment, part: f.part, time_s: f.time, speed_before_m_s: f.speedBefore, speed_after_m_s: f.speedAfter, approach_speed_m_s: f.approachSpeed },
    core_after: r.coreAfter,
    first_other: r.firstOther,
  };
}

/** Shots per strict outcome, every outcome present. */
export function countOutcomes(records: readonly ShotRecord[]): Record<ShotOutcome, number> {
  const counts = Object.fromEntries(SHOT_OUTCOMES.map((o) => [o, 0])) as Record<ShotOutcome, number>;
  for (const r of records) counts[r.outcome]++;
  return counts;
}

/** The figures of a run from its shot records. */
export function summarise(
  records: readonly ShotRecord[],
  run: {
    scenario: EvalScenario;
    controller: EvalController;
    seed: number;
    simulated: number;
    advanceS: number;
    advanceCpu: number;
    wall: number;
    cpu: number;
    warnings: number;
    tick?: ControlTickCompute;
  },
): EvalResult {
  const zero = () => Object.fromEntries(LIMBS.map((l) => [l, 0])) as Record<Limb, number>;
  const byLimb = zero();
  const lenientByLimb = zero();
  const byReason: Record<string, number> = {};
  const firstContact: Record<string, number> = {};
  const foveated: number[] = [];
  const closest: number[] = [];
  const deflections: ShotRecord[] = [];
  for (const r of records) {
    byReason[r.reason] = (byReason[r.reason] ?? 0) + 1;
    if (r.lenientLimb !== null) lenientByLimb[r.lenientLimb]++;
    if (r.limb !== null) {
      byLimb[r.limb]++;
      deflections.push(r);
    } else {
      const part = r.firstTouch?.segment ?? 'none';
      firstContact[part] = (firstContact[part] ?? 0) + 1;
      closest.push(r.closestApproach);
    }
    if (r.timeToFoveate !== null) foveated.push(r.timeToFoveate);
  }
  const deflected = deflections.length;
  const lenient = records.filter((r) => r.lenientLimb !== null).length;
  const errors = records.map((r) => r.foveationErrorDeg);
  const touches = deflections.map((r) => r.firstTouch as FirstTouch);
  return {
    shots: records.length,
    deflected,
    rate: ratio(deflected, records.length),
    by_limb: byLimb,
    lenient: { deflected: lenient, rate: ratio(lenient, records.length), by_limb: lenientByLimb, lift: null },
    passive: null,
    lift: null,
    rule: DEFLECTION_RULE,
    by_outcome: countOutcomes(records),
    deflection_time_s_median: touches.length > 0 ? median(touches.map((t) => t.time)) : null,
    deflection_speed_m_s_median: touches.length > 0 ? { before: median(touches.map((t) => t.speedBefore)), after: median(touches.map((t) => t.speedAfter)) } : null,
    foveation_error_deg: mean(errors),
    time_to_foveate_s: foveated.length > 0 ? mean(foveated) : null,
    realtime_factor: run.advanceS > 0 ? run.simulated / run.advanceS : 0,
    scenario: run.scenario,
    controller: run.controller,
    seed: run.seed,
    by_reason: byReason,
    first_contact_of_misses: firstContact,
    foveated_shots: foveated.length,
    foveation_error_deg_median: median(errors),
    closest_approach_m_median_of_misses: closest.length > 0 ? median(closest) : null,
    simulated_s: run.simulated,
    wall_s: run.wall,
    realtime_factor_total: run.wall > 0 ? run.simulated / run.wall : 0,
    cpu_s: run.cpu,
    realtime_factor_cpu: run.advanceCpu > 0 ? run.simulated / run.advanceCpu : Number.NaN,
    sim_warnings: run.warnings,
    aim_box_m: AIM_BOX,
    speed_range_m_s: SPEED_RANGE,
    control_tick: run.tick ?? new TickTimer().figures(),
    shot_records: records.map(shotJson),
  };
}

/** `result` with the passive run's figures on the same shots (`passive`, its controller 'none') and the lifts over them. */
export function withCannonPassive(result: EvalResult, passive: EvalResult): EvalResult {
  if (passive.controller !== 'none') throw new Error(`the passive baseline is controller 'none', got '${passive.controller}'`);
  if (passive.shots !== result.shots || passive.seed !== result.seed) {
    throw new Error(`the passive baseline must run the same shots: ${passive.shots} shots on seed ${passive.seed}, the run has ${result.shots} on seed ${result.seed}`);
  }
  return {
    ...result,
    passive: {
      controller: 'none',
      shots: passive.shots,
      deflected: passive.deflected,
      rate: passive.rate,
      by_outcome: passive.by_outcome,
      lenient: { deflected: passive.lenient.deflected, rate: passive.lenient.rate },
      wall_s: passive.wall_s,
      cpu_s: passive.cpu_s,
    },
    lift: result.rate - passive.rate,
    lenient: { ...result.lenient, lift: result.lenient.rate - passive.lenient.rate },
  };
}

/** One line of progress for a shot. */
export function describeShot(r: ShotRecord, done: number, total: number): string {
  const aim = r.aim.map((v) => v.toFixed(2)).join(', ');
  const f = r.firstTouch;
  const touch = f === null ? 'the body untouched' : `first touched by ${f.segment} at ${f.time.toFixed(3)} s (${f.speedBefore.toFixed(2)} → ${f.speedAfter.toFixed(2)} m/s)`;
  const after = r.coreAfter !== null ? `, then ${r.coreAfter}` : '';
  const strict = r.limb !== null ? `deflected by ${r.limb}` : `not deflected (${r.outcome.replace('_', ' ')})`;
  const lenient = r.lenientLimb !== null ? `lenient: ${r.lenientLimb}` : 'lenient: missed';
  const closest = f === null || r.limb === null ? `; closest limb ${r.closestApproach.toFixed(2)} m` : '';
  const fovea = r.timeToFoveate !== null ? `foveated at ${r.timeToFoveate.toFixed(3)} s` : 'never foveated';
  return (
    `shot ${done}/${total}: aim (${aim}) m at ${r.speed.toFixed(2)} m/s → ${strict}; ${touch}${after}; ${lenient}; closed ${r.reason} after ${r.duration.toFixed(3)} s${closest}; ` +
    `gaze error ${r.foveationErrorDeg.toFixed(1)}°, ${fovea}; reached with ${r.reached.join('+') || 'no limb'}`
  );
}
