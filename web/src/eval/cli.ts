/**
 * The command line of `npm run eval` (scripts/eval.mjs; docs/api.md): every scenario's flags,
 * their defaults and their checks. `parseEvalArgs` is pure and throws EvalArgumentError
 * naming the bad value; scripts/eval.mjs prints it with EVAL_USAGE.
 */
import { LIMB_PERCEPTION_SOURCES, type LimbPerceptionSource } from '../cycle/limb_perception';
import { ABLATE_ALL, ABLATION_NAMES, parseAblations, type AblationName } from './ablations';
import { CANNON_TARGET } from './cannon';
import { EVAL_CONTROLLERS, EVAL_SCENARIOS, type EvalController, type EvalScenario } from './common';
import { EYE_MOTIONS, type EyeMotion } from '../sim/sim_types';

/** What `--scenario` takes: one scenario, 'all' of them in turn, or the fidelity report (fidelity.ts; not in 'all'). */
export const EVAL_SCENARIO_CHOICES = [...EVAL_SCENARIOS, 'all', 'fidelity'] as const;
export type EvalScenarioChoice = (typeof EVAL_SCENARIO_CHOICES)[number];
/** `--shots` when the command line gives none: shots, placements or trials (a neck trial is 10 s). */
export const DEFAULT_SHOTS: Record<EvalScenario, number> = { cannon: 20, foveation: 100, neck: 5, reach: 20 };
/** Trials per scenario under `--scenario all` without `--shots`: the defaults, the cannon at its target's 100 shots. */
export const ALL_SHOTS: Record<EvalScenario, number> = { ...DEFAULT_SHOTS, cannon: CANNON_TARGET.shots };
/** `--shots` of the fidelity scenario when none is given: saccade trials per amplitude, and reaches. */
export const FIDELITY_SHOTS = 5;
/** Longest `--visual-latency` accepted (ms): the cycle's MAX_VISUAL_LATENCY_S. */
export const MAX_VISUAL_LATENCY_MS = 1000;
/** Most shots accepted on the command line. */
export const MAX_SHOTS = 100_000;
/**
 * The seed protocol (docs/evaluation.md): the development seeds are for tuning; the test seeds
 * are reported and never used to choose a constant, a threshold or a training range.
 * `--seeds dev` and `--seeds test` name them.
 */
export const DEV_SEEDS: readonly number[] = [1, 2, 3, 4, 5];
export const TEST_SEEDS: readonly number[] = [101, 102, 103, 104, 105, 106, 107, 108, 109, 110];
/** Most seeds one `--seeds` run takes. */
export const MAX_SEEDS = 1000;
/** Trials per scenario of a `--scenario all` run: one count for every scenario, or a count per scenario. */
export type TrialCounts = number | Partial<Record<EvalScenario, number>>;

export interface EvalArgs {
  scenario: EvalScenarioChoice;
  /**
   * Trials of the scenario (its DEFAULT_SHOTS when not given); under 'all' one count for every
   * scenario, a count per scenario (`--shots cannon=30,reach=10`; the others ALL_SHOTS), or null: ALL_SHOTS.
   */
  shots: TrialCounts | null;
  seed: number;
  /** `--seeds`: the seeds run one after another into one record (`seed` is the first), or null: `seed` alone. */
  seeds: number[] | null;
  /** `--ablate`: the stages of the DNN's cycle switched off (eval/ablations.ts), [] for none. */
  ablate: AblationName[];
  controller: EvalController;
  /** Models directory (for 'dnn'). */
  models: string;
  /** Also write the JSON object to this file (undefined: stdout only). */
  out?: string;
  /** Where the DNN's end effector → ball vectors come from: 'nets' (the product) or a diagnostic (sensorimotor_cycle.ts). */
  limbPerception: LimbPerceptionSource;
  /** `--eye`: the simulator's eye motion on every trial's sim (Simulation.setEyeMotion). */
  eye: EyeMotion;
  /** `--visual-latency` (ms, integer ≥ 0): the DNN cycle's visualLatencyS, in ms. */
  visualLatencyMs: number;
  help: boolean;
}

export const EVAL_DEFAULTS: Omit<EvalArgs, 'help'> = {
  scenario: 'cannon',
  shots: DEFAULT_SHOTS.cannon,
  seed: 1,
  seeds: null,
  ablate: [],
  controller: 'dnn',
  models: 'public/models',
  limbPerception: 'nets',
  eye: 'thesis',
  visualLatencyMs: 0,
};

