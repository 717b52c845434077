//! The closed-loop cannon evaluation (web/src/eval/cannon.ts and cli.ts, behind `npm run eval`)
//! with the real wasm module: the command-line parser of every scenario as a pure function
//! (defaults, both spellings, the scenario names and their trial counts, `--scenario all`
//! with its counts and `--out`, every bad value rejected naming it); the seeded shot
//! sequence; the strict and the lenient deflection rule (eval/deflection.ts) on events given by
//! hand; under the oracle a handful of seeded shots deflect by the lenient rule at no less than
//! their known rate minus a margin, by the strict rule more than the passive body does on the
//! same shots, every shot's record agreeing with the rule, and the compute per control tick is
//! measured; under the DNN (the shipped networks, or HOMUNCULUS_MODELS_DIR) the loop runs and
//! every figure is finite.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { CANNON_TARGET, runCannonEval, type EvalResult, type ShotRecord } from '../../web/src/eval/cannon';
import { DEFLECTION_RULE, DeflectionWatch, SHOT_OUTCOMES, checkDistalSegments, type RuleEvent } from '../../web/src/eval/deflection';
import { runEvalScenario } from '../../web/src/eval/scenarios';
import { ALL_SHOTS, DEFAULT_SHOTS, EVAL_DEFAULTS, EVAL_USAGE, parseEvalArgs } from '../../web/src/eval/cli';
import { EVAL_SCENARIOS } from '../../web/src/eval/common';
import { AIM_BOX, SPEED_RANGE, drawShot, seededRandom } from '../../web/src/eval/shots';
import { interceptPlaneZ, interceptPoint } from '../../web/src/sim/teacher';
import { defaultCycleParams } from '../../web/src/cycle/params';
import { loadModels } from '../../web/src/models/loader';
import { LIMBS, Simulation, simConstants } from '../../web/src/sim/simulation';
import { diskFetch, directoryUrl, findModelsDir } from './model_support';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));
const newSim = () => Simulation.load(bytes);
const found = findModelsDir();
if (found.dir === null) console.warn(`cycle_eval (dnn): SKIPPED — ${found.reason}`);

/**
 * The oracle on seed 1, 16 shots (the shot box and speeds of eval/shots.ts, a fresh sim per
 * shot, the oracle meeting the ball on each limb's plane at its fast pace) deflects 15 of 16
 * by the strict rule (a hand, forearm, foot or shank first, no trunk or head after). The test
 * asserts ≥ 13 of 16: two shots less, so a small change in the physics does not fail it,
 * while a broken loop does, and so does the oracle at the sim's default pace on the fixed
 * plane interceptZ (11 of these 16).
 */
const ORACLE_SHOTS = 16;
const ORACLE_MIN_DEFLECTED = 13;

