/**
 * The closed-loop evaluation behind `npm run eval` (API.md "Command line"): the command line
 * of every scenario, and the `cannon` scenario: cannon shots at the seated human, the
 * sensorimotor cycle (sensorimotor_cycle.ts, the same module the page runs) in control, no
 * rendering. The `foveation`, `neck` and `reach` scenarios are in eval_foveation.ts,
 * eval_neck.ts and eval_reach.ts, the dispatch in eval_scenarios.ts. Node-compatible, no
 * DOM: the caller gives it a Simulation and, for 'dnn', the loaded networks (scripts/eval.mjs
 * reads both from disk).
 *
 * One shot, independent of the others:
 *   1. a fresh Simulation from `newSimulation()` (a few ms once the wasm is loaded), not a
 *      reset: sim.reset() keeps by design what the user set (the head and limb targets,
 *      activations, reflex settings; before commit e9140a3 also the oracle's IK seeds), and any
 *      of it would make a shot's outcome depend on the shots before it;
 *      then `restInHoldingPose` (arms hanging, every group holding that pose), the
 *      ball hidden (radius 0), the controller chosen (`cycle.setMode`), then `SETTLE_S` of
 *      control with no ball so the body is in the controller's own posture when the shot comes;
 *   2. an aim point and a speed drawn from the seeded stream (below), `aimCannonAt` then
 *      `fireCannon` (the ball gets the default radius, 0.1 m);
 *   3. the cycle advances one physics step at a time until the shot closes: the first ball
 *      contact with an arm or a leg (deflected, by that limb), or the sim's `miss` event
 *      (behind / out_of_bounds / rest / timeout; the sim closes every shot within 3 s), or
 *      `SHOT_CAP_S` after firing as a backstop (reason 'cap').
 *
 * The shot distribution (seeded, mulberry32 from `--seed`, the same sequence for every
 * controller): the aim point is uniform over the box x ∈ [−0.4, 0.4] m (the human's right …
 * left), y ∈ [0.3, 1.4] m (shins … top of the head), at z = 0.45 m (the knees' plane, about
 * the front of the hands' and feet's reach: shoulders at y = 1.0 m and hips at y = 0.52 m
 * stand at z ≈ 0); the speed is uniform in [6, 8] m/s. (Below ≈ 5.7 m/s the cannon, 3.5 m
 * away, cannot reach the upper box on the flat trajectory; a draw it cannot reach is
 * replaced by the next one.) The ball keeps flying past the aim point toward the body, so
 * the box says where shots cross the reach of the limbs, not where they are stopped.
 *
 * Measures (per shot, then aggregated):
 *   - foveation error (deg): the mean over the two eyes of the angle between the eye's gaze
 *     and the direction from its pupil to the ball's centre, `FOVEATION_SAMPLE_S` after
 *     firing, or when the shot closes if that is earlier;
 *   - time to foveate (s): the first step after firing at which both eyes are within
 *     `FOVEATED_DEG` of the ball (shots that never get there are counted, not averaged);
 *   - closest approach (m): the least distance between any hand or foot and the ball's centre
 *     during the shot (why a shot was missed: the limb not there in time, or not at all);
 *   - realtime_factor: simulated seconds over wall seconds spent in `cycle.advance` (the
 *     closed loop itself; the runner's own measurements are excluded), and
 *     realtime_factor_total over the whole run, measurements and resets included, and
 *     realtime_factor_cpu: simulated seconds over the process's CPU seconds in `cycle.advance`
 *     (what one dedicated core would give: on shared cores the wall-clock figures fall with
 *     other load, this one does not; onnxruntime runs one thread in Node); cpu_s is the
 *     process's CPU time for the whole run;
 *   - control_tick: the compute of one control tick, measured directly in the closed loop.
 *     After firing the cycle advances one physics step per call; a step that carries a control
 *     tick (the cycle's report changed) costs the tick plus the step, every other step the
 *     step alone, so cpu_ms_per_tick = mean CPU ms of the steps with a tick − mean CPU ms of
 *     the steps without (wall_ms_per_tick the same on the wall clock). That counts all of a
 *     tick wherever it runs — under 'dnn' the two retinas' raycast and the 15 networks in
 *     onnxruntime; under 'oracle' the TypeScript targets and the Rust oracle (IK, inverse
 *     dynamics, the muscle QP), which runs inside the first physics step of the tick — and
 *     nothing of the per-step physics (muscles, reflex, dynamics, ball), given apart as
 *     cpu_ms_per_physics_step. The settling before each shot (several steps per call) is not
 *     counted. Under 'none' there are no ticks (null figures).
 *
 * `--scenario all` runs the four scenarios in turn (eval_scenarios.ts `runAllEval`), with
 * `ALL_SHOTS` trials each unless `--shots` gives one count for all; the cannon's target is
 * judged over 100 shots (`CANNON_TARGET`).
 */
