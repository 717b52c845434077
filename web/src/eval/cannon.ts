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
 *   3. the cycle advances one physics step at a time until the shot closes: the first ball
 *      contact with an arm or a leg (deflected, by that limb), or the sim's `miss` event
 *      (behind / out_of_bounds / rest / timeout; the sim closes every shot within 3 s), or
 *      `SHOT_CAP_MARGIN_S` after the sim's own MAX_SHOT_TIME as a backstop (reason 'cap').
 *
 * Measures (per shot, then aggregated):
 *   - foveation error (deg): the mean over the two eyes of the angle between the eye's gaze
 *     and the direction from its pupil to the ball's centre, `FOVEATION_SAMPLE_S` after
 *     firing, or when the shot closes if that is earlier;
 *   - time to foveate (s): the first step after firing at which both eyes are within
 *     `FOVEATED_DEG` of the ball (shots that never get there are counted, not averaged);
 *   - closest approach (m): the least distance between any hand or foot and the ball's centre
 *     during the shot (why a shot is missed: the limb not there in time, or not at all);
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
import { AIM_BOX, SETTLE_S, SPEED_RANGE, drawShot, seededRandom } from './shots';
import { mean, median } from './stats';

/** The cannon's target: at least this share of shots deflected, over this many shots. */
export const CANNON_TARGET = { rate: 0.8, shots: 100 } as const;
/** Backstop on one shot: this long (s) after the sim's own shot timeout (MAX_SHOT_TIME) closes it as 'cap'. */
export const SHOT_CAP_MARGIN_S = 0.05;
/** When the foveation error is sampled (s after firing). */
export const FOVEATION_SAMPLE_S = 0.3;
/** Both eyes within this of the ball (deg) = foveated. */
export const FOVEATED_DEG = 2;

/** One shot's outcome. */
export interface ShotRecord {
  index: number;
  aim: Vec3;
  speed: number;
  yaw: number;
  pitch: number;
  /** The limb that deflected the ball, or null. */
  limb: Limb | null;
  /** 'deflected' or the miss reason (behind | out_of_bounds | rest | timeout | cap). */
  reason: string;
  /** Seconds from firing to the close. */
  duration: number;
  /** The first non-limb part the ball touched (head, torso, stool, floor, …), or null. */
  firstContact: string | null;
  foveationErrorDeg: number;
  /** Seconds from firing until both eyes were within FOVEATED_DEG, or null. */
  timeToFoveate: number | null;
  /** Least hand/foot → ball-centre distance during the shot (m). */
  closestApproach: number;
  /** The limbs the cycle sent toward the ball during the shot. */
  reached: Limb[];
}

/** The figures printed as the last line (the keys docs/api.md lists first). */
export interface EvalResult {
  shots: number;
  deflected: number;
  rate: number;
  by_limb: Record<Limb, number>;
  foveation_error_deg: number;
  time_to_foveate_s: number | null;
  realtime_factor: number;
  scenario: EvalScenario;
  controller: EvalController;
  seed: number;
  by_reason: Record<string, number>;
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

/** One shot on a fresh simulation (module header, steps 1–3). */
async function runShot(
  sim: Simulation,
  cycle: SensorimotorCycle,
  controller: EvalController,
  index: number,
  random: () => number,
  advance: (n: number) => Promise<void>,
): Promise<ShotRecord> {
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
  const shotCap = simConstants().MAX_SHOT_TIME + SHOT_CAP_MARGIN_S;

  let limb: Limb | null = null;
  let reason = '';
  let firstContact: string | null = null;
  let foveationErrorDeg = Number.NaN;
  let timeToFoveate: number | null = null;
  let closestApproach = Infinity;
  const reached = new Set<Limb>();
  while (reason === '') {
    await advance(1);
    stepsSinceFired++;
    const elapsed = stepsSinceFired * sim.dt;
    const ball = sim.ball().pos;
    for (const l of LIMBS) closestApproach = Math.min(closestApproach, distance(sim.endEffector(l), ball));
    if (cycle.reachingLimb !== null) reached.add(cycle.reachingLimb);
    for (const event of sim.takeBallEvents()) {
      if (reason !== '') break;
      if (event.kind === 'contact') {
        if ((LIMBS as readonly string[]).includes(event.part)) {
          limb = event.part as Limb;
          reason = 'deflected';
        } else if (firstContact === null) {
          firstContact = event.part;
        }
      } else {
        reason = event.reason || 'miss';
      }
    }
    if (reason === '' && elapsed >= shotCap) reason = 'cap';
    const misses = EYE_NAMES.map((eye) => gazeMissDeg(sim, eye, ball));
    if (timeToFoveate === null && misses.every((m) => m <= FOVEATED_DEG)) timeToFoveate = elapsed;
    if (Number.isNaN(foveationErrorDeg) && (elapsed >= FOVEATION_SAMPLE_S - 1e-9 || reason !== '')) {
      foveationErrorDeg = (misses[0] + misses[1]) / 2;
    }
  }
  const record: ShotRecord = {
    index,
    aim: draw.aim,
    speed: draw.speed,
    yaw,
    pitch,
    limb,
    reason,
    duration: sim.time - fired,
    firstContact,
    foveationErrorDeg,
    timeToFoveate,
    closestApproach,
    reached: [...reached],
  };
  return record;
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
  const byLimb = Object.fromEntries(LIMBS.map((l) => [l, 0])) as Record<Limb, number>;
  const byReason: Record<string, number> = {};
  const firstContact: Record<string, number> = {};
  const foveated: number[] = [];
  const closest: number[] = [];
  for (const r of records) {
    byReason[r.reason] = (byReason[r.reason] ?? 0) + 1;
    if (r.limb !== null) byLimb[r.limb]++;
    else {
      const part = r.firstContact ?? 'nothing';
      firstContact[part] = (firstContact[part] ?? 0) + 1;
      closest.push(r.closestApproach);
    }
    if (r.timeToFoveate !== null) foveated.push(r.timeToFoveate);
  }
  const deflected = records.length - records.filter((r) => r.limb === null).length;
  const errors = records.map((r) => r.foveationErrorDeg);
  return {
    shots: records.length,
    deflected,
    rate: records.length > 0 ? deflected / records.length : 0,
    by_limb: byLimb,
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
  };
}

/** One line of progress for a shot. */
export function describeShot(r: ShotRecord, done: number, total: number): string {
  const aim = r.aim.map((v) => v.toFixed(2)).join(', ');
  const outcome = r.limb !== null ? `deflected by ${r.limb}` : `missed (${r.reason}${r.firstContact ? `, hit ${r.firstContact}` : ''}; closest limb ${r.closestApproach.toFixed(2)} m)`;
  const fovea = r.timeToFoveate !== null ? `foveated at ${r.timeToFoveate.toFixed(3)} s` : 'never foveated';
  return `shot ${done}/${total}: aim (${aim}) m at ${r.speed.toFixed(2)} m/s → ${outcome} after ${r.duration.toFixed(3)} s; gaze error ${r.foveationErrorDeg.toFixed(1)}°, ${fovea}; reached with ${r.reached.join('+') || 'no limb'}`;
}