describe('eval command line', () => {
  it('has the defaults of docs/api.md and takes both --key value and --key=value', () => {
    expect(parseEvalArgs([])).toEqual({ ...EVAL_DEFAULTS, help: false });
    expect(parseEvalArgs(['--scenario', 'cannon', '--shots', '50', '--seed=7', '--controller', 'oracle', '--models=/tmp/m'])).toEqual({
      scenario: 'cannon',
      shots: 50,
      seed: 7,
      seeds: null,
      ablate: [],
      controller: 'oracle',
      models: '/tmp/m',
      limbPerception: 'nets',
      eye: 'thesis',
      visualLatencyMs: 0,
      help: false,
    });
    expect(parseEvalArgs(['--controller=dnn']).controller).toBe('dnn');
    for (const source of ['nets', 'nets-per-limb', 'truth', 'vergence'] as const) {
      expect(parseEvalArgs(['--limb-perception', source]).limbPerception).toBe(source);
    }
    expect(EVAL_USAGE).toContain('--limb-perception nets|nets-per-limb|truth|vergence');
    expect(parseEvalArgs(['--help']).help).toBe(true);
  });

  it('takes every scenario by name; --shots counts its trials, with a default per scenario', () => {
    expect(EVAL_SCENARIOS).toEqual(['cannon', 'foveation', 'neck', 'reach']);
    for (const scenario of EVAL_SCENARIOS) {
      expect(parseEvalArgs(['--scenario', scenario])).toEqual({ ...EVAL_DEFAULTS, scenario, shots: DEFAULT_SHOTS[scenario], help: false });
      expect(parseEvalArgs([`--scenario=${scenario}`, '--shots', '7']).shots).toBe(7);
      expect(parseEvalArgs(['--shots', '7', '--scenario', scenario]).shots).toBe(7);
    }
    expect(DEFAULT_SHOTS).toEqual({ cannon: 20, foveation: 100, neck: 5, reach: 20 });
    expect(EVAL_USAGE).toContain('cannon|foveation|neck|reach|all');
  });

  it("takes --scenario all (null shots: each scenario's ALL_SHOTS, the cannon's 100) and --out", () => {
    expect(parseEvalArgs(['--scenario', 'all'])).toEqual({ ...EVAL_DEFAULTS, scenario: 'all', shots: null, help: false });
    expect(ALL_SHOTS).toEqual({ ...DEFAULT_SHOTS, cannon: 100 });
    expect(CANNON_TARGET).toEqual({ rate: 0.8, shots: 100 });
    expect(parseEvalArgs(['--scenario=all', '--shots', '3']).shots).toBe(3);
    expect(parseEvalArgs(['--shots=3', '--scenario', 'all']).shots).toBe(3);
    const args = parseEvalArgs(['--scenario', 'all', '--controller', 'oracle', '--out', 'public/models/closed_loop_oracle.json']);
    expect(args).toMatchObject({ scenario: 'all', controller: 'oracle', out: 'public/models/closed_loop_oracle.json' });
    expect(parseEvalArgs(['--out=/tmp/x.json']).out).toBe('/tmp/x.json');
    expect(parseEvalArgs([]).out).toBeUndefined();
    expect(EVAL_USAGE).toContain('--out FILE');
  });

  it('rejects every bad value, naming it', () => {
    const bad: Array<[string[], string]> = [
      [['--scenario', 'volley'], "unknown scenario 'volley' (expected one of cannon, foveation, neck, reach, all, fidelity)"],
      [['--scenario', 'Foveation'], "unknown scenario 'Foveation'"],
      [['--scenario', 'ALL'], "unknown scenario 'ALL'"],
      [['--scenario', 'all,cannon'], "unknown scenario 'all,cannon'"],
      [['--scenario', 'all', '--shots', '0'], "--shots must be an integer in 1…100000, got '0'"],
      [['--scenario', 'all', '--shots', 'default'], "got 'default'"],
      [['--out', ''], "--out needs a file, got ''"],
      [['--out='], "--out needs a file, got ''"],
      [['--scenario', 'all', '--out'], '--out needs a value'],
      [['--output', 'x.json'], "unknown argument '--output'"],
      [['--scenario='], "unknown scenario ''"],
      [['--scenario'], '--scenario needs a value'],
      [['--controller', 'Oracle'], "unknown controller 'Oracle'"],
      [['--controller='], "unknown controller ''"],
      [['--shots', '0'], "--shots must be an integer in 1…100000, got '0'"],
      [['--shots', '2.5'], "got '2.5'"],
      [['--shots', 'ten'], "got 'ten'"],
      [['--shots', '1e3'], "got '1e3'"],
      [['--seed', '-1'], "--seed must be an integer in 0…4294967295, got '-1'"],
      [['--seed', '4294967296'], "got '4294967296'"],
      [['--shots'], '--shots needs a value'],
      [['--models', ''], "--models needs a directory, got ''"],
      [['--shot', '3'], "unknown argument '--shot' (expected --scenario, --shots, --seed, --seeds, --controller, --ablate, --models, --out, --limb-perception, --eye, --visual-latency or --help)"],
      [['--eye', 'quick'], "unknown --eye 'quick' (expected one of thesis, main_sequence)"],
      [['--visual-latency', '1.5'], "--visual-latency (ms) must be an integer in 0…1000, got '1.5'"],
      [['--visual-latency', '2000'], "--visual-latency (ms) must be an integer in 0…1000, got '2000'"],
      [['--scenario', 'fidelity', '--ablate', 'fit'], '--ablate is for the cannon, foveation, neck and reach scenarios, not fidelity'],
      [['--limb-perception', 'oracle'], "unknown --limb-perception 'oracle' (expected one of nets, nets-per-limb, truth, vergence)"],
      [['--limb-perception', 'truth', '--controller', 'oracle'], "--limb-perception truth replaces the DNN's limb perception: it needs --controller dnn, got 'oracle'"],
      [['cannon'], "unknown argument 'cannon'"],
    ];
    for (const [argv, message] of bad) expect(() => parseEvalArgs(argv), argv.join(' ')).toThrow(message);
    try {
      parseEvalArgs(['--scenario', 'volley']);
    } catch (error) {
      expect((error as Error).name).toBe('EvalArgumentError');
    }
  });
});

