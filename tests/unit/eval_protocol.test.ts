/**
 * The evaluation's seed protocol and ablations on the command line (web/src/eval/cli.ts,
 * ablations.ts): `--seeds dev|test|A-B|LIST`, `--ablate NAME[,NAME]|all`, a trial count per
 * scenario under `--scenario all`, each bad value named; every ablation changes the cycle's
 * parameters it says and nothing else; and the limb choice's ablation ('nearest') picks the limb
 * nearest its aim where the rule would pick another or none.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { ABLATIONS, ABLATION_NAMES, ablationOptions, parseAblations } from '../../web/src/eval/ablations';
import { DEV_SEEDS, EVAL_USAGE, TEST_SEEDS, parseEvalArgs } from '../../web/src/eval/cli';
import { allTrials } from '../../web/src/eval/scenarios';
import { chooseLimb, nearestLimb } from '../../web/src/sim/teacher';
import { cycleParams, defaultCycleParams } from '../../web/src/cycle/params';
import { SensorimotorCycle } from '../../web/src/cycle/sensorimotor_cycle';
import { LIMBS, Simulation, type Limb } from '../../web/src/sim/simulation';
import type { Vec3 } from '../../web/src/math/vec3';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));

describe('the seed protocol on the command line', () => {
  it('names the development and the test seeds, apart', () => {
    expect(DEV_SEEDS).toEqual([1, 2, 3, 4, 5]);
    expect(TEST_SEEDS).toEqual([101, 102, 103, 104, 105, 106, 107, 108, 109, 110]);
    expect(TEST_SEEDS.some((s) => DEV_SEEDS.includes(s))).toBe(false);
    expect(parseEvalArgs(['--seeds', 'test'])).toMatchObject({ seeds: [...TEST_SEEDS], seed: 101 });
    expect(parseEvalArgs(['--seeds=dev']).seeds).toEqual([...DEV_SEEDS]);
    expect(parseEvalArgs(['--seeds', '7-9']).seeds).toEqual([7, 8, 9]);
    expect(parseEvalArgs(['--seeds', '9,3']).seeds).toEqual([9, 3]);
    expect(parseEvalArgs([]).seeds).toBeNull();
    expect(EVAL_USAGE).toContain('--seeds');
  });

  it('takes a trial count per scenario under --scenario all', () => {
    const args = parseEvalArgs(['--scenario', 'all', '--shots', 'cannon=40,neck=3']);
    expect(args.shots).toEqual({ cannon: 40, neck: 3 });
    expect(allTrials(args.shots)).toEqual({ cannon: 40, foveation: 100, neck: 3, reach: 20 });
    expect(allTrials(7)).toEqual({ cannon: 7, foveation: 7, neck: 7, reach: 7 });
    expect(allTrials(null)).toEqual({ cannon: 100, foveation: 100, neck: 5, reach: 20 });
  });

  it('rejects every bad seed list, count list and ablation, naming it', () => {
    const bad: Array<[string[], string]> = [
      [['--seeds', 'tests'], "--seeds must be an integer in 0…4294967295, got 'tests'"],
      [['--seeds', '5-3'], "--seeds '5-3': the range ends before it starts"],
      [['--seeds', '1,2,1'], "--seeds '1,2,1': seed 1 is given twice"],
      [['--seeds', '0-5000'], "--seeds '0-5000': more than 1000 seeds"],
      [['--seeds', 'test', '--seed', '3'], '--seed and --seeds both given: use one'],
      [['--scenario', 'all', '--shots', 'cannon=0'], "--shots cannon must be an integer in 1…100000, got '0'"],
      [['--scenario', 'all', '--shots', 'canon=5'], "--shots 'canon=5': 'canon=5' is not SCENARIO=N"],
      [['--scenario', 'all', '--shots', 'neck=2,neck=3'], "--shots 'neck=2,neck=3': neck is given twice"],
      [['--scenario', 'reach', '--shots', 'reach=3'], "--shots with a count per scenario needs --scenario all, got 'reach'"],
      [['--ablate', 'fits'], "--ablate: unknown ablation 'fits' (expected all or a comma-separated list of consensus, fit,"],
      [['--ablate', 'fit', '--controller', 'oracle'], "--ablate switches off stages of the DNN's cycle: it needs --controller dnn, got 'oracle'"],
      [['--ablate', 'consensus', '--limb-perception', 'truth'], '--ablate consensus sets the limb perception itself: not with --limb-perception truth'],
    ];
    for (const [argv, message] of bad) expect(() => parseEvalArgs(argv), argv.join(' ')).toThrow(message);
  });
});

describe('the ablations', () => {
  it("take names, 'all' and lists, in one order, each once", () => {
    expect(ABLATION_NAMES).toEqual(['consensus', 'fit', 'early-aim', 'limb-choice', 'neck-lead', 'neck-gain']);
    expect(parseAblations('all')).toEqual(ABLATION_NAMES);
    expect(parseAblations('neck-gain,fit,fit')).toEqual(['fit', 'neck-gain']);
    expect(parseEvalArgs(['--ablate', 'limb-choice,consensus']).ablate).toEqual(['consensus', 'limb-choice']);
    expect(parseEvalArgs([]).ablate).toEqual([]);
  });

  it('each changes the cycle parameters it names, away from the default, and nothing else', async () => {
    await Simulation.load(bytes); // the defaults read the simulator's constants
    const defaults = defaultCycleParams();
    for (const name of ABLATION_NAMES) {
      const { limbPerception, ...overrides } = ABLATIONS[name].options as Record<string, unknown>;
      const params = cycleParams(overrides);
      const changed = (Object.keys(defaults) as (keyof typeof defaults)[]).filter((k) => params[k] !== defaults[k]);
      expect(changed, name).toEqual(Object.keys(overrides));
      if (name === 'consensus') expect(limbPerception).toBe('nets-per-limb');
      else expect(limbPerception, name).toBeUndefined();
      expect(ABLATIONS[name].stage.length).toBeGreaterThan(10);
    }
    const all = ablationOptions(ABLATION_NAMES);
    expect(all).toEqual({ limbPerception: 'nets-per-limb', interceptWindow: 0, earlyAim: false, limbChoice: 'nearest', neckLeadS: 0, neckGain: 1 });
    // The urgency and reach gains are off by default, so `all` is the thesis's loop without them.
    expect([defaults.interceptUrgency, defaults.reachGain]).toEqual([1, 1]);
  });

  it('reach a SensorimotorCycle, which refuses a limb choice it does not know', async () => {
    const sim = await Simulation.load(bytes);
    try {
      const cycle = new SensorimotorCycle(sim, null, ablationOptions(parseAblations('all')));
      expect(cycle.params).toMatchObject({ interceptWindow: 0, limbChoice: 'nearest', neckLeadS: 0 });
      expect(() => new SensorimotorCycle(sim, null, { limbChoice: 'closest' as never })).toThrow('limbChoice must be one of rule, nearest, got closest');
    } finally {
      sim.free();
    }
  });
});

describe("the limb choice's ablation", () => {
  const at = (p: Vec3): Record<Limb, Vec3> => Object.fromEntries(LIMBS.map((l) => [l, p])) as Record<Limb, Vec3>;
  const effector: Record<Limb, Vec3> = { left_arm: [0.3, 1.0, 0.2], right_arm: [-0.3, 1.0, 0.2], left_leg: [0.15, 0.3, 0.4], right_leg: [-0.15, 0.3, 0.4] };
  const rest = effector;
  const rule = { legHeight: 0.6, maxReach: 1.5, switchMargin: 0.05 };

  it('takes the nearest limb where the rule takes another or none', () => {
    // A ball below legHeight, nearer the left hand than the left foot: the rule sends a leg, 'nearest' the left arm.
    const low = at([0.35, 0.58, 0.05]);
    expect(chooseLimb(low, rest, null, rule)).toBe('left_leg');
    expect(chooseLimb(low, rest, null, { ...rule, limbChoice: 'nearest' }, effector)).toBe('left_arm');
    // Out of reach: the rule lets no limb reach, 'nearest' still one.
    const far = at([3, 1.0, 3]);
    expect(chooseLimb(far, rest, null, rule)).toBeNull();
    expect(nearestLimb(far, effector)).toBe('left_arm');
    // No hysteresis: the kept limb does not stay when another is nearer.
    expect(chooseLimb(at([-0.3, 1.0, 0.3]), rest, 'left_arm', { ...rule, limbChoice: 'nearest' }, effector)).toBe('right_arm');
    expect(() => chooseLimb(low, rest, null, { ...rule, limbChoice: 'nearest' })).toThrow("the 'nearest' limb choice needs the end effectors");
  });
});
