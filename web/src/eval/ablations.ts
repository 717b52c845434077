/**
 * The ablations of `npm run eval -- --ablate NAME[,NAME]` (docs/evaluation.md): each switches
 * off one hand-written stage of the DNN's cycle that goes beyond the thesis
 * (docs/controllers.md, "What is learnt and what is written by hand"), by the cycle options
 * that turn it off, and `all` switches every one off together: the thesis's own loop, the
 * networks between the retinas and the muscles with nothing added but the choice of the limb
 * that reaches, which the thesis does not describe and a loop cannot do without.
 *
 * An ablation changes only the DNN's cycle, so it needs `--controller dnn`, and its runs leave
 * out the passive body's (the run of the same seeds and trials without `--ablate` has it).
 * Hand-written stages that are off by default (the urgency and reach gains, `interceptUrgency`
 * and `reachGain`) are cycle parameters, not ablations.
 */
import type { CycleOptions } from '../cycle/sensorimotor_cycle';

export interface Ablation {
  /** The stage switched off (docs/controllers.md). */
  stage: string;
  /** What runs in its place. */
  instead: string;
  /** The cycle options that switch it off. */
  options: CycleOptions;
}

/** Every stage beyond the thesis, by the name `--ablate` takes. */
export const ABLATIONS = {
  consensus: {
    stage: "the limbs' median consensus on where the ball is",
    instead: "each limb its own nets' vector, as in the thesis (limbPerception 'nets-per-limb')",
    options: { limbPerception: 'nets-per-limb' },
  },
  fit: {
    stage: 'the ballistic fit of the perceived flight and the aim at its crossing of the interception plane',
    instead: 'the limb aims at the perceived ball itself (interceptWindow 0)',
    options: { interceptWindow: 0 },
  },
  'early-aim': {
    stage: 'the early aim at a far foveated ball before the fit answers',
    instead: 'no aim until the fit answers (earlyAim false)',
    options: { earlyAim: false },
  },
  'limb-choice': {
    stage: 'the limb-choice rule (height split, reach limit, rest posture, hysteresis)',
    instead: "the limb whose end effector is nearest its aim reaches, every tick (limbChoice 'nearest')",
    options: { limbChoice: 'nearest' },
  },
  'neck-lead': {
    stage: "the neck's pursuit lead",
    instead: 'the head error as the eyes give it (neckLeadS 0)',
    options: { neckLeadS: 0 },
  },
  'neck-gain': {
    stage: "the loop gain on the neck net's error",
    instead: 'the error itself (neckGain 1)',
    options: { neckGain: 1 },
  },
} as const satisfies Record<string, Ablation>;

export type AblationName = keyof typeof ABLATIONS;
export const ABLATION_NAMES = Object.keys(ABLATIONS) as AblationName[];
/** `--ablate all`: every one of ABLATION_NAMES. */
export const ABLATE_ALL = 'all';

/**
 * The ablations a `--ablate` value names, in ABLATION_NAMES order, each once ('all': every one);
 * throws a RangeError naming a bad name.
 */
export function parseAblations(value: string): AblationName[] {
  const names = value.split(',').map((name) => name.trim());
  const chosen = new Set<AblationName>();
  for (const name of names) {
    if (name === ABLATE_ALL) ABLATION_NAMES.forEach((n) => chosen.add(n));
    else if ((ABLATION_NAMES as string[]).includes(name)) chosen.add(name as AblationName);
    else throw new RangeError(`unknown ablation '${name}' (expected ${ABLATE_ALL} or a comma-separated list of ${ABLATION_NAMES.join(', ')})`);
  }
  return ABLATION_NAMES.filter((name) => chosen.has(name));
}

/** The cycle options of the ablations `names` together (later ones do not undo earlier ones: each sets its own fields). */
export function ablationOptions(names: readonly AblationName[]): CycleOptions {
  return Object.assign({}, ...names.map((name) => ABLATIONS[name].options)) as CycleOptions;
}
