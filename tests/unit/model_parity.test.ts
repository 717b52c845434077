//! The web loader against torch: the 15 networks loaded through the real loadModels()
//! (manifest checks, sha256, onnxruntime-web wasm sessions, shape checks) and run on
//! parity_fixture.json's inputs agree with torch's outputs on them (the forward pass of the
//! torch module each file was exported from, or read back from, training/training/export.py)
//! to within TOLERANCE per value. Also prints the load time and per-network latency (one
//! row, one thread) for the bench. Models: HOMUNCULUS_MODELS_DIR, else public/models (skips
//! when neither, outside CI: model_support.ts).
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type LoadProgress, loadModels } from '../../web/src/models/loader';
import { NETWORK_NAMES } from '../../web/src/models/manifest';
import type { NetworkSet } from '../../web/src/models/network_set';
import { ortThreads } from '../../web/src/models/ort_runtime';
import { decodeFloats, diskFetch, directoryUrl, findModelsDir, median } from './model_support';

interface FixtureNetwork {
  name: string;
  input: string;
  output: string;
  rows: number;
  n_in: number;
  n_out: number;
  x: string;
  y: string;
  onnxruntime_vs_torch: number;
}

/**
 * Largest |onnxruntime-web − torch| per output value, the exporter's bound for Python
 * onnxruntime against torch too. onnxruntime-web's wasm kernels and torch sum in different
 * orders: on the shipped set (outputs within ±2) they differ by about 1e-6 at worst, float32
 * round-off through six or seven layers. A fault in the file, the loader or the runtime
 * (normalisation, a layer, a weight, the features stage) moves outputs by far more.
 */
const TOLERANCE = 1e-5;
const found = findModelsDir();
if (found.dir === null) console.warn(`model_parity: SKIPPED — ${found.reason}`);