import { restInHoldingPose } from '../scenes/holding_pose';
import { EYE_NAMES, LIMBS, type Limb, type Simulation } from '../sim/simulation';
import type { NetworkSet } from './network_set';
import { LIMB_PERCEPTION_SOURCES, type LimbPerceptionSource } from './limb_perception';
import { SensorimotorCycle, type CycleMode, type CycleOptions } from './sensorimotor_cycle';
import { angleToPoint } from '../sim/gaze';
import { AIM_BOX, SPEED_RANGE, drawShot, seededRandom } from './eval_shots';
import { distance } from './vec3';

// The shot stream lives in eval_shots.ts (no wasm: a Playwright spec fires the same shots).
export { AIM_BOX, SPEED_RANGE, drawShot, seededRandom };

type Vec3 = [number, number, number];

export const EVAL_SCENARIOS = ['cannon', 'foveation', 'neck', 'reach'] as const;
export type EvalScenario = (typeof EVAL_SCENARIOS)[number];
/** What `--scenario` takes: one scenario, or 'all' of them in turn. */
export const EVAL_SCENARIO_CHOICES = [...EVAL_SCENARIOS, 'all'] as const;
export type EvalScenarioChoice = (typeof EVAL_SCENARIO_CHOICES)[number];
/** `--shots` when the command line gives none: shots, placements or trials (a neck trial is 10 s). */
export const DEFAULT_SHOTS: Record<EvalScenario, number> = { cannon: 20, foveation: 100, neck: 5, reach: 20 };
/** The cannon's target: at least this share of shots deflected, over this many shots. */
export const CANNON_TARGET = { rate: 0.8, shots: 100 } as const;
/** Trials per scenario under `--scenario all` without `--shots`: the defaults, the cannon at its target's 100 shots. */
export const ALL_SHOTS: Record<EvalScenario, number> = { ...DEFAULT_SHOTS, cannon: CANNON_TARGET.shots };
/** 'none' is an extra baseline: what the passive, holding body deflects by itself. */
export const EVAL_CONTROLLERS = ['dnn', 'oracle', 'none'] as const;
export type EvalController = (typeof EVAL_CONTROLLERS)[number];

/** Control with no ball before each shot (s). */
export const SETTLE_S = 0.2;
/** Backstop on one shot (s after firing); the sim's own timeout is 3 s. */
export const SHOT_CAP_S = 3.05;
/** When the foveation error is sampled (s after firing). */
export const FOVEATION_SAMPLE_S = 0.3;
/** Both eyes within this of the ball (deg) = foveated. */
export const FOVEATED_DEG = 2;
/** Most shots accepted on the command line. */
export const MAX_SHOTS = 100_000;

export interface EvalArgs {
  scenario: EvalScenarioChoice;
  /** Trials of the scenario (its DEFAULT_SHOTS when not given); under 'all' the one count for every scenario, or null: ALL_SHOTS. */
  shots: number | null;
  seed: number;
  controller: EvalController;
  /** Models directory (for 'dnn'). */
  models: string;
  /** Also write the JSON object to this file (undefined: stdout only). */
  out?: string;
  /** Where the DNN's end effector → ball vectors come from: 'nets' (the product) or a diagnostic (sensorimotor_cycle.ts). */
  limbPerception: LimbPerceptionSource;
  help: boolean;
}

export const EVAL_DEFAULTS: Omit<EvalArgs, 'help'> = { scenario: 'cannon', shots: DEFAULT_SHOTS.cannon, seed: 1, controller: 'dnn', models: 'public/models', limbPerception: 'nets' };

