//! The foveation, neck and reach scenarios of `npm run eval` (web/src/eval/scenarios.ts)
//! with the real wasm module: the seeded draws stay in their documented ranges and repeat
//! from a seed; the geometry they rest on (segment distance, the plain-view rule, the head
//! direction convention) against known answers; under the oracle each scenario meets its
//! target by no less than what it measures, minus a margin; under
//! 'none' foveation fails (the eyes do not move) and the head does not follow; under the DNN
//! (the shipped networks, or HOMUNCULUS_MODELS_DIR) every loop runs and its figures are finite;
//! `all` runs the four under the oracle with one trial each and reports each against its target,
//! the cannon and the reach beside the passive body on the same trials (none for the others;
//! `passive: false` leaves it out).
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { ALL_SHOTS } from '../../web/src/eval/cli';
import { EVAL_SCENARIOS } from '../../web/src/eval/common';
import { seededRandom } from '../../web/src/eval/shots';
import {
  FOVEATION_ECCENTRICITY_DEG,
  foveationBallRanges,
  NECK_PATH,
  REACH_BOX,
  allTrials,
  ballInPlainView,
  cyclopeanEye,
  drawFoveationPlacement,
  drawNeckPath,
  drawReachPoint,
  eyeMidpoint,
  headDirection,
  headErrorDeg,
  neckBallAt,
  neckPathAngles,
  quantile,
  runAllEval,
  runEvalScenario,
  runFoveationEval,
  runNeckEval,
  runReachEval,
  segmentDistance,
  type CyclopeanEye,
  type FoveationRecord,
} from '../../web/src/eval/scenarios';
import { SensorimotorCycle } from '../../web/src/cycle/sensorimotor_cycle';
import { loadModels } from '../../web/src/models/loader';
import { restInHoldingPose } from '../../web/src/scenes/holding_pose';
import { POSE_STRIDE, SHAPE_STRIDE, Simulation } from '../../web/src/sim/simulation';
import { diskFetch, directoryUrl, findModelsDir } from './model_support';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));
const newSim = () => Simulation.load(bytes);
const found = findModelsDir();
if (found.dir === null) console.warn(`eval_scenarios (dnn): SKIPPED — ${found.reason}`);

const DEG = Math.PI / 180;
const angle = (a: readonly number[], b: readonly number[]) =>
  Math.acos(Math.min(1, Math.max(-1, (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (Math.hypot(a[0], a[1], a[2]) * Math.hypot(b[0], b[1], b[2])))));
const sub = (a: readonly number[], b: readonly number[]) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];

/**
 * On seed 1 (a fresh sim per trial) the oracle foveates 20 of 20 placements after one saccade
 * (miss < 1e-5°: exact angles), reaches 4 of 4 reach trials (palm within 3 cm after
 * 0.25–0.38 s) and follows with a neck RMS of 1.35° on the first 10 s trial. The tests assert 19 of 20 (the target's 95 %), 3 of 4, and RMS < 2°: a
 * small change in the physics does not fail them, a broken loop or measure does.
 */
const ORACLE_FOVEATION = { placements: 20, min: 19 };
const ORACLE_REACH = { trials: 4, min: 3 };
const ORACLE_NECK_MAX_RMS_DEG = 2;