export const EVAL_USAGE = `usage: npm run eval -- [--scenario cannon|foveation|neck|reach|all|fidelity] [--shots N|SCENARIO=N,…] [--seed S | --seeds LIST]
                       [--controller dnn|oracle|none] [--ablate NAME[,NAME…]] [--models DIR] [--out FILE]
                       [--limb-perception nets|nets-per-limb|truth|vergence] [--eye thesis|main_sequence] [--visual-latency MS]
  --scenario    cannon (default): cannon shots to deflect; foveation: a static ball within 60° of the gaze,
                two saccades; neck: the head follows a slowly moving ball for 10 s; reach: a hand to a
                static ball in front of the chest within 1 s (web/src/eval/*.ts);
                all: the four in turn, each against its target, with the compute per control tick;
                fidelity: saccades, pursuit, the head's lag and reach profiles against human data
                (web/src/eval/fidelity.ts; --shots: saccade trials per amplitude and reaches, default ${FIDELITY_SHOTS})
  --shots       number of trials, an integer in 1…${MAX_SHOTS}: cannon shots, foveation placements, neck or
                reach trials (default ${DEFAULT_SHOTS.cannon} shots, ${DEFAULT_SHOTS.foveation} placements, ${DEFAULT_SHOTS.neck} neck trials, ${DEFAULT_SHOTS.reach} reach trials;
                under all: every scenario's count, default ${ALL_SHOTS.cannon} shots and the others as above; or a count
                per scenario, e.g. cannon=30,foveation=50,neck=2,reach=10, the others at their default)
  --seed        seed of the trial sequence, an integer in 0…4294967295 (default ${EVAL_DEFAULTS.seed})
  --seeds       several seeds one after another into one record (per_seed, each as one --seed run gives it):
                dev (${DEV_SEEDS.join(', ')}: for tuning), test (${TEST_SEEDS[0]}–${TEST_SEEDS[TEST_SEEDS.length - 1]}: reported only, never tuned on), A-B or a
                comma-separated list; not with --seed
  --ablate      switch off stages of the DNN's cycle that go beyond the thesis (web/src/eval/ablations.ts):
                ${ABLATE_ALL} (every one: the thesis's own loop) or a comma-separated list of
                ${ABLATION_NAMES.join(', ')}; with --controller dnn; leaves out the passive run
  --controller  dnn (the 15 networks, default), oracle (the IK/ID/QP solver), none (passive baseline)
  --models      directory with manifest.json and the 15 .onnx files (default ${EVAL_DEFAULTS.models})
  --out         also write the JSON object to FILE, e.g. public/models/closed_loop_dnn.json for the model
                card (python -m training card); relative paths are from the repository root
  --limb-perception  where the DNN's end effector → ball vectors come from: nets (the limb-perception
                networks, the limbs agreeing on one ball, default); nets-per-limb (each limb its own nets'
                vector, as in the thesis), truth (the simulator's ball: what perfect perception would give) or
                vergence (where the two gaze lines meet), diagnostics only, with --controller dnn; the
                JSON says which (limb_perception), and the model card takes only nets
  --eye         how the simulator's eyes move: thesis (constant 900°/s, default) or main_sequence (saccades of
                human duration and peak speed, sim-wasm/src/retina/saccade.rs)
  --visual-latency  the DNN's visual latency in ms, an integer in 0…${MAX_VISUAL_LATENCY_MS} (default 0): its nets see the
                retinas of that long ago (web/src/cycle/visual_delay.ts); with --controller dnn
Prints progress on stderr and one JSON object last on stdout: where it came from (the command line and
its options, the date, the commit, the sources' sha256, the models' config and manifest sha256), then
scenario, controller, seed and the figures (foveation, neck and reach add pass and thresholds; all adds
each scenario's figures and pass, and compute_per_control_tick). The cannon counts deflections by the
strict rule (first touched by a hand, forearm, foot or shank, and no torso, neck or head after it;
lenient: any arm or leg touch before a miss), and the cannon and reach under dnn or oracle carry the
passive body's figures on the same trials (controller none) and the lift over them. With --seeds the
record holds seeds and per_seed (each seed's figures as one --seed run gives them), and stderr ends with the
seeds pooled; with --ablate it names the stages switched off (ablate, ablations).`;

/** A bad command line; the message names the bad value. */
export class EvalArgumentError extends Error {
  override name = 'EvalArgumentError';
}

