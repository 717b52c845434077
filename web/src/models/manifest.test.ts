import { describe, expect, it } from 'vitest';
import { ModelLoadError } from './load_error';
import { MANIFEST_FORMAT, NETWORK_NAMES, NETWORK_NUMBERS, checkManifest, parseManifest } from './manifest';

/** A manifest as export.py writes it, with the widths of docs/design.md's table. */
function validManifest() {
  const widths = (name: string): [number, number] => {
    if (name.startsWith('foveation')) return [10800, 2];
    if (name.startsWith('perception')) return [10800, 3];
    const m = name === 'motor_neck' ? 216 : name.endsWith('arm') ? 29 : 39;
    // [error, activations, proprioception (joint angles and speeds)] → Δa
    const joints = name === 'motor_neck' ? 24 : name.endsWith('arm') ? 7 : 6;
    return [m + (name === 'motor_neck' ? 2 : 3) + 2 * joints, m];
  };
  return {
    format: MANIFEST_FORMAT,
    config: 'tiny',
    networks: NETWORK_NAMES.map((name) => {
      const [nIn, nOut] = widths(name);
      return {
        name,
        number: NETWORK_NUMBERS[name],
        kind: name.startsWith('foveation') ? 'foveation' : name.startsWith('perception') ? 'limb_perception' : 'motor',
        file: `${name}.onnx`,
        sha256: 'e3d57203aa8224f05f7c16053a5c2026455d8eb3563056d0f43b4a262dca43b4',
        bytes: 1000,
        input: { name: 'x', shape: [null, nIn], dtype: 'float32', layout: '…' },
        output: { name: 'y', shape: [null, nOut], dtype: 'float32', layout: '…' },
        hidden: [16, 16],
        training: { samples: 100, validation_loss: 0.5, epochs: 3 },
        closed_loop: null,
      };
    }),
  };
}
// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the cases edit it freely
type Edit = (manifest: any) => void;

function problemOf(edit: Edit): string {
  const manifest = validManifest();
  edit(manifest);
  try {
    checkManifest(manifest);
  } catch (error) {
    expect(error).toBeInstanceOf(ModelLoadError);
    expect((error as ModelLoadError).file).toBe('manifest.json');
    return (error as Error).message;
  }
  throw new Error('the manifest was accepted');
}

describe('checkManifest', () => {
  it("accepts the exporter's shape and keeps extra fields", () => {
    const manifest = checkManifest(validManifest());
    expect(manifest.networks.map((n) => n.number)).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]);
    expect(manifest.networks[10]).toMatchObject({ name: 'motor_neck', closed_loop: null, input: { shape: [null, 266] } });
    expect(manifest.config).toBe('tiny');
  });

  it('names a missing or mistyped field by its path', () => {
    expect(problemOf((m) => delete m.networks[3].bytes)).toBe('manifest.json: networks[3].bytes missing');
    expect(problemOf((m) => (m.networks[3].bytes = '1000'))).toBe("manifest.json: networks[3].bytes is '1000', expected an integer");
    expect(problemOf((m) => (m.networks[3].bytes = 0))).toMatch('networks[3].bytes is 0, expected a positive byte count');
    expect(problemOf((m) => delete m.networks[0].input.layout)).toBe('manifest.json: networks[0].input.layout missing');
    expect(problemOf((m) => (m.networks[2].output = [2]))).toBe('manifest.json: networks[2].output is an array, expected an object');
    expect(problemOf((m) => delete m.networks[14].training.validation_loss)).toBe(
      'manifest.json: networks[14].training.validation_loss missing',
    );
    expect(problemOf((m) => (m.networks[1].training.samples = 1.5))).toMatch('networks[1].training.samples is 1.5 (number), expected an integer');
    expect(problemOf((m) => (m.networks[4].hidden = [16, -1]))).toMatch('networks[4].hidden[1] is -1 (number)');
    expect(problemOf((m) => (m.networks = {}))).toBe('manifest.json: networks is an object, expected an array');
    expect(problemOf((m) => (m.networks[7] = null))).toBe('manifest.json: networks[7] is null, expected an object');
  });

  it('checks the format string', () => {
    expect(problemOf((m) => delete m.format)).toBe('manifest.json: format missing');
    expect(problemOf((m) => (m.format = 'homunculus-models v2'))).toMatch(
      "format is 'homunculus-models v2', expected 'homunculus-models v1'",
    );
  });

  it('wants shapes [null, n] of float32', () => {
    expect(problemOf((m) => (m.networks[10].input.shape = [1, 218]))).toMatch('networks[10].input.shape is [1,218], expected [null, n]');
    expect(problemOf((m) => (m.networks[10].input.shape = [null, 0]))).toMatch('networks[10].input.shape is [null,0]');
    expect(problemOf((m) => (m.networks[10].output.shape = [null, 216, 1]))).toMatch('networks[10].output.shape is [null,216,1]');
    expect(problemOf((m) => (m.networks[10].output.dtype = 'float16'))).toMatch("networks[10].output.dtype is 'float16', expected 'float32'");
  });

  it('wants the 15 networks of docs/design.md, each once, with its thesis number', () => {
    expect(problemOf((m) => m.networks.pop())).toMatch('networks has 14 entries, expected 15');
    expect(problemOf((m) => (m.networks[0].name = 'foveation_center'))).toMatch("networks[0].name 'foveation_center' is not one of the 15 networks");
    expect(problemOf((m) => (m.networks[0].number = 6))).toBe('manifest.json: networks[0].number is 6, but foveation_left is thesis network 1');
    expect(problemOf((m) => (m.networks[5] = { ...m.networks[0] }))).toBe("manifest.json: networks[5].name 'foveation_left' repeats networks[0].name");
    expect(problemOf((m) => (m.networks[2].kind = 'reflex'))).toMatch("networks[2].kind is 'reflex', expected one of foveation, limb_perception, motor");
  });

  it('wants plain file names and sha256 hex', () => {
    expect(problemOf((m) => (m.networks[6].file = '../secret.onnx'))).toMatch("networks[6].file '../secret.onnx' is not a plain '<name>.onnx' file name");
    expect(problemOf((m) => (m.networks[6].file = 'https://cdn.example/x.onnx'))).toMatch('networks[6].file');
    expect(problemOf((m) => (m.networks[6].sha256 = 'E3D5'))).toMatch("networks[6].sha256 'E3D5' is not 64 lowercase hex digits");
  });

  it('parseManifest names a JSON syntax error', () => {
    expect(() => parseManifest('{"format": ')).toThrow(/^manifest\.json: not valid JSON \(/);
    expect(() => parseManifest('[]')).toThrow('manifest.json: (the top level) is an array, expected an object');
  });
});
