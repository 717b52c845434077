//! The shipped networks in closed loop, guarded (issue 27, point 6): the first trials of the
//! committed seed-1 record (public/models/closed_loop_dnn.json, written by `npm run eval --
//! --scenario all --controller dnn`) are run again here — 20 cannon shots, 20 foveation
//! placements, one neck trial, 10 reaches — and each figure must stay within a stated margin
//! of what the record says those same trials gave. The trials are seeded and the loop is
//! deterministic, so today they reproduce the record exactly; the margins let a harmless change
//! of the physics move a trial or two, while a regressed network, cycle or simulator fails.
//! The cannon must also beat the passive body (controller 'none') on the same shots.
//!
//! The thresholds come from the record, never typed here: regenerate the record and they follow.
//! Only for the shipped set (HOMUNCULUS_MODELS_DIR names other networks, which the record does
//! not describe: then this suite is skipped, saying so).
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { runEvalScenario } from '../../web/src/eval/scenarios';
import type { EvalResult } from '../../web/src/eval/cannon';
import type { FoveationResult, NeckResult, ReachResult } from '../../web/src/eval/scenarios';
import { loadModels } from '../../web/src/models/loader';
import type { NetworkSet } from '../../web/src/models/network_set';
import { Simulation } from '../../web/src/sim/simulation';
import { diskFetch, directoryUrl } from './model_support';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));
const newSim = () => Simulation.load(bytes);
const SHIPPED = new URL('../../public/models/', import.meta.url);
const record = JSON.parse(readFileSync(new URL('closed_loop_dnn.json', SHIPPED), 'utf8'));
const seed: number = record.seed;
const otherSet = process.env.HOMUNCULUS_MODELS_DIR;
if (otherSet) console.warn(`closed_loop_guard: SKIPPED — HOMUNCULUS_MODELS_DIR=${otherSet} is not the set the record measured`);

/** Trials re-run per scenario: a few minutes in all on one core. */
const TRIALS = { cannon: 20, foveation: 20, neck: 1, reach: 10 } as const;
/** Cannon shots (strict rule) the re-run may lose against the record's same shots. */
const CANNON_MARGIN = 3;
/** Foveation placements it may lose against the record's rate on as many placements. */
const FOVEATION_MARGIN = 2;
/** Degrees the neck trial's RMS error may rise over the record's first trial. */
const NECK_MARGIN_DEG = 0.5;
/** Reaches it may lose against the record's rate on as many trials. */
const REACH_MARGIN = 1;
/** Per-test limit (ms): closed-loop runs, one core shared with the rest of the suite. */
const LIMIT_MS = 600_000;

describe.skipIf(Boolean(otherSet))('the shipped networks against their seed-1 record', () => {
  let networks: NetworkSet;
  beforeAll(async () => {
    await newSim();
    networks = await loadModels(directoryUrl(fileURLToPath(SHIPPED)), { fetch: diskFetch });
  }, LIMIT_MS);
  const options = (scenario: keyof typeof TRIALS) => ({ shots: TRIALS[scenario], seed, controller: 'dnn' as const, passive: scenario === 'cannon' });

  it('is the record of the shipped set', () => {
    expect(record.controller).toBe('dnn');
    const manifest = createHash('sha256').update(readFileSync(new URL('manifest.json', SHIPPED))).digest('hex');
    expect(record.models.manifest_sha256, 'the record measured the shipped manifest').toBe(manifest);
    expect(networks.manifest.config).toBe(record.models.config);
  });

  it(`deflects the first ${TRIALS.cannon} cannon shots by the strict rule as the record did, less ${CANNON_MARGIN}, and more than the passive body`, async () => {
    const recorded = record.scenarios.cannon.shot_records.slice(0, TRIALS.cannon).filter((s: { outcome: string }) => s.outcome === 'deflected').length;
    const result = (await runEvalScenario('cannon', newSim, networks, options('cannon'))) as EvalResult;
    const figures = `strict ${result.deflected}/${result.shots} (record ${recorded}), passive ${result.passive?.deflected}`;
    expect(result.deflected, figures).toBeGreaterThanOrEqual(recorded - CANNON_MARGIN);
    expect(result.deflected, figures).toBeGreaterThan(result.passive?.deflected ?? Infinity);
  }, LIMIT_MS);

  it(`foveates ${TRIALS.foveation} placements at the record's rate, less ${FOVEATION_MARGIN}`, async () => {
    const floor = Math.round(record.scenarios.foveation.rate * TRIALS.foveation) - FOVEATION_MARGIN;
    const result = (await runEvalScenario('foveation', newSim, networks, options('foveation'))) as FoveationResult;
    expect(result.foveated, `${result.foveated}/${result.trials} (floor ${floor})`).toBeGreaterThanOrEqual(floor);
  }, LIMIT_MS);

  it(`follows the moving ball with the head as the record's first trial did, plus ${NECK_MARGIN_DEG}°`, async () => {
    const ceiling = record.scenarios.neck.rms_deg[0] + NECK_MARGIN_DEG;
    const result = (await runEvalScenario('neck', newSim, networks, options('neck'))) as NeckResult;
    expect(result.rms_deg[0], `RMS ${result.rms_deg[0].toFixed(2)}° (ceiling ${ceiling.toFixed(2)}°)`).toBeLessThanOrEqual(ceiling);
  }, LIMIT_MS);

  it(`reaches ${TRIALS.reach} still balls at the record's rate, less ${REACH_MARGIN}`, async () => {
    const floor = Math.round(record.scenarios.reach.rate * TRIALS.reach) - REACH_MARGIN;
    const result = (await runEvalScenario('reach', newSim, networks, options('reach'))) as ReachResult;
    expect(result.reached, `${result.reached}/${result.trials} (floor ${floor})`).toBeGreaterThanOrEqual(floor);
  }, LIMIT_MS);
});
