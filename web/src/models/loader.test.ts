// The loader's logic with a stand-in runtime and server, so it runs without exported models
// (tests/unit/model_parity.test.ts and model_rejection.test.ts use the real ones): progress,
// every check after the download, the messages, and clean-up after a failure.
import { createHash } from 'node:crypto';
import { describe, expect, it } from 'vitest';
import { ModelLoadError } from './load_error';
import { type LoadOptions, type LoadProgress, loadModels } from './loader';
import { MANIFEST_FORMAT, NETWORK_NAMES, NETWORK_NUMBERS, type NetworkEntry } from './manifest';
import type { OrtRuntime } from './ort_runtime';

const BASE = 'https://example.test/models/';

interface FakeModel {
  inputs: { name: string; shape: (number | string)[] }[];
  outputs: { name: string; shape: (number | string)[] }[];
  /** What run() returns per row (default: zeros of the output width). */
  output?: (rows: number) => Float32Array;
  /** create() rejects with this message. */
  refuse?: string;
}

/** A model set of small random files, a fetch serving it, and a runtime that fakes sessions. */
function fakeSet(edit: (name: string, model: FakeModel, entry: NetworkEntry) => void = () => {}) {
  const files = new Map<string, Uint8Array>();
  const models = new Map<string, FakeModel>(); // by sha256
  const entries = NETWORK_NAMES.map((name, index) => {
    const bytes = new Uint8Array(2000 + 100 * index).map((_, i) => (i * 131 + index * 17) & 0xff);
    const [nIn, nOut] = name.startsWith('motor') ? [32, 29] : [10800, name.startsWith('foveation') ? 2 : 3];
    const entry = {
      name,
      number: NETWORK_NUMBERS[name],
      kind: name.startsWith('motor') ? 'motor' : name.startsWith('foveation') ? 'foveation' : 'limb_perception',
      file: `${name}.onnx`,
      sha256: createHash('sha256').update(bytes).digest('hex'),
      bytes: bytes.length,
      input: { name: 'x', shape: [null, nIn], dtype: 'float32', layout: '' },
      output: { name: 'y', shape: [null, nOut], dtype: 'float32', layout: '' },
      hidden: [8],
      training: { samples: 10, validation_loss: 1 },
    } as NetworkEntry;
    const model: FakeModel = {
      inputs: [{ name: 'x', shape: ['batch', nIn] }],
      outputs: [{ name: 'y', shape: ['batch', nOut] }],
    };
    edit(name, model, entry);
    files.set(entry.file, bytes);
    models.set(createHash('sha256').update(bytes).digest('hex'), model);
    return entry;
  });
  const manifest = { format: MANIFEST_FORMAT, networks: entries };

  const requested: string[] = [];
  const caches = new Set<string | undefined>();
  const fetch: NonNullable<LoadOptions['fetch']> = async (url, init) => {
    requested.push(url);
    caches.add(init?.cache);
    const name = url.slice(BASE.length);
    if (name === 'manifest.json') return new Response(JSON.stringify(manifest));
    const bytes = files.get(name);
    if (!bytes) return new Response('', { status: 404, statusText: 'Not Found' });
    // In 512-byte chunks, so progress comes several times per file.
    let offset = 0;
    const body = new ReadableStream<Uint8Array>({
      pull(controller) {
        if (offset >= bytes.length) return controller.close();
        controller.enqueue(bytes.slice(offset, offset + 512));
        offset += 512;
      },
    });
    return new Response(body);
  };

  let open = 0;
  class Tensor {
    constructor(
      readonly type: string,
      readonly data: Float32Array,
      readonly dims: number[],
    ) {}
  }
  const ort = {
    Tensor,
    InferenceSession: {
      create: async (bytes: Uint8Array) => {
        const model = models.get(createHash('sha256').update(bytes).digest('hex'))!;
        if (model.refuse) throw new Error(model.refuse);
        open++;
        const meta = (v: { name: string; shape: (number | string)[] }) => ({ ...v, isTensor: true, type: 'float32' });
        return {
          inputNames: model.inputs.map((v) => v.name),
          outputNames: model.outputs.map((v) => v.name),
          inputMetadata: model.inputs.map(meta),
          outputMetadata: model.outputs.map(meta),
          run: async (feeds: Record<string, Tensor>) => {
            const rows = Object.values(feeds)[0].dims[0];
            const width = Number(model.outputs[0].shape[1]);
            return { [model.outputs[0].name]: { data: model.output?.(rows) ?? new Float32Array(rows * width) } };
          },
          release: async () => void open--,
        };
      },
    },
  } as unknown as OrtRuntime;
  return { manifest, files, fetch, ort, requested, caches, openSessions: () => open };
}

