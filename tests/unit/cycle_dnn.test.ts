//! The sensorimotor cycle (web/src/cycle/sensorimotor_cycle.ts) under the DNN controller,
//! with the real wasm module and the shipped networks (public/models, or
//! HOMUNCULUS_MODELS_DIR): 200 control ticks with a ball in view keep every network output
//! finite, every activation in [0, 1] and the eyes within their ±90°, at the fixed control
//! rate; 'dnn' is refused, naming why, without networks. Prints one tick's cost (both
//! raycasts + the 15 nets), how far the eyes end from foveating the ball, and the
//! foveation nets' open-loop skill (figures only: the code must not depend on the set shipped).
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { loadModels } from '../../web/src/models/loader';
import type { NetworkSet } from '../../web/src/models/network_set';
import { BallTrack } from '../../web/src/cycle/ball_track';
import { interceptPoint } from '../../web/src/sim/teacher';
import { saccadeTarget } from '../../web/src/cycle/gaze';
import { defaultCycleParams, type CycleParams } from '../../web/src/cycle/params';
import { SensorimotorCycle } from '../../web/src/cycle/sensorimotor_cycle';
import { limbConsensus, limbPerceptionInput, posture, vergencePoint } from '../../web/src/cycle/limb_perception';
import { restInHoldingPose } from '../../web/src/scenes/holding_pose';
import { EYE_NAMES, LIMBS, Simulation, simConstants } from '../../web/src/sim/simulation';
import { diskFetch, directoryUrl, findModelsDir, median } from './model_support';
import { gazeMissDeg } from '../../web/src/eval/common';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));
const found = findModelsDir();
if (found.dir === null) console.warn(`cycle_dnn: SKIPPED — ${found.reason}`);

/** Seeded ball positions in front of the face (m): a small LCG, so every run is the same. */
function ballPositions(seed: number, n: number): [number, number, number][] {
  let s = seed >>> 0;
  const next = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  return Array.from({ length: n }, () => [-0.4 + 0.8 * next(), 0.9 + 0.6 * next(), 0.6 + 0.6 * next()]);
}


describe('sensorimotor cycle without networks', () => {
  it("refuses 'dnn', naming why, and keeps the mode", async () => {
    const sim = await Simulation.load(bytes);
    const cycle = new SensorimotorCycle(sim, null);
    expect(() => cycle.setMode('dnn')).toThrow("Controller 'dnn' is not available: the controller networks are not loaded");
    expect(cycle.mode).toBe('none');
    expect(() => cycle.setMode('Oracle' as never)).toThrow("Unknown cycle mode 'Oracle'");
    expect(() => new SensorimotorCycle(sim, null, { controlRateHz: 0 })).toThrow('controlRateHz');
    sim.free();
  });
});

describe('the limb-perception input', () => {
  it('is [ONV, eye angles, q] for nets of that width, the ONV for ONV-only nets, refused otherwise', async () => {
    const sim = await Simulation.load(bytes);
    sim.setEyeAngles('left', 0.1, -0.2);
    sim.setEyeAngles('right', -0.05, 0.3);
    const q = sim.q();
    q[3] = 0.25;
    sim.setQ(q);
    const pose = posture({ left: sim.eyeAngles('left'), right: sim.eyeAngles('right') }, sim.q());
    expect(pose.length).toBe(4 + q.length);
    expect(Array.from(pose.slice(0, 4))).toEqual(Array.from(Float32Array.of(0.1, -0.2, -0.05, 0.3)));
    expect(Array.from(pose.slice(4))).toEqual(Array.from(Float32Array.from(q)));
    const onv = sim.onv('left');
    const row = limbPerceptionInput('perception_left_eye_left_arm', onv.length + pose.length, onv, pose);
    expect(Array.from(row.slice(0, onv.length))).toEqual(Array.from(onv));
    expect(Array.from(row.slice(onv.length))).toEqual(Array.from(pose));
    expect(limbPerceptionInput('perception_left_eye_left_arm', onv.length, onv, pose)).toBe(onv);
    expect(() => limbPerceptionInput('perception_left_eye_left_arm', onv.length + 3, onv, pose)).toThrow(
      `perception_left_eye_left_arm takes ${onv.length + 3} inputs; the page gives the ONV (${onv.length}) and the posture (${pose.length})`,
    );
    sim.free();
  });
});