/** Parse the eval command line (the arguments after `--`): `--key value` or `--key=value`. Pure; throws EvalArgumentError. */
export function parseEvalArgs(argv: readonly string[]): EvalArgs {
  const args: EvalArgs = { ...EVAL_DEFAULTS, help: false };
  let shotsGiven = false;
  let seedGiven = false;
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    if (arg === '--help' || arg === '-h') {
      args.help = true;
      continue;
    }
    const match = /^--(scenario|shots|seeds|seed|controller|ablate|models|out|limb-perception|eye|visual-latency)(?:=(.*))?$/s.exec(arg);
    if (match === null) {
      throw new EvalArgumentError(
        `unknown argument '${arg}' (expected --scenario, --shots, --seed, --seeds, --controller, --ablate, --models, --out, --limb-perception, --eye, --visual-latency or --help)`,
      );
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
        args.shots = value.includes('=') ? shotsPerScenario(value) : integerArg('--shots', value, 1, MAX_SHOTS);
        shotsGiven = true;
        break;
      case 'seed':
        args.seed = integerArg('--seed', value, 0, 2 ** 32 - 1);
        seedGiven = true;
        break;
      case 'seeds':
        args.seeds = seedList(value);
        break;
      case 'ablate':
        try {
          args.ablate = parseAblations(value);
        } catch (error) {
          throw new EvalArgumentError(`--ablate: ${(error as Error).message}`);
        }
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
      case 'eye':
        if (!(EYE_MOTIONS as readonly string[]).includes(value)) {
          throw new EvalArgumentError(`unknown --eye '${value}' (expected one of ${EYE_MOTIONS.join(', ')})`);
        }
        args.eye = value as EyeMotion;
        break;
      case 'visual-latency':
        args.visualLatencyMs = integerArg('--visual-latency (ms)', value, 0, MAX_VISUAL_LATENCY_MS);
        break;
    }
  }
  if (args.visualLatencyMs > 0 && args.controller !== 'dnn') {
    throw new EvalArgumentError(`--visual-latency delays what the DNN's nets see: it needs --controller dnn, got '${args.controller}'`);
  }
  if (args.scenario === 'fidelity' && args.controller === 'none') {
    throw new EvalArgumentError("--scenario fidelity measures how the eyes, head and arms move: it needs --controller dnn or oracle, got 'none'");
  }
  if (args.limbPerception !== 'nets' && args.controller !== 'dnn') {
    throw new EvalArgumentError(`--limb-perception ${args.limbPerception} replaces the DNN's limb perception: it needs --controller dnn, got '${args.controller}'`);
  }
  if (args.seeds !== null) {
    if (seedGiven) throw new EvalArgumentError('--seed and --seeds both given: use one');
    args.seed = args.seeds[0];
  }
  if (args.ablate.length > 0) {
    if (args.controller !== 'dnn') throw new EvalArgumentError(`--ablate switches off stages of the DNN's cycle: it needs --controller dnn, got '${args.controller}'`);
    if (args.ablate.includes('consensus') && args.limbPerception !== 'nets') {
      throw new EvalArgumentError(`--ablate consensus sets the limb perception itself: not with --limb-perception ${args.limbPerception}`);
    }
  }
  if (args.scenario === 'fidelity' && args.ablate.length > 0) throw new EvalArgumentError('--ablate is for the cannon, foveation, neck and reach scenarios, not fidelity');
  if (typeof args.shots === 'object' && args.shots !== null && args.scenario !== 'all') {
    throw new EvalArgumentError(`--shots with a count per scenario needs --scenario all, got '${args.scenario}' (give one count: --shots N)`);
  }
  if (!shotsGiven) args.shots = args.scenario === 'all' ? null : args.scenario === 'fidelity' ? FIDELITY_SHOTS : DEFAULT_SHOTS[args.scenario];
  return args;
}

/** `cannon=30,reach=10`: a count per scenario, each scenario once. */
function shotsPerScenario(value: string): Partial<Record<EvalScenario, number>> {
  const counts: Partial<Record<EvalScenario, number>> = {};
  for (const part of value.split(',')) {
    const [name, count, ...rest] = part.split('=');
    if (!(EVAL_SCENARIOS as readonly string[]).includes(name) || count === undefined || rest.length > 0) {
      throw new EvalArgumentError(`--shots '${value}': '${part}' is not SCENARIO=N with a scenario of ${EVAL_SCENARIOS.join(', ')}`);
    }
    if (counts[name as EvalScenario] !== undefined) throw new EvalArgumentError(`--shots '${value}': ${name} is given twice`);
    counts[name as EvalScenario] = integerArg(`--shots ${name}`, count, 1, MAX_SHOTS);
  }
  return counts;
}

/** `dev`, `test`, `A-B` or `a,b,c`: distinct seeds, in the order given. */
function seedList(value: string): number[] {
  if (value === 'dev') return [...DEV_SEEDS];
  if (value === 'test') return [...TEST_SEEDS];
  const range = /^\s*(\d+)\s*-\s*(\d+)\s*$/.exec(value);
  let seeds: number[];
  if (range !== null) {
    const [a, b] = [integerArg('--seeds', range[1], 0, 2 ** 32 - 1), integerArg('--seeds', range[2], 0, 2 ** 32 - 1)];
    if (b < a) throw new EvalArgumentError(`--seeds '${value}': the range ends before it starts`);
    if (b - a + 1 > MAX_SEEDS) throw new EvalArgumentError(`--seeds '${value}': more than ${MAX_SEEDS} seeds`);
    seeds = Array.from({ length: b - a + 1 }, (_, i) => a + i);
  } else {
    seeds = value.split(',').map((part) => integerArg('--seeds', part, 0, 2 ** 32 - 1));
    if (seeds.length > MAX_SEEDS) throw new EvalArgumentError(`--seeds '${value}': more than ${MAX_SEEDS} seeds`);
    const twice = seeds.find((seed, i) => seeds.indexOf(seed) !== i);
    if (twice !== undefined) throw new EvalArgumentError(`--seeds '${value}': seed ${twice} is given twice`);
  }
  return seeds;
}

function integerArg(flag: string, value: string, min: number, max: number): number {
  const n = /^\s*[+-]?\d+\s*$/.test(value) ? Number(value) : Number.NaN;
  if (!(Number.isSafeInteger(n) && n >= min && n <= max)) {
    throw new EvalArgumentError(`${flag} must be an integer in ${min}…${max}, got '${value}'`);
  }
  return n;
}