async function loadError(set: ReturnType<typeof fakeSet>, base = BASE): Promise<ModelLoadError> {
  const error = await loadModels(base, { fetch: set.fetch, ort: set.ort }).then(
    () => null,
    (e: unknown) => e,
  );
  expect(error).toBeInstanceOf(ModelLoadError);
  expect(set.openSessions(), 'sessions left open').toBe(0);
  return error as ModelLoadError;
}

describe('loadModels (stand-in runtime and server)', () => {
  it('loads the 15, reporting byte progress per file and overall', async () => {
    const set = fakeSet();
    const progress: LoadProgress[] = [];
    const networks = await loadModels('https://example.test/models', {
      fetch: set.fetch,
      ort: set.ort,
      onProgress: (p) => progress.push(p),
    });
    expect(networks.names).toEqual(NETWORK_NAMES);
    expect(set.requested[0]).toBe(`${BASE}manifest.json`);
    expect([...set.caches]).toEqual(['no-cache']); // never a stale model beside a new manifest
    const total = set.manifest.networks.reduce((sum, e) => sum + e.bytes, 0);
    for (const entry of set.manifest.networks) {
      const mine = progress.filter((p) => p.file === entry.file);
      expect(mine.length).toBeGreaterThan(2);
      expect(mine.every((p) => p.total === entry.bytes)).toBe(true);
      expect(mine.at(-1)!.loaded).toBe(entry.bytes);
    }
    expect(progress.at(-1)!.overall).toBe(1);
    expect(progress.every((p, i) => i === 0 || p.overall >= progress[i - 1].overall)).toBe(true);
    expect(Math.round(progress[0].overall * total)).toBe(progress[0].loaded);
    expect(await networks.run('motor_left_arm', new Float32Array(32))).toEqual(new Float32Array(29));
    await networks.release();
    expect(set.openSessions()).toBe(0);
    await expect(networks.run('motor_left_arm', new Float32Array(32))).rejects.toThrow('released');
  });

  it('names a model whose batch dimension is fixed', async () => {
    const set = fakeSet((name, model) => {
      if (name === 'motor_neck') model.inputs[0] = { name: 'x', shape: [1, 32] };
    });
    expect((await loadError(set)).message).toBe("motor_neck.onnx: input 'x' has shape [1,32], manifest says [null,32]");
  });

  it('names extra or renamed inputs and outputs', async () => {
    let set = fakeSet((name, model) => {
      if (name === 'foveation_left') model.inputs.push({ name: 'z', shape: ['batch', 1] });
    });
    expect((await loadError(set)).message).toBe("foveation_left.onnx: model inputs are ['x', 'z'], manifest says 'x'");
    set = fakeSet((name, model) => {
      if (name === 'motor_left_leg') model.outputs[0].name = 'delta';
    });
    expect((await loadError(set)).message).toBe("motor_left_leg.onnx: model outputs are ['delta'], manifest says 'y'");
  });

  it('tells a refused model from a runtime that did not start', async () => {
    let set = fakeSet((name, model) => {
      if (name === 'motor_right_arm') model.refuse = "Can't create a session. ERROR_CODE: 7, ERROR_MESSAGE: Failed to load model because protobuf parsing failed.";
    });
    expect((await loadError(set)).message).toBe(
      "motor_right_arm.onnx: not a valid ONNX model (Can't create a session. ERROR_CODE: 7, ERROR_MESSAGE: Failed to load model because protobuf parsing failed.)",
    );
    set = fakeSet((name, model) => {
      if (name === 'motor_right_arm') model.refuse = 'no available backend found. ERR: [wasm] TypeError: Failed to fetch';
    });
    expect((await loadError(set)).message).toMatch(/^motor_right_arm\.onnx: onnxruntime-web could not open it \(no available backend/);
  });

  it('rejects a model whose trial run gives the wrong width or a NaN', async () => {
    let set = fakeSet((name, model) => {
      if (name === 'perception_left_eye_left_leg') model.output = () => new Float32Array(4);
    });
    expect((await loadError(set)).message).toBe('perception_left_eye_left_leg.onnx: a trial run on one row gave 4 values, manifest says 3');
    set = fakeSet((name, model) => {
      if (name === 'foveation_right') model.output = () => new Float32Array([0, Number.NaN]);
    });
    expect((await loadError(set)).message).toBe('foveation_right.onnx: a trial run on an all-zero row gave output[1] = NaN');
  });

  it('checks size and sha256 against the manifest', async () => {
    let set = fakeSet();
    set.files.get('motor_neck.onnx')![10] ^= 1;
    expect((await loadError(set)).message).toMatch(/^motor_neck\.onnx: sha256 mismatch \(manifest [0-9a-f]{12}…, file [0-9a-f]{12}…\)$/);
    set = fakeSet();
    set.files.set('motor_neck.onnx', new Uint8Array(5000));
    expect((await loadError(set)).message).toBe('motor_neck.onnx: has 5,000 bytes, manifest says 3,000');
  });

  it('names the URL of a 404 or a failed fetch', async () => {
    let set = fakeSet();
    set.files.delete('perception_right_eye_right_leg.onnx');
    let error: unknown = await loadError(set);
    expect((error as Error).message).toBe(`perception_right_eye_right_leg.onnx: HTTP 404 Not Found for ${BASE}perception_right_eye_right_leg.onnx`);
    const fallback = () => Promise.resolve(new Response('<!doctype html>', { headers: { 'content-type': 'text/html; charset=utf-8' } }));
    error = await loadModels(BASE, { fetch: fallback, ort: set.ort }).catch((e: Error) => e);
    expect((error as Error).message).toBe(`manifest.json: the server sent an HTML page for ${BASE}manifest.json, not the file (is it missing?)`);
    set = fakeSet();
    const offline = () => Promise.reject(new TypeError('Failed to fetch'));
    error = await loadModels(BASE, { fetch: offline, ort: set.ort }).catch((e: Error) => e);
    expect((error as Error).message).toBe(`manifest.json: could not fetch ${BASE}manifest.json (Failed to fetch)`);
  });

  it('names a download that breaks off', async () => {
    const set = fakeSet();
    const flaky: NonNullable<LoadOptions['fetch']> = async (url, init) => {
      if (!url.endsWith('/motor_left_leg.onnx')) return set.fetch(url, init);
      let sent = false;
      const body = new ReadableStream<Uint8Array>({
        pull(controller) {
          if (sent) return controller.error(new TypeError('network error'));
          controller.enqueue(new Uint8Array(1000));
          sent = true;
        },
      });
      return new Response(body);
    };
    const error = await loadModels(BASE, { fetch: flaky, ort: set.ort }).catch((e: Error) => e);
    expect((error as Error).message).toBe('motor_left_leg.onnx: download broke off after 1,000 bytes (network error)');
    expect(set.openSessions()).toBe(0);
  });

  it('needs an absolute base URL where there is no page to resolve against', async () => {
    const set = fakeSet();
    expect((await loadError(set, 'models/')).message).toMatch(/^manifest\.json: model directory 'models\/' is not a URL/);
  });
});

describe('NetworkSet.run', () => {
  it('checks the input and the output, naming the network', async () => {
    let calls = 0;
    let armCalls = 0;
    const set = fakeSet((name, model) => {
      // Finite for the load's trial run, then NaN.
      if (name === 'motor_right_leg') model.output = (rows) => new Float32Array(rows * 29).fill(calls++ === 0 ? 0 : Number.NaN);
      // Runs for the trial run, then the session throws.
      if (name === 'motor_left_arm') {
        model.output = (rows) => {
          if (armCalls++ > 0) throw new Error('Non-zero status code returned while running Gather node');
          return new Float32Array(rows * 29);
        };
      }
    });
    const networks = await loadModels(BASE, { fetch: set.fetch, ort: set.ort });
    expect(networks.inputWidth('motor_neck')).toBe(32);
    expect(networks.outputWidth('foveation_left')).toBe(2);
    expect((await networks.run('perception_left_eye_left_arm', new Float32Array(2 * 10800), 2)).length).toBe(6);
    await expect(networks.run('motor_neck', new Float32Array(31))).rejects.toThrow("motor_neck: input 'x' has 31 values, expected 32");
    await expect(networks.run('motor_neck', new Float32Array(32), 2)).rejects.toThrow('expected 2 rows × 32 = 64');
    await expect(networks.run('motor_neck', new Float32Array(0), 0)).rejects.toThrow('motor_neck: rows must be a positive integer, got 0');
    await expect(networks.run('motor_neck', new Float32Array(32).fill(Number.NEGATIVE_INFINITY))).rejects.toThrow(
      'motor_neck: input[0] is -Infinity (row 0, column 0); inputs must be finite',
    );
    await expect(networks.run('motor_neck', new Float64Array(32) as unknown as Float32Array)).rejects.toThrow(
      'motor_neck: input must be a Float32Array, got Float64Array',
    );
    await expect(networks.run('motor_right_leg', new Float32Array(32))).rejects.toThrow(
      'motor_right_leg: output[0] is NaN; the model produced a non-finite value',
    );
    await expect(networks.run('motor_left_arm', new Float32Array(32))).rejects.toThrow(
      'motor_left_arm: onnxruntime failed on this input (Non-zero status code returned while running Gather node)',
    );
    await expect(networks.run('neck', new Float32Array(32))).rejects.toThrow("Unknown network 'neck': expected one of foveation_left,");
    await networks.release();
  });
});