describe('limbConsensus', () => {
  it('is the per-axis median of the limbs\' places for the ball: one limb far off does not move it', () => {
    const effector = { left_arm: [0.2, 1, 0.1], right_arm: [-0.2, 1, 0.1], left_leg: [0.1, 0.3, 0.5], right_leg: [-0.1, 0.3, 0.5] } as const;
    const ball = [0.05, 1.1, 0.4];
    const toBall = Object.fromEntries(LIMBS.map((limb) => [limb, ball.map((b, k) => b - effector[limb][k])])) as Record<(typeof LIMBS)[number], [number, number, number]>;
    toBall.left_arm = [toBall.left_arm[0] + 0.3, toBall.left_arm[1] - 0.2, toBall.left_arm[2]]; // the reaching arm misjudges
    toBall.right_leg = [toBall.right_leg[0] + 0.02, toBall.right_leg[1], toBall.right_leg[2] - 0.02];
    const agreed = limbConsensus(effector as never, toBall);
    expect(agreed[0]).toBeCloseTo(ball[0] + 0.01, 12); // middle two of (0, 0, 0.02, 0.3)
    expect(agreed[1]).toBeCloseTo(ball[1], 12);
    expect(agreed[2]).toBeCloseTo(ball[2], 12); // middle two of (−0.02, 0, 0, 0)
  });
});

describe('vergencePoint', () => {
  it('is where two gaze lines meet, midway between their closest points; null when parallel or behind', () => {
    const norm = (v: number[]) => v.map((x) => x / Math.hypot(...v)) as [number, number, number];
    const ball: [number, number, number] = [0.1, 1.1, 0.4];
    const pl: [number, number, number] = [0.032, 1.6, 0.08];
    const pr: [number, number, number] = [-0.032, 1.6, 0.08];
    const toBall = (p: number[]) => norm(ball.map((b, k) => b - p[k]));
    const met = vergencePoint(pl, toBall(pl), pr, toBall(pr))!;
    for (let k = 0; k < 3; k++) expect(met[k]).toBeCloseTo(ball[k], 12);
    // Skew lines 2 cm apart at their closest: the midpoint.
    const skew = vergencePoint([-1, 0, 0], [1, 0, 0], [0, 0.02, 1], [0, 0, -1])!;
    for (const [k, v] of [0, 0.01, 0].entries()) expect(skew[k]).toBeCloseTo(v, 12);
    expect(vergencePoint(pl, [0, 0, 1], pr, [0, 0, 1])).toBeNull();
    expect(vergencePoint(pl, toBall(pl).map((v) => -v) as [number, number, number], pr, toBall(pr).map((v) => -v) as [number, number, number])).toBeNull();
  });
});