describe('eval scenario draws', () => {
  const eye: CyclopeanEye = { origin: [0.1, 1.2, 0.1], gaze: [0, 0, 1], left: [1, 0, 0], up: [0, 1, 0] };
  beforeAll(async () => (await newSim()).free()); // the training ranges are the sim's constants

  it('foveation: within 60° of the gaze, uniform over the cap, the training distances and radii, seeded', () => {
    const a = seededRandom(1);
    const draws = Array.from({ length: 2000 }, () => drawFoveationPlacement(a, eye));
    const b = seededRandom(1);
    expect(Array.from({ length: 2000 }, () => drawFoveationPlacement(b, eye))).toEqual(draws);
    expect(drawFoveationPlacement(seededRandom(2), eye)).not.toEqual(draws[0]);
    for (const p of draws) {
      const d = sub(p.centre, eye.origin);
      expect(Math.hypot(d[0], d[1], d[2])).toBeCloseTo(p.distance, 12);
      expect(angle(d, eye.gaze) / DEG).toBeCloseTo(p.eccentricityDeg, 6);
      expect(p.eccentricityDeg).toBeLessThanOrEqual(FOVEATION_ECCENTRICITY_DEG);
      const { distance_m, radius_m } = foveationBallRanges();
      expect(p.distance).toBeGreaterThanOrEqual(distance_m[0]);
      expect(p.distance).toBeLessThanOrEqual(distance_m[1]);
      expect(p.radius).toBeGreaterThanOrEqual(radius_m[0]);
      expect(p.radius).toBeLessThanOrEqual(radius_m[1]);
    }
    // Uniform over the cap: cos of the angle uniform on [cos 60°, 1] (mean 0.75, sd 0.144; the
    // mean of 2,000 within 0.01 of it at 3 σ); uniform in the angle instead would give a mean
    // of sin 60° / (π/3) = 0.827. Azimuths on every side.
    const cosMean = draws.reduce((s, p) => s + Math.cos(p.eccentricityDeg * DEG), 0) / draws.length;
    expect(Math.abs(cosMean - 0.75)).toBeLessThan(0.01);
    for (const quadrant of [0, 1, 2, 3]) {
      expect(draws.filter((p) => Math.floor(p.azimuthDeg / 90) === quadrant).length).toBeGreaterThan(400);
    }
  });

  it('neck: a seeded Lissajous path 1.5 m from the eyes, within its amplitudes, velocity its derivative', () => {
    const path = drawNeckPath(seededRandom(1));
    expect(drawNeckPath(seededRandom(1))).toEqual(path);
    expect(path.phaseTheta).toBeGreaterThanOrEqual(0);
    expect(path.phaseTheta).toBeLessThan(2 * Math.PI);
    const centre = [0, 1.255, 0.075];
    let peakTheta = 0;
    let peakPhi = 0;
    for (let t = 0; t <= 10; t += 0.05) {
      const { pos, vel } = neckBallAt(path, centre, t);
      const d = sub(pos, centre);
      expect(Math.hypot(d[0], d[1], d[2])).toBeCloseTo(NECK_PATH.distance_m, 12);
      const a = neckPathAngles(path, t);
      expect(Math.abs(a.theta)).toBeLessThanOrEqual(NECK_PATH.amplitude_deg[0] * DEG + 1e-12);
      expect(Math.abs(a.phi)).toBeLessThanOrEqual(NECK_PATH.amplitude_deg[1] * DEG + 1e-12);
      const h = 1e-6;
      const [p0, p1] = [neckBallAt(path, centre, t - h).pos, neckBallAt(path, centre, t + h).pos];
      for (let c = 0; c < 3; c++) expect(vel[c]).toBeCloseTo((p1[c] - p0[c]) / (2 * h), 6);
      peakTheta = Math.max(peakTheta, Math.abs(a.thetaRate));
      peakPhi = Math.max(peakPhi, Math.abs(a.phiRate));
    }
    // Slow: ≈ 20°/s and 15°/s at the peaks (25° · 2π / 8 s, 12° · 2π / 5 s).
    expect(peakTheta / DEG).toBeLessThanOrEqual(19.7);
    expect(peakPhi / DEG).toBeLessThanOrEqual(15.1);
  });

  it('reach: seeded points inside the box', () => {
    const a = seededRandom(3);
    const points = Array.from({ length: 500 }, () => drawReachPoint(a));
    const b = seededRandom(3);
    expect(Array.from({ length: 500 }, () => drawReachPoint(b))).toEqual(points);
    for (const p of points) {
      for (const [c, range] of [REACH_BOX.x, REACH_BOX.y, REACH_BOX.z].entries()) {
        expect(p[c]).toBeGreaterThanOrEqual(range[0]);
        expect(p[c]).toBeLessThanOrEqual(range[1]);
      }
    }
  });
});