describe('eval shot sequence', () => {
  it('is seeded and stays in the documented box and speed range', () => {
    const a = seededRandom(1);
    const b = seededRandom(1);
    const c = seededRandom(2);
    const first = Array.from({ length: 200 }, () => drawShot(a));
    expect(Array.from({ length: 200 }, () => drawShot(b))).toEqual(first);
    expect(drawShot(c)).not.toEqual(first[0]);
    for (const { aim, speed } of first) {
      expect(aim[0]).toBeGreaterThanOrEqual(AIM_BOX.x[0]);
      expect(aim[0]).toBeLessThanOrEqual(AIM_BOX.x[1]);
      expect(aim[1]).toBeGreaterThanOrEqual(AIM_BOX.y[0]);
      expect(aim[1]).toBeLessThanOrEqual(AIM_BOX.y[1]);
      expect(aim[2]).toBe(AIM_BOX.z);
      expect(speed).toBeGreaterThanOrEqual(SPEED_RANGE[0]);
      expect(speed).toBeLessThanOrEqual(SPEED_RANGE[1]);
    }
  });
});

function expectFiniteFigures(result: EvalResult, shots: number): void {
  expect(result.shots).toBe(shots);
  expect(result.deflected).toBe(LIMBS.reduce((sum, limb) => sum + result.by_limb[limb], 0));
  expect(result.rate).toBeCloseTo(result.deflected / shots, 12);
  expect(result.lenient.deflected).toBe(LIMBS.reduce((sum, limb) => sum + result.lenient.by_limb[limb], 0));
  expect(result.lenient.rate).toBeCloseTo(result.lenient.deflected / shots, 12);
  expect(result.deflected).toBeLessThanOrEqual(result.lenient.deflected);
  expect(result.by_outcome.deflected).toBe(result.deflected);
  expect(Object.values(result.by_outcome).reduce((s, n) => s + n, 0)).toBe(shots);
  expect(result.shot_records).toHaveLength(shots);
  expect(Object.values(result.by_reason).reduce((s, n) => s + n, 0)).toBe(shots);
  for (const key of ['foveation_error_deg', 'realtime_factor', 'realtime_factor_total', 'simulated_s', 'wall_s'] as const) {
    expect(Number.isFinite(result[key]), key).toBe(true);
  }
  expect(result.time_to_foveate_s === null || Number.isFinite(result.time_to_foveate_s)).toBe(true);
  expect(result.realtime_factor).toBeGreaterThan(0);
  expect(result.sim_warnings).toBe(0);
  expect(() => JSON.parse(JSON.stringify(result))).not.toThrow();
}

/** A contact event of the sim's shape, at time t. */
const touch = (segment: string, part: string, t = 0.4): RuleEvent => ({ kind: 'contact', time: t, segment, part, reason: '', speed: 5 });
const watchOf = (...events: RuleEvent[]) => {
  const w = new DeflectionWatch();
  for (const e of events) w.take([e]);
  return w;
};