describe.skipIf(found.dir === null)('sensorimotor cycle with the DNN controller', () => {
  const { dir } = found as { dir: string };
  let networks: NetworkSet;
  let sim: Simulation;
  /** The cycle's default tunables (read once the physics module is loaded). */
  let P: Readonly<CycleParams>;

  beforeAll(async () => {
    [networks, sim] = await Promise.all([loadModels(directoryUrl(dir), { fetch: diskFetch }), Simulation.load(bytes)]);
    P = defaultCycleParams();
  }, 120_000);
  afterAll(async () => {
    await networks?.release();
    sim?.free();
  });

  it('runs 200 ticks: outputs finite, activations in [0, 1], eyes within ±90°', async () => {
    restInHoldingPose(sim);
    const cycle = new SensorimotorCycle(sim, networks);
    cycle.setMode('dnn');
    expect(sim.controller).toBe('external');
    const period = cycle.periodSteps;
    expect(period).toBe(Math.round(1 / (50 * sim.dt)));
    const balls = ballPositions(8, 4);
    const tickMs: number[] = [];
    let ticks = 0;
    const misses: number[] = [];
    const startMiss: number[] = [];
    // How the foveation nets' answers compare with the exact retinal angles at each tick.
    let sameSign = 0;
    let compared = 0;
    let squared = 0;
    for (let t = 0; t < 200; t++) {
      if (t % 50 === 0) {
        const ball = balls[t / 50];
        sim.setBall(ball, [0, 0, 0], 0.1);
        startMiss.push(...EYE_NAMES.map((eye) => gazeMissDeg(sim, eye, ball)));
      }
      const time = sim.time;
      const exact = EYE_NAMES.map((eye) => sim.sensorimotor.retinalAngles(eye, balls[Math.floor(t / 50)]));
      const start = performance.now();
      await cycle.advance(period); // one tick, then one period of physics
      tickMs.push(performance.now() - start);
      const report = cycle.last!;
      expect(report.mode).toBe('dnn');
      expect(report.time).toBeCloseTo(time, 12);
      ticks++;
      EYE_NAMES.forEach((eye, k) => {
        for (let c = 0; c < 2; c++) {
          const [net, truth] = [report.foveation[eye][c], exact[k][c]];
          if (Math.abs(truth) > 0.02) {
            compared++;
            if (Math.sign(net) === Math.sign(truth)) sameSign++;
          }
          squared += (net - truth) ** 2;
        }
      });
      expect(Object.keys(report.outputs)).toHaveLength(15);
      for (const [name, out] of Object.entries(report.outputs)) {
        for (const v of out) expect(Number.isFinite(v), `${name} output`).toBe(true);
      }
      for (const a of sim.activations()) expect(a >= 0 && a <= 1).toBe(true);
      for (const a of sim.effectiveActivations()) expect(a >= 0 && a <= 1).toBe(true);
      for (const eye of EYE_NAMES) {
        const [theta, phi] = sim.eyeAngles(eye);
        expect(Math.abs(theta)).toBeLessThanOrEqual(Math.PI / 2 + 1e-12);
        expect(Math.abs(phi)).toBeLessThanOrEqual(Math.PI / 2 + 1e-12);
      }
      if (t % 50 === 49) misses.push(...EYE_NAMES.map((eye) => gazeMissDeg(sim, eye, balls[(t - 49) / 50])));
    }
    expect(ticks).toBe(200);
    expect(sim.time).toBeCloseTo(200 * period * sim.dt, 9);
    expect(sim.warnings).toBe(0);
    expect(sim.q().every(Number.isFinite)).toBe(true);
    console.log(
      `cycle_dnn (${networks.manifest.config ?? '?'} models): one DNN control tick + ${period} physics steps, median ${median(tickMs).toFixed(2)} ms;` +
        ` foveation nets vs exact Δ: same sign ${sameSign}/${compared}, RMS error ${((Math.sqrt(squared / (4 * ticks)) * 180) / Math.PI).toFixed(1)}°;` +
        ` gaze → ball, deg, at each ball's first tick [${startMiss.map((m) => m.toFixed(1)).join(', ')}], after 1 s [${misses.map((m) => m.toFixed(1)).join(', ')}] (left, right per ball)`,
    );
  }, 120_000);

  it('feeds the motor nets [error, activations, proprioception]; the neck error is where the eyes will look', async () => {
    restInHoldingPose(sim);
    sim.setEyeAngles('left', 0.1, -0.05);
    sim.setEyeAngles('right', 0.12, -0.04);
    sim.setBall([0.3, 1.2, 0.9], [0, 0, 0], 0.1);
    const inputs = new Map<string, Float32Array>();
    const recording = {
      run: async (name: string, input: Float32Array) => (inputs.set(name, input.slice()), networks.run(name, input)),
      inputWidth: (name: string) => networks.inputWidth(name),
    } as unknown as NetworkSet;
    const cycle = new SensorimotorCycle(sim, recording);
    cycle.setMode('dnn');
    const eyes = { left: sim.eyeAngles('left'), right: sim.eyeAngles('right') };
    const pose = posture(eyes, sim.q());
    const proprioception = { neck: sim.sensorimotor.proprioception('neck'), right_arm: sim.sensorimotor.proprioception('right_arm') };
    const activations = sim.activations();
    const groups = sim.muscleGroupNames();
    const ids = sim.muscleGroupIds();
    const ofGroup = (g: string) => [...ids.keys()].filter((i) => groups[ids[i]] === g).map((i) => activations[i]);
    await cycle.advance(cycle.periodSteps);
    const report = cycle.last!;
    // Limb perception: the eye's ONV (as its foveation net got it), then the posture when the net is that wide.
    for (const eye of EYE_NAMES) {
      const onv = inputs.get(`foveation_${eye}`)!;
      for (const limb of LIMBS) {
        const seen = inputs.get(`perception_${eye}_eye_${limb}`)!;
        expect(seen.length).toBe(networks.inputWidth(`perception_${eye}_eye_${limb}`));
        expect(Array.from(seen.subarray(0, onv.length))).toEqual(Array.from(onv));
        if (seen.length > onv.length) expect(Array.from(seen.subarray(onv.length))).toEqual(Array.from(pose));
      }
    }
    const neck = inputs.get('motor_neck')!;
    const m = ofGroup('neck').length;
    expect(neck.length).toBe(networks.inputWidth('motor_neck'));
    expect(neck.length).toBe(2 + m + proprioception.neck.length);
    // Where the eyes will look: each eye's answer turned into a saccade target from its angles (gaze.ts).
    const targets = { left: saccadeTarget(...eyes.left, ...report.foveation.left), right: saccadeTarget(...eyes.right, ...report.foveation.right) };
    expect(report.eyeTargets).toEqual(targets);
    // The first tick has no rate yet: the error is neckGain × that look.
    for (const c of [0, 1] as const) expect(neck[c]).toBeCloseTo((P.neckGain * (targets.left[c] + targets.right[c])) / 2, 6);
    expect(Array.from(neck.subarray(2, 2 + m))).toEqual(Array.from(Float32Array.from(ofGroup('neck'))));
    expect(Array.from(neck.subarray(2 + m))).toEqual(Array.from(Float32Array.from(proprioception.neck)));
    const arm = inputs.get('motor_right_arm')!;
    const ma = ofGroup('right_arm').length;
    expect(arm.length).toBe(3 + ma + 14);
    expect(Array.from(arm.subarray(0, 3))).toEqual(Array.from(Float32Array.from(report.limbError.right_arm!)));
    expect(Array.from(arm.subarray(3 + ma))).toEqual(Array.from(Float32Array.from(proprioception.right_arm)));
  }, 60_000);

  it("takes the limbs' vectors from the nets, or for diagnostics from the truth or the eyes' vergence", async () => {
    expect(() => new SensorimotorCycle(sim, networks, { limbPerception: 'oracle' as never })).toThrow("limbPerception must be one of nets, nets-per-limb, truth, vergence, got oracle");
    const ball: [number, number, number] = [-0.15, 1.0, 0.4];
    const reports: Record<string, Record<(typeof LIMBS)[number], [number, number, number]>> = {};
    const read: typeof reports = {}; // the end effectors each tick read
    for (const source of ['nets', 'nets-per-limb', 'truth', 'vergence'] as const) {
      restInHoldingPose(sim);
      sim.setBall(ball, [0, 0, 0], 0.1);
      // Both eyes exactly on the ball: their gaze lines meet at its centre.
      for (const eye of EYE_NAMES) sim.setEyeAngles(eye, ...sim.sensorimotor.foveatingAngles(eye, ball));
      const effectors = Object.fromEntries(LIMBS.map((limb) => [limb, sim.endEffector(limb)]));
      const cycle = new SensorimotorCycle(sim, networks, { limbPerception: source });
      cycle.setMode('dnn');
      await cycle.advance(1);
      reports[source] = cycle.last!.limbToBall;
      read[source] = cycle.last!.effector;
      if (source === 'nets' || source === 'nets-per-limb') continue;
      for (const limb of LIMBS) {
        for (let k = 0; k < 3; k++) expect(cycle.last!.limbToBall[limb][k]).toBeCloseTo(ball[k] - effectors[limb][k], 6);
      }
    }
    // The nets' own answer is another thing (and no copy of the truth).
    expect(Math.max(...LIMBS.map((limb) => Math.hypot(...reports['nets-per-limb'][limb].map((v, k) => v - reports.truth[limb][k]))))).toBeGreaterThan(1e-3);
    // In consensus every limb points at one ball: the per-axis median of the per-limb places
    // (the same scene, the same nets' answers).
    const agreed = limbConsensus(read['nets-per-limb'], reports['nets-per-limb']);
    for (const limb of LIMBS) {
      for (let k = 0; k < 3; k++) expect(reports.nets[limb][k]).toBeCloseTo(agreed[k] - read.nets[limb][k], 6);
    }
  }, 60_000);

  it('leads the neck error by neckLeadS times the gaze target\'s rate from the last tick, times neckGain; a bad lead or gain is refused', async () => {
    expect(() => new SensorimotorCycle(sim, networks, { neckLeadS: -0.1 })).toThrow(/neckLeadS .*-0\.1/);
    expect(() => new SensorimotorCycle(sim, networks, { neckLeadS: Number.NaN })).toThrow(/neckLeadS .*NaN/);
    expect(() => new SensorimotorCycle(sim, networks, { neckGain: 0.5 })).toThrow(/neckGain must be a finite gain ≥ 1, got 0.5/);
    expect(() => new SensorimotorCycle(sim, networks, { neckGain: Infinity })).toThrow(/neckGain .*Infinity/);
    expect(P.neckGain).toBeGreaterThan(1);
    restInHoldingPose(sim);
    sim.setBall([0.3, 1.2, 0.9], [0, 0, 0], 0.1);
    const inputs: Float32Array[] = [];
    const recording = {
      run: async (name: string, input: Float32Array) => (name === 'motor_neck' && inputs.push(input.slice()), networks.run(name, input)),
      inputWidth: (name: string) => networks.inputWidth(name),
    } as unknown as NetworkSet;
    const cycle = new SensorimotorCycle(sim, recording);
    cycle.setMode('dnn');
    const period = cycle.periodSteps * sim.dt;
    const gaze: [number, number][] = [];
    const look: [number, number][] = [];
    for (let k = 0; k < 2; k++) {
      const head = sim.headOrientation();
      const eyes = { left: sim.eyeAngles('left'), right: sim.eyeAngles('right') };
      await cycle.advance(cycle.periodSteps);
      const f = cycle.last!.foveation;
      const [tl, tr] = [saccadeTarget(...eyes.left, ...f.left), saccadeTarget(...eyes.right, ...f.right)];
      const after = [0, 1].map((c) => (tl[c] + tr[c]) / 2) as [number, number];
      look.push(after);
      gaze.push([head[0] + after[0], head[1] + after[1]]);
    }
    for (const c of [0, 1] as const) {
      expect(inputs[0][c]).toBeCloseTo(P.neckGain * look[0][c], 6); // no rate before a second tick
      const cap = (P.neckRateCapDegS * Math.PI) / 180;
      const rate = P.neckRateSmoothing * Math.max(-cap, Math.min(cap, (gaze[1][c] - gaze[0][c]) / period));
      expect(inputs[1][c]).toBeCloseTo(P.neckGain * (look[1][c] + P.neckLeadS * rate), 6);
    }
    const lead = [0, 1].map((c) => inputs[1][c] / P.neckGain - look[1][c]);
    expect(Math.abs(lead[0]) + Math.abs(lead[1])).toBeGreaterThan(1e-6); // the gaze moved: a lead
  }, 60_000);

  it("aims the reaching limb where the perceived flight crosses z = 0.3 m, with urgency while the ball comes and the reach gain else (off by default); bad settings are refused", async () => {
    // The gains are hand-written stages, off (1) by default: the limb motor nets learnt the teacher's pace.
    expect([P.interceptUrgency, P.reachGain]).toEqual([1, 1]);
    const G = { interceptUrgency: 2.5, reachGain: 1.5 };
    expect(() => new SensorimotorCycle(sim, networks, { interceptWindow: 2 })).toThrow(/interceptWindow .*got 2/);
    expect(() => new SensorimotorCycle(sim, networks, { interceptWindow: Number.NaN })).toThrow(/interceptWindow .*NaN/);
    expect(() => new SensorimotorCycle(sim, networks, { interceptUrgency: 0.5 })).toThrow(/interceptUrgency must be a finite gain ≥ 1, got 0.5/);
    expect(() => new SensorimotorCycle(sim, networks, { interceptUrgency: Infinity })).toThrow(/interceptUrgency .*Infinity/);
    expect(() => new SensorimotorCycle(sim, networks, { reachGain: 0.9 })).toThrow(/reachGain must be a finite gain ≥ 1, got 0.9/);
    expect(() => new SensorimotorCycle(sim, networks, { reachGain: Number.NaN })).toThrow(/reachGain .*NaN/);
    // Limb perception that answers the truth (the skull-frame end effector → ball), the
    // shipped nets for the rest: what is checked is the intercept, not the perception's skill.
    const exact = {
      run: async (name: string, input: Float32Array) => {
        const limb = LIMBS.find((l) => name.endsWith(`_eye_${l}`));
        if (limb === undefined) return networks.run(name, input);
        const [b, e, r] = [sim.ball().pos, sim.endEffector(limb), sim.sensorimotor.skullRotation()];
        const d = [0, 1, 2].map((i) => b[i] - e[i]);
        return Float32Array.from([0, 1, 2], (j) => r[j] * d[0] + r[3 + j] * d[1] + r[6 + j] * d[2]);
      },
      inputWidth: (name: string) => networks.inputWidth(name),
    } as unknown as NetworkSet;
    restInHoldingPose(sim);
    const [from, velocity]: [[number, number, number], [number, number, number]] = [[0.1, 1.0, 2.6], [0, 1.2, -7]]; // cannon-like, at the chest
    sim.setBall(from, velocity, 0.1);
    const cycle = new SensorimotorCycle(sim, exact, G);
    cycle.setMode('dnn');
    // The same fit on the perceived positions the cycle reports (end effector + perceived
    // vector, mean over the limbs), of the ticks whose foveation answers are within interceptFoveatedDeg.
    const track = new BallTrack(simConstants().GRAVITY, P.interceptWindow, P.interceptMinTicks, P.interceptJumpM);
    const crossing = interceptPoint(from, velocity, P.interceptZ, simConstants().GRAVITY, P.flightMinSpeed);
    let aimed = 0;
    let urged = 0;
    let earlied = 0;
    for (let k = 0; k < P.interceptWindow + 4; k++) {
      const effector = Object.fromEntries(LIMBS.map((l) => [l, sim.endEffector(l)]));
      const steps = k * cycle.periodSteps;
      await cycle.advance(cycle.periodSteps);
      const last = cycle.last!;
      const perceived = [0, 1, 2].map((c) => LIMBS.reduce((sum, l) => sum + (effector[l][c] + last.limbToBall[l][c]) / LIMBS.length, 0));
      const foveated = EYE_NAMES.every((eye) => Math.hypot(...last.foveation[eye]) <= (P.interceptFoveatedDeg * Math.PI) / 180);
      const fit = track.update(foveated ? perceived : null, steps, cycle.periodSteps, sim.dt);
      const limb = last.reachingLimb;
      if (limb === null) continue;
      const coming = fit !== null && -fit.velocity[2] > P.interceptMinSpeed;
      // Before the fit answers, a far foveated ball is aimed at straight ahead of it: its x, y at the plane.
      const early = fit === null && foveated && perceived[2] > P.interceptZ + P.earlyAimBeyondM;
      const ahead = coming ? interceptPoint(fit.position, fit.velocity, P.interceptZ, simConstants().GRAVITY, P.flightMinSpeed).map((v, c) => v - fit.position[c]) : early ? [0, 0, P.interceptZ - perceived[2]] : [0, 0, 0];
      // The motor net gets the aimed vector, times the urgency while the ball is coming (or aimed early), else times the reach gain.
      const gain = coming || early ? G.interceptUrgency : G.reachGain;
      if (coming) urged++;
      if (early) earlied++;
      for (let c = 0; c < 3; c++) expect(last.limbError[limb]![c]).toBeCloseTo(gain * (last.limbToBall[limb][c] + ahead[c]), 9);
      if (fit !== null) {
        // Exact positions: the aim is the ball's own crossing (the ball flies free until then).
        const aim = [0, 1, 2].map((c) => effector[limb][c] + last.limbError[limb]![c] / gain);
        expect(Math.hypot(aim[0] - crossing[0], aim[1] - crossing[1], aim[2] - crossing[2])).toBeLessThan(1e-6);
        aimed++;
      }
    }
    expect(aimed).toBeGreaterThan(0);
    expect(urged).toBeGreaterThan(0);
    expect(earlied).toBeGreaterThan(0);
    // Off (window 0): never "coming"; the error is the perceived vector times the reach gain (1, the default: the vector itself).
    for (const reachGain of [undefined, G.reachGain]) {
      restInHoldingPose(sim);
      sim.setBall(from, velocity, 0.1);
      const plain = new SensorimotorCycle(sim, exact, { interceptWindow: 0, reachGain, earlyAim: false });
      plain.setMode('dnn');
      let sent = 0;
      for (let k = 0; k < P.interceptWindow + 8; k++) {
        await plain.advance(plain.periodSteps);
        const limb = plain.last!.reachingLimb;
        if (limb === null) continue;
        sent++;
        for (let c = 0; c < 3; c++) expect(plain.last!.limbError[limb]![c]).toBeCloseTo((reachGain ?? P.reachGain) * plain.last!.limbToBall[limb][c], 9);
      }
      expect(sent).toBeGreaterThan(0);
    }
  }, 60_000);

  it('measures the foveation nets open loop: eyes straight ahead, seeded balls in view', async () => {
    restInHoldingPose(sim);
    let same = 0;
    let n = 0;
    let squared = 0;
    let squaredZero = 0;
    for (const ball of ballPositions(12345, 40)) {
      sim.setBall(ball, [0, 0, 0], 0.1);
      for (const eye of EYE_NAMES) {
        sim.setEyeAngles(eye, 0, 0);
        const exact = sim.sensorimotor.retinalAngles(eye, ball);
        const out = await networks.run(`foveation_${eye}`, sim.onv(eye));
        for (let c = 0; c < 2; c++) {
          n++;
          if (Math.sign(out[c]) === Math.sign(exact[c])) same++;
          squared += (out[c] - exact[c]) ** 2;
          squaredZero += exact[c] ** 2;
        }
      }
    }
    const deg = (x: number) => ((Math.sqrt(x / n) * 180) / Math.PI).toFixed(1);
    console.log(`cycle_dnn: foveation nets open loop: right direction ${same}/${n}, RMS error ${deg(squared)}° (answering 0 would give ${deg(squaredZero)}°)`);
    expect(n).toBe(160);
  }, 60_000);

  it('times one tick alone: both raycasts and the 15 nets', async () => {
    restInHoldingPose(sim);
    sim.setBall([0.1, 1.2, 0.9], [0, 0, 0], 0.1);
    const cycle = new SensorimotorCycle(sim, networks);
    cycle.setMode('dnn');
    const raycast: number[] = [];
    const tick: number[] = [];
    for (let i = 0; i < 30; i++) {
      sim.step(1); // a new state, so nothing cached is reused
      let start = performance.now();
      sim.onv('left');
      sim.onv('right');
      raycast.push(performance.now() - start);
      sim.step(1);
      start = performance.now();
      await cycle.tick();
      tick.push(performance.now() - start);
    }
    console.log(`cycle_dnn: one DNN tick (2 raycasts + 15 nets + proprioception) median ${median(tick).toFixed(2)} ms, of which both raycasts ${median(raycast).toFixed(2)} ms`);
    expect(median(tick)).toBeGreaterThan(0);
  }, 60_000);
});