describe.skipIf(found.dir === null)('models from the exporter, in onnxruntime-web', () => {
  const { dir, from } = found as { dir: string; from: string };
  let networks: NetworkSet;
  let loadMs = 0;
  const progress: LoadProgress[] = [];

  beforeAll(async () => {
    const start = performance.now();
    networks = await loadModels(directoryUrl(dir), { fetch: diskFetch, onProgress: (p) => progress.push(p) });
    loadMs = performance.now() - start;
    console.log(`model_parity: ${dir} (${from}): 15 networks loaded in ${loadMs.toFixed(0)} ms (first load: includes starting the ORT wasm runtime), ${ortThreads()} thread(s)`);
  }, 120_000);
  afterAll(() => networks?.release());

  it('loads all 15, reporting byte progress up to the manifest sizes', () => {
    expect(networks.names).toEqual(NETWORK_NAMES);
    for (const entry of networks.manifest.networks) {
      const last = progress.filter((p) => p.file === entry.file).at(-1);
      expect(last, entry.file).toMatchObject({ loaded: entry.bytes, total: entry.bytes });
    }
    const overall = progress.map((p) => p.overall);
    expect(overall.every((value, i) => i === 0 || value >= overall[i - 1])).toBe(true);
    expect(overall.at(-1)).toBeCloseTo(1, 12);
  });

  it(`matches torch's outputs on the fixture (max |Δ| ≤ ${TOLERANCE})`, async () => {
    const fixture = JSON.parse(readFileSync(`${dir}/parity_fixture.json`, 'utf8')) as {
      format: string;
      expected: string;
      encoding: string;
      networks: FixtureNetwork[];
    };
    // v2 holds torch's forward pass as y (v1 held Python onnxruntime's, which compared the web with onnxruntime only).
    expect([fixture.format, fixture.expected, fixture.encoding]).toEqual(['homunculus-parity v2', 'torch', 'base64 little-endian float32, row-major']);
    expect(fixture.networks.map((n) => n.name).sort()).toEqual([...NETWORK_NAMES].sort());
    const worst: { name: string; delta: number }[] = [];
    for (const net of fixture.networks) {
      const entry = networks.entry(net.name);
      expect([entry.input.name, entry.output.name, entry.input.shape[1], entry.output.shape[1]]).toEqual([
        net.input,
        net.output,
        net.n_in,
        net.n_out,
      ]);
      const x = decodeFloats(net.x);
      const y = decodeFloats(net.y);
      expect([x.length, y.length]).toEqual([net.rows * net.n_in, net.rows * net.n_out]);
      const got = await networks.run(net.name, x, net.rows);
      expect(got.length).toBe(y.length);
      let delta = 0;
      for (let i = 0; i < y.length; i++) delta = Math.max(delta, Math.abs(got[i] - y[i]));
      worst.push({ name: net.name, delta });
      // The exporter's own check, Python onnxruntime against torch on the same rows.
      expect(net.onnxruntime_vs_torch, net.name).toBeLessThanOrEqual(TOLERANCE);
    }
    worst.sort((a, b) => b.delta - a.delta);
    console.log(`model_parity: onnxruntime-web vs torch, worst |Δ| ${worst[0].delta.toExponential(2)} (${worst[0].name}); per network: ${worst.map((w) => `${w.name} ${w.delta.toExponential(1)}`).join(', ')}`);
    for (const { name, delta } of worst) expect(delta, name).toBeLessThanOrEqual(TOLERANCE);
  });

  it('times one row per network and a whole tick (medians after warm-up, for the bench)', async () => {
    const inputs = networks.names.map((name) => new Float32Array(networks.inputWidth(name)).fill(0.25));
    const tick = async () => {
      for (const [i, name] of networks.names.entries()) await networks.run(name, inputs[i]);
    };
    // The runtime's wasm starts on V8's baseline compiler and is tiered up while it runs:
    // the first ~2 s of ticks cost ~20× the steady state. Time the steady state.
    const warmStart = performance.now();
    let warmTicks = 0;
    while (performance.now() - warmStart < 2000 && warmTicks < 300) {
      await tick();
      warmTicks++;
    }
    const timings: string[] = [];
    for (const name of ['foveation_left', 'perception_left_eye_left_arm', 'motor_neck', 'motor_left_arm']) {
      const input = inputs[networks.names.indexOf(name as never)];
      const times: number[] = [];
      for (let i = 0; i < 50; i++) {
        const start = performance.now();
        await networks.run(name, input);
        times.push(performance.now() - start);
      }
      timings.push(`${name} ${median(times).toFixed(3)} ms`);
    }
    // Wall time and this process's CPU time (the machine may be shared) per tick.
    const wall: number[] = [];
    const cpu: number[] = [];
    for (let round = 0; round < 50; round++) {
      const cpuStart = process.cpuUsage();
      const start = performance.now();
      await tick();
      wall.push(performance.now() - start);
      const used = process.cpuUsage(cpuStart);
      cpu.push((used.user + used.system) / 1000);
    }
    timings.push(`all 15 in turn ${median(wall).toFixed(3)} ms wall, ${median(cpu).toFixed(3)} ms CPU`);
    console.log(`model_parity: one-row latency (${ortThreads()} thread, after ${warmTicks} warm-up ticks): ${timings.join(', ')}`);
  });

  it('refuses a wrong input length or a non-finite input, naming the network', async () => {
    await expect(networks.run('motor_neck', new Float32Array(265))).rejects.toThrow(
      "motor_neck: input 'error_activations' has 265 values, expected 266",
    );
    await expect(networks.run('motor_left_arm', new Float32Array(46 * 2), 3)).rejects.toThrow('expected 3 rows × 46 = 138');
    const onv = new Float32Array(10800);
    onv[3601] = Number.NaN;
    await expect(networks.run('foveation_right', onv)).rejects.toThrow('foveation_right: input[3601] is NaN (row 0, column 3601)');
    onv[3601] = Number.POSITIVE_INFINITY;
    await expect(networks.run('foveation_right', onv)).rejects.toThrow('input[3601] is Infinity');
    await expect(networks.run('motor_torso', new Float32Array(3))).rejects.toThrow("Unknown network 'motor_torso'");
    await expect(networks.run('motor_neck', [0, 1] as unknown as Float32Array)).rejects.toThrow('must be a Float32Array, got Array');
  });
});