export const EVAL_USAGE = `usage: npm run eval -- [--scenario cannon|foveation|neck|reach|all] [--shots N] [--seed S] [--controller dnn|oracle|none] [--models DIR] [--out FILE] [--limb-perception nets|nets-per-limb|truth|vergence]
  --scenario    cannon (default): cannon shots to deflect; foveation: a static ball within 60° of the gaze,
                two saccades; neck: the head follows a slowly moving ball for 10 s; reach: a hand to a
                static ball in front of the chest within 1 s (web/src/control/eval_*.ts);
                all: the four in turn, each against its target, with the compute per control tick
  --shots       number of trials, an integer in 1…${MAX_SHOTS}: cannon shots, foveation placements, neck or
                reach trials (default ${DEFAULT_SHOTS.cannon} shots, ${DEFAULT_SHOTS.foveation} placements, ${DEFAULT_SHOTS.neck} neck trials, ${DEFAULT_SHOTS.reach} reach trials;
                under all: every scenario's count, default ${ALL_SHOTS.cannon} shots and the others as above)
  --seed        seed of the trial sequence, an integer in 0…4294967295 (default ${EVAL_DEFAULTS.seed})
  --controller  dnn (the 15 networks, default), oracle (the IK/ID/QP solver), none (passive baseline)
  --models      directory with manifest.json and the 15 .onnx files (default ${EVAL_DEFAULTS.models})
  --out         also write the JSON object to FILE, e.g. public/models/closed_loop_dnn.json for the model
                card (python -m training card); relative paths are from the repository root
  --limb-perception  where the DNN's end effector → ball vectors come from: nets (the limb-perception
                networks, the limbs agreeing on one ball, default); nets-per-limb (each limb its own nets'
                vector, as in the thesis), truth (the simulator's ball: what perfect perception would give) or
                vergence (where the two gaze lines meet), diagnostics only, with --controller dnn; the
                JSON says which (limb_perception), and the model card takes only nets
Prints progress on stderr and one JSON object last on stdout: scenario, controller, seed and the figures
(foveation, neck and reach add pass and thresholds; all adds the command line, the date, the models'
config and manifest sha256, each scenario's figures and pass, and compute_per_control_tick).`;

/** A bad command line; the message names the bad value. */
export class EvalArgumentError extends Error {
  override name = 'EvalArgumentError';
}

/** Parse the eval command line (the arguments after `--`): `--key value` or `--key=value`. Pure; throws EvalArgumentError. */
export function parseEvalArgs(argv: readonly string[]): EvalArgs {
  const args: EvalArgs = { ...EVAL_DEFAULTS, help: false };
  let shotsGiven = false;
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--help' || arg === '-h') {
      args.help = true;
      continue;
    }
    const match = /^--(scenario|shots|seed|controller|models|out|limb-perception)(?:=(.*))?$/s.exec(arg);
    if (match === null) {
      throw new EvalArgumentError(`unknown argument '${arg}' (expected --scenario, --shots, --seed, --controller, --models, --out, --limb-perception or --help)`);
    }
    const key = match[1];
    let value = match[2];
    if (value === undefined) {
      if (i + 1 >= argv.length) throw new EvalArgumentError(`--${key} needs a value`);
      value = argv[++i];
    }
    switch (key) {
      case 'scenario':
        if (!(EVAL_SCENARIO_CHOICES as readonly string[]).includes(value)) {
          throw new EvalArgumentError(`unknown scenario '${value}' (expected one of ${EVAL_SCENARIO_CHOICES.join(', ')})`);
        }
        args.scenario = value as EvalScenarioChoice;
        break;
      case 'shots':
        args.shots = integerArg('--shots', value, 1, MAX_SHOTS);
        shotsGiven = true;
        break;
      case 'seed':
        args.seed = integerArg('--seed', value, 0, 2 ** 32 - 1);
        break;
      case 'controller':
        if (!(EVAL_CONTROLLERS as readonly string[]).includes(value)) {
          throw new EvalArgumentError(`unknown controller '${value}' (expected one of ${EVAL_CONTROLLERS.join(', ')})`);
        }
        args.controller = value as EvalController;
        break;
      case 'models':
        if (value === '') throw new EvalArgumentError("--models needs a directory, got ''");
        args.models = value;
        break;
      case 'out':
        if (value === '') throw new EvalArgumentError("--out needs a file, got ''");
        args.out = value;
        break;
      case 'limb-perception':
        if (!(LIMB_PERCEPTION_SOURCES as readonly string[]).includes(value)) {
          throw new EvalArgumentError(`unknown --limb-perception '${value}' (expected one of ${LIMB_PERCEPTION_SOURCES.join(', ')})`);
        }
        args.limbPerception = value as LimbPerceptionSource;
        break;
    }
  }
  if (args.limbPerception !== 'nets' && args.controller !== 'dnn') {
    throw new EvalArgumentError(`--limb-perception ${args.limbPerception} replaces the DNN's limb perception: it needs --controller dnn, got '${args.controller}'`);
  }
  if (!shotsGiven) args.shots = args.scenario === 'all' ? null : DEFAULT_SHOTS[args.scenario];
  return args;
}

