/**
 * The command line of `npm run eval` (scripts/eval.mjs; docs/api.md): every scenario's flags,
 * their defaults and their checks. `parseEvalArgs` is pure and throws EvalArgumentError
 * naming the bad value; scripts/eval.mjs prints it with EVAL_USAGE.
 */
import { LIMB_PERCEPTION_SOURCES, type LimbPerceptionSource } from '../cycle/limb_perception';
import { CANNON_TARGET } from './cannon';
import { EVAL_CONTROLLERS, EVAL_SCENARIOS, type EvalController, type EvalScenario } from './common';

/** What `--scenario` takes: one scenario, or 'all' of them in turn. */
export const EVAL_SCENARIO_CHOICES = [...EVAL_SCENARIOS, 'all'] as const;
export type EvalScenarioChoice = (typeof EVAL_SCENARIO_CHOICES)[number];
/** `--shots` when the command line gives none: shots, placements or trials (a neck trial is 10 s). */
export const DEFAULT_SHOTS: Record<EvalScenario, number> = { cannon: 20, foveation: 100, neck: 5, reach: 20 };
/** Trials per scenario under `--scenario all` without `--shots`: the defaults, the cannon at its target's 100 shots. */
export const ALL_SHOTS: Record<EvalScenario, number> = { ...DEFAULT_SHOTS, cannon: CANNON_TARGET.shots };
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
                static ball in front of the chest within 1 s (web/src/eval/*.ts);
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
Prints progress on stderr and one JSON object last on stdout: where it came from (the command line and
its options, the date, the commit, the sources' sha256, the models' config and manifest sha256), then
scenario, controller, seed and the figures (foveation, neck and reach add pass and thresholds; all adds
each scenario's figures and pass, and compute_per_control_tick). The cannon counts deflections by the
strict rule (first touched by a hand, forearm, foot or shank, and no torso, neck or head after it;
lenient: any arm or leg touch before a miss), and the cannon and reach under dnn or oracle carry the
passive body's figures on the same trials (controller none) and the lift over them.`;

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