describe('eval scenario geometry', () => {
  it('segment distance and quantiles give the known answers', () => {
    expect(segmentDistance([0, 0, 0], [1, 0, 0], [0.5, 1, -1], [0.5, 1, 1])).toBeCloseTo(1, 12); // crossing, 1 apart
    expect(segmentDistance([0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0])).toBeCloseTo(1, 12); // collinear, end to end
    expect(segmentDistance([0, 0, 0], [1, 0, 0], [0, 2, 0], [1, 2, 0])).toBeCloseTo(2, 12); // parallel
    expect(segmentDistance([0.5, 3, 0], [0.5, 3, 0], [0, 0, 0], [1, 0, 0])).toBeCloseTo(3, 12); // a point
    expect(segmentDistance([5, 0, 4], [5, 0, 4], [1, 0, 1], [1, 0, 1])).toBeCloseTo(5, 12); // two points
    expect(quantile([3, 1, 2, 4, 5], 0.5)).toBe(3);
    expect(quantile([0, 10], 0.95)).toBeCloseTo(9.5, 12);
    expect(quantile([], 0.5)).toBeNaN();
  });

  it('the plain-view rule: ahead is seen; below the floor, in a knee or behind the cannon is not', async () => {
    const sim = await newSim();
    try {
      restInHoldingPose(sim);
      const eye = cyclopeanEye(sim);
      expect(eye.gaze[2]).toBeGreaterThan(0.999); // eyes ahead, head level: the human faces +Z
      expect(ballInPlainView(sim, [0, 1.2, 2], 0.1)).toBe(true);
      expect(ballInPlainView(sim, [0, 0.05, 2], 0.1)).toBe(false); // centre under one radius
      const shank = POSE_STRIDE * sim.bodyNames().indexOf('left_shank');
      const knee = Array.from(sim.bodyPoses().slice(shank, shank + 3));
      expect(ballInPlainView(sim, [knee[0], knee[1], knee[2] + 0.05], 0.1)).toBe(false); // overlapping the knee
      // 0.6 m beyond the barrel's middle on the line from the eyes: hidden while the cannon stands.
      const c = sim.cannonShapes();
      const o = c.length - SHAPE_STRIDE; // the barrel is last
      const mid = [0, 1, 2].map((k) => (c[o + k] + c[o + 3 + k]) / 2);
      const away = sub(mid, eye.origin);
      const behind = [0, 1, 2].map((k) => mid[k] + (0.6 * away[k]) / Math.hypot(away[0], away[1], away[2]));
      expect(ballInPlainView(sim, behind, 0.08)).toBe(false);
      sim.cannonPresent = false;
      expect(ballInPlainView(sim, behind, 0.08)).toBe(true);
    } finally {
      sim.free();
    }
  });

  it('the head error uses the Rust head-angle convention and agrees with headAnglesToward once the head is there', async () => {
    const sim = await newSim();
    try {
      restInHoldingPose(sim);
      const cycle = new SensorimotorCycle(sim, null);
      cycle.setMode('oracle');
      const ball = [0.6, 1.5, 1.4]; // left, up, ahead
      for (let k = 0; k < 1500; k++) {
        sim.setBall(ball, [0, 0, 0], 0.1);
        await cycle.advance(1);
      }
      const r = sim.sensorimotor.skullRotation();
      const [theta, phi] = sim.headOrientation();
      const forward = headDirection(theta, phi);
      expect(angle(forward, [r[2], r[5], r[8]])).toBeLessThan(1e-9);
      expect(theta).toBeGreaterThan(0.3); // + toward the left
      expect(phi).toBeGreaterThan(0.05); // + up
      const error = headErrorDeg(sim, ball);
      const toward = sim.headAnglesToward(ball);
      const byAngles = angle(headDirection(toward[0], toward[1]), forward) / DEG;
      console.log(`eval_scenarios head error: ${error.toFixed(3)}° geometric, ${byAngles.toFixed(3)}° from headAnglesToward vs headOrientation`);
      expect(error).toBeLessThan(2);
      expect(Math.abs(error - byAngles)).toBeLessThan(0.5);
      // The settled head's look-at angles name the direction from the eyes to the ball.
      expect(angle(headDirection(toward[0], toward[1]), sub(ball, eyeMidpoint(sim))) / DEG).toBeLessThan(0.1);
    } finally {
      sim.free();
    }
  }, 60_000);
});

