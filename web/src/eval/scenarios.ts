/**
 * The dispatch of `npm run eval`'s scenarios (scripts/eval.mjs): `runEvalScenario` runs one,
 * `runAllEval` the four in turn. Each scenario is in a file of its own, whose header says what
 * it measures: cannon.ts, foveation.ts, neck.ts, reach.ts; the pieces they share in common.ts.
 * Every one runs under one controller (dnn | oracle | none), from a seeded stream (mulberry32
 * from `--seed`; the same draws for every controller), each trial on a fresh Simulation from
 * `newSimulation()` (freed after it): sim.reset() keeps what the user set. `--shots N` is the
 * number of trials of every scenario. The cannon and the reach, under 'dnn' or 'oracle', are
 * run a second time on the same trials under 'none' (the passive, holding body: what it
 * deflects or reaches by itself), and their figures carry that run's as `passive` and the
 * difference as `lift` (rate − passive rate; the cannon's lenient figure its own
 * `lenient.lift`); `passive: false` in the options leaves it out (tests). The foveation and
 * the neck have no such baseline: under 'none' the eyes and the head do not move, so they
 * fail by construction. No DOM, no rendering; Node and the browser alike. This
 * file also re-exports the scenarios' exports, so its importers need not know which file
 * holds what.
 *
 * **all** (`runAllEval`) — the four in turn (cannon, foveation, neck, reach) under one
 * controller and seed, each from its own seeded stream as when run alone, with `ALL_SHOTS`
 * trials (the cannon's 100, its target's count), one count for all or a count per scenario; returns every
 * scenario's figures (the cannon's and the reach's with their passive baseline), its pass
 * against its target (the cannon: the strict rate ≥ `CANNON_TARGET.rate`)
 * and the cannon run's compute per control tick (clock.ts, control_tick).
 *
 * Units: SI (m, s), angles in the JSON in degrees where the key says so.
 */
import type { NetworkSet } from '../models/network_set';
import type { Simulation } from '../sim/simulation';
import { CANNON_TARGET, describeShot, runCannonEval, withCannonPassive, type EvalResult } from './cannon';
import { ALL_SHOTS, type TrialCounts } from './cli';
import type { ControlTickCompute } from './clock';
import { EVAL_SCENARIOS, type EvalController, type EvalScenario, type ScenarioOptions } from './common';
import { FOVEATION_ECCENTRICITY_DEG, FOVEATION_RATE, FOVEATION_SACCADES, FOVEATION_WITHIN_DEG, describeFoveationTrial, runFoveationEval, type FoveationResult } from './foveation';
import { NECK_RMS_DEG, describeNeckTrial, runNeckEval, type NeckResult } from './neck';
import { runFidelityEval, type FidelityResult } from './fidelity';
import { REACH_RATE, REACH_TIME_S, REACH_WITHIN_M, describeReachTrial, runReachEval, withReachPassive, type ReachResult } from './reach';

export { ballInPlainView, segmentDistance, type ScenarioHooks, type ScenarioOptions } from './common';
export * from './deflection';
export * from './fidelity';
export * from './foveation';
export * from './neck';
export * from './reach';
export { quantile, quantiles, type Quantiles } from './stats';

// ---- Dispatch (scripts/eval.mjs) ----

export type ScenarioResult = EvalResult | FoveationResult | NeckResult | ReachResult | FidelityResult;

/** The scenarios that get the passive baseline (module header). */
export const PASSIVE_SCENARIOS = ['cannon', 'reach'] as const satisfies readonly EvalScenario[];

/** Whether `scenario` under `options` gets the passive run (module header). */
export function wantsPassive(scenario: EvalScenario, options: Pick<ScenarioOptions, 'controller' | 'passive'>): boolean {
  return (PASSIVE_SCENARIOS as readonly string[]).includes(scenario) && options.controller !== 'none' && options.passive !== false;
}

/**
 * Run `scenario` under `options` and return its figures, with the passive baseline where it
 * applies (module header); `onProgress` gets one line per shot or trial (the passive run's
 * prefixed 'passive: ').
 */
export async function runEvalScenario(
  scenario: EvalScenario | 'fidelity',
  newSimulation: () => Promise<Simulation>,
  networks: NetworkSet | null,
  options: ScenarioOptions,
  onProgress: (line: string) => void = () => {},
): Promise<ScenarioResult> {
  if (scenario === 'fidelity') return runFidelityEval(newSimulation, networks, options, { onTrial: (line, done, total) => onProgress(`${done}/${total} ${line}`) });
  const result = await runOne(scenario, newSimulation, networks, options, onProgress);
  if (!wantsPassive(scenario, options)) return result;
  onProgress(`passive: the same ${options.shots} trials under 'none'`);
  const passive = await runOne(scenario, newSimulation, null, { ...options, controller: 'none' }, (line) => onProgress(`passive: ${line}`));
  return scenario === 'cannon' ? withCannonPassive(result as EvalResult, passive as EvalResult) : withReachPassive(result as ReachResult, passive as ReachResult);
}

/** One run of `scenario` under `options.controller`, no baseline. */
async function runOne(
  scenario: EvalScenario,
  newSimulation: () => Promise<Simulation>,
  networks: NetworkSet | null,
  options: ScenarioOptions,
  onProgress: (line: string) => void,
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

/** The time the passive run of a result took (0 without one). */
function passiveSeconds(result: ScenarioResult): { wall: number; cpu: number } {
  const passive = 'passive' in result ? result.passive : null;
  return passive ? { wall: passive.wall_s, cpu: passive.cpu_s } : { wall: 0, cpu: 0 };
}

// ---- All four (scripts/eval.mjs --scenario all) ----

export interface AllOptions extends Omit<ScenarioOptions, 'shots'> {
  /** One trial count for every scenario, a count per scenario (the others ALL_SHOTS), or null: each scenario's ALL_SHOTS. */
  shots: TrialCounts | null;
}

export interface AllResult {
  scenario: 'all';
  controller: EvalController;
  seed: number;
  /** Trials run per scenario. */
  trials: Record<EvalScenario, number>;
  /** Each scenario against its target (the cannon: its strict rate). */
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
  /** Wall and CPU seconds of the four runs together, the passive runs included. */
  wall_s: number;
  cpu_s: number;
}

/** Trials per scenario under 'all': `shots` for every one, its count per scenario, or null: ALL_SHOTS. */
export function allTrials(shots: TrialCounts | null): Record<EvalScenario, number> {
  const count = (s: EvalScenario) => (typeof shots === 'number' ? shots : (shots?.[s] ?? ALL_SHOTS[s]));
  return Object.fromEntries(EVAL_SCENARIOS.map((s) => [s, count(s)])) as Record<EvalScenario, number>;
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
    const extra = passiveSeconds(result);
    wall += result.wall_s + extra.wall;
    cpu += result.cpu_s + extra.cpu;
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