function integerArg(flag: string, value: string, min: number, max: number): number {
  const n = /^\s*[+-]?\d+\s*$/.test(value) ? Number(value) : Number.NaN;
  if (!(Number.isSafeInteger(n) && n >= min && n <= max)) {
    throw new EvalArgumentError(`${flag} must be an integer in ${min}…${max}, got '${value}'`);
  }
  return n;
}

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

/** The figures printed as the last line (API.md keys first). */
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
  /** Compute per control tick (module header); null figures where nothing was measured. */
  control_tick: ControlTickCompute;
}

/** The compute of one control tick, measured in the closed loop (module header, control_tick). */
export interface ControlTickCompute {
  method: string;
  /** Control ticks per simulated second (1 / (periodSteps · dt)). */
  control_rate_hz: number;
  /** Single-step advances measured: with a tick, and without. */
  steps_with_tick: number;
  steps_without_tick: number;
  /** Mean CPU ms of a step with a tick − that of a step without (null: none measured). */
  cpu_ms_per_tick: number | null;
  /** The same on the wall clock. */
  wall_ms_per_tick: number | null;
  /** Mean CPU ms of a physics step without a tick. */
  cpu_ms_per_physics_step: number | null;
  wall_ms_per_physics_step: number | null;
}

export const CONTROL_TICK_METHOD =
  'direct: after firing, one physics step per cycle.advance call; mean CPU (wall) ms of the steps that carry a control tick minus that of the steps that do not, ' +
  'so the whole tick is counted (dnn: raycast + 15 networks; oracle: TS targets + the Rust IK/ID/QP inside the step) and the per-step physics is not; process.cpuUsage (user + system)';

/** Sums of single-step CPU and wall time, split by whether the step carried a control tick. */
export class TickTimer {
  private readonly sums = { tick: { n: 0, cpu: 0, wall: 0 }, plain: { n: 0, cpu: 0, wall: 0 } };
  controlRateHz = Number.NaN;

  /** One single-step advance: its CPU seconds, wall ms and whether a tick ran in it. */
  add(tick: boolean, cpuS: number, wallMs: number): void {
    const s = tick ? this.sums.tick : this.sums.plain;
    s.n++;
    s.cpu += cpuS * 1000;
    s.wall += wallMs;
  }

  figures(): ControlTickCompute {
    const { tick, plain } = this.sums;
    const meanOf = (s: { n: number }, total: number) => (s.n > 0 && Number.isFinite(total) ? total / s.n : null);
    const diff = (a: number | null, b: number | null) => (a !== null && b !== null ? a - b : null);
    const plainCpu = meanOf(plain, plain.cpu);
    const plainWall = meanOf(plain, plain.wall);
    return {
      method: CONTROL_TICK_METHOD,
      control_rate_hz: this.controlRateHz,
      steps_with_tick: tick.n,
      steps_without_tick: plain.n,
      cpu_ms_per_tick: diff(meanOf(tick, tick.cpu), plainCpu),
      wall_ms_per_tick: diff(meanOf(tick, tick.wall), plainWall),
      cpu_ms_per_physics_step: plainCpu,
      wall_ms_per_physics_step: plainWall,
    };
  }
}

export interface EvalHooks {
  /** Called after every shot (progress). */
  onShot?: (shot: ShotRecord, done: number, total: number) => void;
  /** Wall clock in ms (default performance.now). */
  now?: () => number;
  /** CPU seconds this process has used (default Node's process.cpuUsage, user + system; NaN elsewhere). */
  cpuSeconds?: () => number;
}

/** CPU seconds this process has used (user + system; NaN outside Node). */
export function processCpuSeconds(): number {
  if (typeof process === 'undefined' || typeof process.cpuUsage !== 'function') return Number.NaN;
  const { user, system } = process.cpuUsage();
  return (user + system) / 1e6;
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
    if (reason === '' && elapsed >= SHOT_CAP_S) reason = 'cap';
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

/** Angle (deg) between an eye's gaze and the direction from its pupil to p. */
export function gazeMissDeg(sim: Simulation, eye: string, p: readonly number[]): number {
  return ((angleToPoint(sim.pupil(eye), sim.gaze(eye), p) ?? 0) * 180) / Math.PI;
}


/** Arithmetic mean; NaN for no values. */
export function mean(values: readonly number[]): number {
  return values.length > 0 ? values.reduce((s, v) => s + v, 0) / values.length : Number.NaN;
}

/** Median (the mean of the middle two for an even count); NaN for no values. */
export function median(values: readonly number[]): number {
  if (values.length === 0) return Number.NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}