describe('the deflection rules', () => {
  it('strict: a first touch by a hand, forearm, foot or shank with no torso, neck or head after it', () => {
    expect(DEFLECTION_RULE.distal_segments).toEqual(['left_hand', 'left_forearm', 'right_hand', 'right_forearm', 'left_foot', 'left_shank', 'right_foot', 'right_shank']);
    for (const [segment, part] of [['right_forearm', 'right_arm'], ['left_hand', 'left_arm'], ['left_shank', 'left_leg'], ['right_foot', 'right_leg']]) {
      const w = watchOf(touch(segment, part));
      expect([w.outcome, w.strictLimb, w.lenientLimb, w.decided], segment).toEqual(['deflected', part, part, false]);
    }
    // The floor or the stool first does not count as the body; the shank after it does.
    const floor = watchOf(touch('floor', 'floor', 0.3), touch('stool_seat', 'stool', 0.35), touch('left_shank', 'left_leg'));
    expect([floor.outcome, floor.firstOther, floor.first?.segment]).toEqual(['deflected', 'floor', 'left_shank']);
    // Later touches by limbs keep it; the torso, a neck segment or the skull afterwards undo it.
    expect(watchOf(touch('right_forearm', 'right_arm'), touch('right_thigh', 'right_leg', 0.5)).outcome).toBe('deflected');
    for (const [segment, part] of [['torso', 'torso'], ['c4', 'head'], ['skull', 'head']]) {
      const w = watchOf(touch('right_forearm', 'right_arm'), touch('left_hand', 'left_arm', 0.45), touch(segment, part, 0.6));
      expect([w.outcome, w.strictLimb, w.lenientLimb, w.coreAfter, w.decided], segment).toEqual(['struck_after', null, 'right_arm', segment, true]);
    }
  });

  it('an upper arm or a thigh first, or the torso or head first, is not a strict deflection; the lenient rule takes any limb', () => {
    for (const [segment, part] of [['left_upper_arm', 'left_arm'], ['right_thigh', 'right_leg']]) {
      const w = watchOf(touch(segment, part), touch(part.startsWith('left') ? 'left_hand' : 'right_foot', part, 0.5));
      expect([w.outcome, w.strictLimb, w.lenientLimb, w.decided], segment).toEqual(['proximal_first', null, part, true]);
    }
    const chest = watchOf(touch('torso', 'torso'));
    expect([chest.outcome, chest.lenientLimb, chest.decided]).toEqual(['core_first', null, false]); // the lenient rule still open
    chest.take([touch('left_forearm', 'left_arm', 0.7)]);
    expect([chest.outcome, chest.lenientLimb, chest.decided, chest.coreAfter]).toEqual(['core_first', 'left_arm', true, null]);
    // The sim's miss closes both; events after it are not read.
    const missed = watchOf(touch('skull', 'head'), { kind: 'miss', time: 1, segment: '', part: '', reason: 'rest', speed: 0 }, touch('left_hand', 'left_arm', 1.1));
    expect([missed.outcome, missed.miss, missed.lenientLimb]).toEqual(['core_first', 'rest', null]);
    expect(new DeflectionWatch().outcome).toBe('untouched');
    expect(SHOT_OUTCOMES).toEqual(['deflected', 'struck_after', 'proximal_first', 'core_first', 'untouched']);
    // Events of one step are read in the sim's order: the torso before the hand is the torso first.
    const same = new DeflectionWatch();
    same.take([touch('torso', 'torso'), touch('right_hand', 'right_arm')]);
    expect([same.outcome, same.lenientLimb]).toEqual(['core_first', 'right_arm']);
  });

  it("names the distal segments the body lacks; the sim's body has them all", async () => {
    expect(() => checkDistalSegments(['left_hand', 'right_hand'])).toThrow('the strict deflection rule names segments the body does not have: left_forearm, right_forearm, left_foot');
    const sim = await newSim();
    try {
      expect(() => checkDistalSegments(sim.bodyNames())).not.toThrow();
    } finally {
      sim.free();
    }
  });
});