describe('eval scenarios in closed loop', () => {
  it(`foveation, oracle: at least ${ORACLE_FOVEATION.min} of ${ORACLE_FOVEATION.placements} placements foveated; reproducible`, async () => {
    const records: FoveationRecord[] = [];
    const result = await runFoveationEval(newSim, null, { shots: ORACLE_FOVEATION.placements, seed: 1, controller: 'oracle' }, { onTrial: (r) => records.push(r) });
    console.log(`eval_scenarios foveation oracle: ${JSON.stringify(result)}`);
    expect(result.trials).toBe(ORACLE_FOVEATION.placements);
    expect(result.foveated).toBeGreaterThanOrEqual(ORACLE_FOVEATION.min);
    expect(result.pass).toBe(true);
    expect(result.capped_saccades).toBe(0);
    expect(result.sim_warnings).toBe(0);
    for (const r of records) {
      expect(r.placement.eccentricityDeg).toBeLessThanOrEqual(FOVEATION_ECCENTRICITY_DEG);
      expect(r.placement.centre[1]).toBeGreaterThanOrEqual(r.placement.radius);
    }
    const again: FoveationRecord[] = [];
    await runFoveationEval(newSim, null, { shots: 3, seed: 1, controller: 'oracle' }, { onTrial: (r) => again.push(r) });
    expect(again).toEqual(records.slice(0, 3));
  }, 60_000);

  it("foveation, 'none': the eyes stay put and the scenario fails", async () => {
    const records: FoveationRecord[] = [];
    const result = await runFoveationEval(newSim, null, { shots: 10, seed: 1, controller: 'none' }, { onTrial: (r) => records.push(r) });
    expect(result.pass).toBe(false);
    expect(result.rate).toBeLessThan(0.95);
    expect(result.foveated).toBe(0);
    for (const r of records) {
      expect(r.missDeg[1]).toBe(r.missDeg[0]); // no saccade happened
      expect(Math.abs(r.missDeg[0] - r.placement.eccentricityDeg)).toBeLessThan(5); // the miss is the placement's angle, seen from a pupil
    }
  }, 60_000);

  it(`reach, oracle: at least ${ORACLE_REACH.min} of ${ORACLE_REACH.trials} reached`, async () => {
    const result = await runReachEval(newSim, null, { shots: ORACLE_REACH.trials, seed: 1, controller: 'oracle' });
    console.log(`eval_scenarios reach oracle: ${JSON.stringify(result)}`);
    expect(result.reached).toBeGreaterThanOrEqual(ORACLE_REACH.min);
    expect(result.by_limb.left_arm + result.by_limb.right_arm).toBe(ORACLE_REACH.trials);
    expect(result.time_to_reach_s_median).toBeLessThanOrEqual(1);
    // The hand stays: at the trials' end the reaching palm is still on (or in) the ball.
    expect(result.final_surface_m_median!).toBeLessThanOrEqual(0.03);
    expect(result.sim_warnings).toBe(0);
    // The perception figures are the DNN's: none under the oracle.
    expect(result.perceived_error_m_median).toBeNull();
    expect(result.perceived_error_along_sight_m_median).toBeNull();
  }, 60_000);

  it(`neck, oracle: the head follows with RMS < ${ORACLE_NECK_MAX_RMS_DEG}°; 'none' does not follow`, async () => {
    const oracle = await runNeckEval(newSim, null, { shots: 1, seed: 1, controller: 'oracle' });
    console.log(`eval_scenarios neck oracle: ${JSON.stringify(oracle)}`);
    expect(oracle.path.duration_s).toBe(10);
    expect(oracle.rms_deg_mean).toBeLessThan(ORACLE_NECK_MAX_RMS_DEG);
    expect(oracle.pass).toBe(true);
    expect(oracle.sim_warnings).toBe(0);
    // The still head: the error is the path's own angle from straight ahead, well over 3°.
    const none = await runNeckEval(newSim, null, { shots: 1, seed: 1, controller: 'none', neckDurationS: 3 });
    expect(none.rms_deg_mean).toBeGreaterThan(5);
    expect(none.pass).toBe(false);
    expect(none.reaching_share).toBe(0);
  }, 90_000);

  it('dispatches every scenario by name with a progress line per trial', async () => {
    const lines: string[] = [];
    const result = await runEvalScenario('foveation', newSim, null, { shots: 2, seed: 4, controller: 'oracle' }, (line) => lines.push(line));
    expect(result.scenario).toBe('foveation');
    expect(lines).toHaveLength(2);
    expect(lines[1]).toMatch(/^placement 2\/2: .*foveated after 1 saccade/);
    await expect(runEvalScenario('foveation', newSim, null, { shots: 1, seed: 1, controller: 'dnn' })).rejects.toThrow("Controller 'dnn' is not available");
    await expect(runNeckEval(newSim, null, { shots: 1, seed: 1, controller: 'none', neckDurationS: 2 })).rejects.toThrow('neckDurationS must be > 2 s');
  }, 30_000);

  it('all, oracle: the four in turn, one trial each, each against its target, with the compute per tick', async () => {
    expect(allTrials(null)).toEqual(ALL_SHOTS);
    expect(allTrials(null).cannon).toBe(100);
    expect(allTrials(2)).toEqual({ cannon: 2, foveation: 2, neck: 2, reach: 2 });
    const lines: string[] = [];
    const all = await runAllEval(newSim, null, { shots: 1, seed: 1, controller: 'oracle', neckDurationS: 2.5 }, (line) => lines.push(line));
    console.log(`eval_scenarios all oracle: ${JSON.stringify({ pass: all.pass, compute: all.compute_per_control_tick, wall_s: all.wall_s })}`);
    expect(all.scenario).toBe('all');
    expect(all.trials).toEqual({ cannon: 1, foveation: 1, neck: 1, reach: 1 });
    expect(Object.keys(all.scenarios)).toEqual([...EVAL_SCENARIOS]);
    for (const scenario of EVAL_SCENARIOS) {
      const result = all.scenarios[scenario];
      expect(result.scenario).toBe(scenario);
      expect(result.controller).toBe('oracle');
      expect(lines.filter((l) => l.startsWith(`${scenario}: `) && !l.startsWith(`${scenario}: passive: `)).length).toBe(2); // its heading and one trial
      expect(typeof all.pass[scenario]).toBe('boolean');
    }
    const { cannon, foveation, neck, reach } = all.scenarios;
    expect(all.pass).toEqual({ cannon: cannon.rate >= 0.8, foveation: foveation.pass, neck: neck.pass, reach: reach.pass });
    expect(all.targets).toEqual({ cannon: { rate: 0.8, shots: 100 }, foveation: foveation.thresholds, neck: neck.thresholds, reach: reach.thresholds });
    expect(neck.path.duration_s).toBe(2.5);
    // The oracle foveates exactly: the one placement passes.
    expect(all.pass.foveation).toBe(true);
    const tick = all.compute_per_control_tick;
    expect(tick.measured_in).toBe('cannon');
    expect(tick).toMatchObject(cannon.control_tick);
    expect(tick.steps_with_tick).toBeGreaterThan(0);
    expect(Number.isFinite(tick.cpu_ms_per_tick)).toBe(true);
    expect(tick.realtime_factor_cpu).toBe(cannon.realtime_factor_cpu);
    // The passive baseline: the cannon and the reach only, the same trials under 'none'.
    expect(cannon.passive).toMatchObject({ controller: 'none', shots: 1 });
    expect(cannon.lift).toBeCloseTo(cannon.rate - cannon.passive!.rate, 12);
    expect(reach.passive).toMatchObject({ controller: 'none', trials: 1, reached: 0 }); // no limb is sent under 'none'
    expect(reach.lift).toBeCloseTo(reach.rate, 12);
    expect('passive' in foveation || 'passive' in neck).toBe(false);
    expect(lines.filter((l) => l.startsWith('cannon: passive: ')).length).toBe(2); // its heading and one shot
    expect(all.wall_s).toBeCloseTo(cannon.wall_s + foveation.wall_s + neck.wall_s + reach.wall_s + cannon.passive!.wall_s + reach.passive!.wall_s, 9);
    const bare = await runEvalScenario('reach', newSim, null, { shots: 1, seed: 1, controller: 'oracle', passive: false });
    expect(bare).toMatchObject({ passive: null, lift: null });
    expect(() => JSON.parse(JSON.stringify(all))).not.toThrow();
  }, 60_000);

  it.skipIf(found.dir === null)('dnn: every scenario runs and returns finite figures', async () => {
    const { dir } = found as { dir: string };
    const networks = await loadModels(directoryUrl(dir), { fetch: diskFetch });
    try {
      const foveation = await runFoveationEval(newSim, networks, { shots: 2, seed: 1, controller: 'dnn' });
      const reach = await runReachEval(newSim, networks, { shots: 1, seed: 1, controller: 'dnn' });
      const neck = await runNeckEval(newSim, networks, { shots: 1, seed: 1, controller: 'dnn', neckDurationS: 2.5 });
      console.log(`eval_scenarios dnn (${networks.manifest.config ?? '?'} models): ${JSON.stringify({ foveation, reach, neck })}`);
      for (const q of [foveation.miss_deg_after_saccade_1, foveation.miss_deg_after_saccade_2]) {
        for (const v of Object.values(q)) expect(Number.isFinite(v)).toBe(true);
      }
      expect(foveation.trials).toBe(2);
      // The reaching limb's perception error, and its part along the line of sight (no larger).
      const [error, along] = [reach.perceived_error_m_median, reach.perceived_error_along_sight_m_median];
      expect(Number.isFinite(error) && Number.isFinite(along)).toBe(true);
      expect(along!).toBeLessThanOrEqual(error! + 1e-12);
      // Given the true ball (the diagnostic), the vectors are exact up to float32.
      const truth = await runReachEval(newSim, networks, { shots: 1, seed: 1, controller: 'dnn', cycle: () => ({ limbPerception: 'truth' }) });
      expect(truth.perceived_error_m_median!).toBeLessThan(1e-6);
      for (const v of [reach.closest_surface_m_median, reach.closest_centre_m_median, reach.closest_hand_gap_m_median, reach.final_surface_m_median, neck.rms_deg_mean, neck.max_error_deg]) {
        expect(Number.isFinite(v)).toBe(true);
      }
      for (const r of [foveation, reach, neck]) {
        expect(typeof r.pass).toBe('boolean');
        expect(r.sim_warnings).toBe(0);
        expect(() => JSON.parse(JSON.stringify(r))).not.toThrow();
      }
    } finally {
      await networks.release();
    }
  }, 120_000);
});