describe('eval closed loop', () => {
  it(`oracle, seed 1: at least ${ORACLE_MIN_DEFLECTED} of ${ORACLE_SHOTS} shots deflected by the strict rule, more than the passive body`, async () => {
    const shots: ShotRecord[] = [];
    const result = await runCannonEval(newSim, null, { shots: ORACLE_SHOTS, seed: 1, controller: 'oracle' }, { onShot: (s) => shots.push(s) });
    console.log(`cycle_eval oracle: ${JSON.stringify({ ...result, shot_records: undefined })}`);
    expectFiniteFigures(result, ORACLE_SHOTS);
    expect(result.deflected).toBeGreaterThanOrEqual(ORACLE_MIN_DEFLECTED);
    expect(result.lenient.deflected).toBeGreaterThanOrEqual(result.deflected);
    expect(result.passive).toBeNull(); // runCannonEval alone: no baseline
    // Every shot's record agrees with the rule it is counted by.
    for (const s of shots) {
      if (s.limb !== null) {
        expect(DEFLECTION_RULE.distal_segments).toContain(s.firstTouch!.segment);
        expect([s.coreAfter, s.lenientLimb, s.firstTouch!.part]).toEqual([null, s.limb, s.limb]);
        expect(['behind', 'timeout']).toContain(s.reason); // watched to the end of the shot
        expect(s.firstTouch!.time).toBeGreaterThan(0);
        expect(s.firstTouch!.speedBefore).toBeGreaterThan(0); // the ball was flying
        expect(Number.isFinite(s.firstTouch!.speedAfter)).toBe(true);
      }
      if (s.outcome === 'struck_after') expect(s.coreAfter).not.toBeNull();
      if (s.lenientLimb === null) expect(['behind', 'out_of_bounds', 'rest', 'timeout', 'cap']).toContain(s.reason);
    }
    // The passive body on the same shots (the dispatcher's baseline), and the lift over it.
    const withBaseline = (await runEvalScenario('cannon', newSim, null, { shots: ORACLE_SHOTS, seed: 1, controller: 'oracle' })) as EvalResult;
    const passive = withBaseline.passive!;
    expect(passive.controller).toBe('none');
    expect(passive.shots).toBe(ORACLE_SHOTS);
    expect(withBaseline.deflected).toBe(result.deflected);
    expect(passive.deflected).toBeLessThanOrEqual(passive.lenient.deflected);
    expect(withBaseline.lift).toBeCloseTo(result.rate - passive.rate, 12);
    expect(withBaseline.lenient.lift).toBeCloseTo(result.lenient.rate - passive.lenient.rate, 12);
    console.log(`cycle_eval oracle vs passive: strict ${result.deflected} vs ${passive.deflected}, lenient ${result.lenient.deflected} vs ${passive.lenient.deflected} of ${ORACLE_SHOTS}`);
    expect(result.deflected).toBeGreaterThan(passive.deflected);
    // The oracle's eyes foveate the ball exactly at each tick: every shot gets within 2°.
    expect(result.foveated_shots).toBe(ORACLE_SHOTS);
    // Compute per control tick, measured directly: every tick after firing is a single step,
    // and a step carrying the oracle's tick (the Rust IK/ID/QP) costs more than one without.
    const tick = result.control_tick;
    expect(tick.control_rate_hz).toBeCloseTo(50, 6);
    expect(tick.steps_with_tick).toBeGreaterThan(0);
    expect(tick.steps_without_tick).toBeGreaterThan(tick.steps_with_tick);
    for (const v of [tick.cpu_ms_per_tick, tick.wall_ms_per_tick, tick.cpu_ms_per_physics_step]) expect(Number.isFinite(v)).toBe(true);
    expect(tick.cpu_ms_per_tick).toBeGreaterThan(0);
    expect(tick.method).toMatch(/^direct: /);
    // Deterministic and shot by shot independent (a fresh sim each): the first 2 shots again
    // give the same records.
    const again: ShotRecord[] = [];
    await runCannonEval(newSim, null, { shots: 2, seed: 1, controller: 'oracle' }, { onShot: (s) => again.push(s) });
    expect(again).toEqual(shots.slice(0, 2));
  }, 120_000);

  it.skipIf(found.dir === null)('dnn: the loop runs and returns finite figures', async () => {
    const { dir } = found as { dir: string };
    const networks = await loadModels(directoryUrl(dir), { fetch: diskFetch });
    const result = await runCannonEval(newSim, networks, { shots: 2, seed: 1, controller: 'dnn' });
    console.log(`cycle_eval dnn (${networks.manifest.config ?? '?'} models): ${JSON.stringify({ ...result, shot_records: undefined })}`);
    expectFiniteFigures(result, 2);
    expect(result.control_tick.steps_with_tick).toBeGreaterThan(0);
    expect(Number.isFinite(result.control_tick.cpu_ms_per_tick)).toBe(true);
    await networks.release();
  }, 120_000);

  it('refuses dnn without networks, naming why', async () => {
    await expect(runCannonEval(newSim, null, { shots: 1, seed: 1, controller: 'dnn' })).rejects.toThrow("Controller 'dnn' is not available");
  });
});

describe('the oracle aims where the ball will cross the body', () => {
  beforeAll(async () => (await newSim()).free()); // simConstants needs the physics module

  it('predicts the ballistic crossing of z = 0.3 m, and keeps a still or receding ball', () => {
    // From 3 m ahead at 1 m height, 6 m/s toward the human, level: 0.45 s to z = 0.3, drop g t²/2.
    const g = simConstants().GRAVITY;
    const { flightMinSpeed } = defaultCycleParams();
    const at = (pos: number[], vel: number[]) => interceptPoint(pos, vel, 0.3, g, flightMinSpeed);
    const [x, y, z] = at([0.1, 1.0, 3.0], [0, 0, -6]);
    const t = 2.7 / 6;
    expect(x).toBeCloseTo(0.1, 12);
    expect(y).toBeCloseTo(1.0 - 0.5 * g * t * t, 12);
    expect(z).toBe(0.3);
    expect(at([0.1, 1.0, 3.0], [0, 0, 0])).toEqual([0.1, 1.0, 3.0]);
    expect(at([0.1, 1.0, 3.0], [0, 0, 6])).toEqual([0.1, 1.0, 3.0]);
    expect(at([0.1, 1.0, 0.2], [0, 0, -6])).toEqual([0.1, 1.0, 0.2]);
  });

  it("meets the ball on the farthest plane the limb reaches in time, else on the nearest", () => {
    const g = simConstants().GRAVITY;
    // Lobbed from 3 m at 6 m/s: the ball crosses z ∈ [0.3, 0.6] at about shoulder height 0.40–0.45 s
    // later, so a crossing's distance from the shoulder is about its z (0.504 m at z = 0.5).
    const shoulder = [0.18, 1.0, 0];
    const hand = [0.18, 0.5, 0.3];
    const plane = (reach: number, handSpeed: number) => interceptPlaneZ([0.18, 1.0, 3.0], [0, 2.2, -6], shoulder, reach, hand, handSpeed, 0.3, 0.6, g);
    expect(plane(0.5, 3)).toBeCloseTo(0.48, 9); // 0.50 and beyond lie farther than 0.5 m
    expect(plane(2, 3)).toBeCloseTo(0.6, 9); // all in reach and in time: the farthest
    expect(plane(0.1, 3)).toBe(0.3); // none in reach: the nearest
    // At 1.3 m/s the hand gets to z = 0.42 in 0.425 s, before the ball (0.430 s), not to 0.44.
    expect(plane(2, 1.3)).toBeCloseTo(0.42, 9);
    expect(interceptPlaneZ([0, 1, 3], [0, 0, 6], shoulder, 2, [0, 1, 0.5], 3, 0.3, 0.6, g)).toBe(0.3);
  });
});
