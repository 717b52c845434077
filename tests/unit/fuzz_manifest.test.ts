//! The models manifest's reader (web/src/models/manifest.ts) under fuzzed input: arbitrary
//! text is refused with a ModelLoadError on manifest.json and nothing else; a valid manifest
//! with one checked field removed or given a wrong value (wrong type, out of range, NaN, ±∞,
//! a path in `file`, a wrong count or a repeat) is refused with a message naming that field
//! by its path; extra fields and a reordering are accepted.
import fc from 'fast-check';
import { describe, it } from 'vitest';
import { ModelLoadError } from '../../web/src/models/load_error';
import { MANIFEST_FORMAT, NETWORK_NAMES, NETWORK_NUMBERS, checkManifest, parseManifest } from '../../web/src/models/manifest';
import { checkProperty, describeValue, oddValue } from './fuzz_support';

type Json = Record<string, unknown>;

/** A manifest as the exporter writes it (training/training/export.py). */
function validManifest(): Json {
  return {
    format: MANIFEST_FORMAT,
    config: 'tiny',
    networks: NETWORK_NAMES.map((name) => ({
      name,
      number: NETWORK_NUMBERS[name],
      kind: name.startsWith('foveation') ? 'foveation' : name.startsWith('perception') ? 'limb_perception' : 'motor',
      file: `${name}.onnx`,
      sha256: 'e3d57203aa8224f05f7c16053a5c2026455d8eb3563056d0f43b4a262dca43b4',
      bytes: 1000,
      input: { name: 'x', shape: [null, 100], dtype: 'float32', layout: '…' },
      output: { name: 'y', shape: [null, 3], dtype: 'float32', layout: '…' },
      hidden: [16, 16],
      training: { samples: 100, validation_loss: 0.5, epochs: 3 },
      closed_loop: null,
    })),
  };
}

/** The checked fields of a network entry (relative path) and what each accepts. */
const ENTRY_FIELDS: Array<[string, (v: unknown) => boolean]> = [
  ['name', (v) => typeof v === 'string' && v in NETWORK_NUMBERS],
  ['number', () => false], // any other value than the entry's own number is refused
  ['kind', (v) => v === 'foveation' || v === 'limb_perception' || v === 'motor'],
  ['file', (v) => typeof v === 'string' && /^[A-Za-z0-9_-][A-Za-z0-9_.-]*\.onnx$/.test(v)],
  ['sha256', (v) => typeof v === 'string' && /^[0-9a-f]{64}$/.test(v)],
  ['bytes', (v) => Number.isInteger(v) && (v as number) > 0],
  ['input', () => false],
  ['output', () => false],
  ['input.name', (v) => typeof v === 'string'],
  ['output.name', (v) => typeof v === 'string'],
  ['input.shape', (v) => Array.isArray(v) && v.length === 2 && v[0] === null && Number.isInteger(v[1]) && v[1] > 0],
  ['output.shape', (v) => Array.isArray(v) && v.length === 2 && v[0] === null && Number.isInteger(v[1]) && v[1] > 0],
  ['input.dtype', (v) => v === 'float32'],
  ['output.dtype', (v) => v === 'float32'],
  ['input.layout', (v) => typeof v === 'string'],
  ['output.layout', (v) => typeof v === 'string'],
  ['hidden', (v) => Array.isArray(v) && v.every((w) => Number.isInteger(w) && w > 0)],
  ['hidden[0]', (v) => Number.isInteger(v) && (v as number) > 0],
  ['training', () => false],
  ['training.samples', (v) => Number.isInteger(v)],
  ['training.validation_loss', (v) => typeof v === 'number' && Number.isFinite(v)],
];

/** Values a field may be given: odd values, numbers of every kind, near-miss strings, paths. */
const wrongValue = fc.oneof(
  oddValue,
  fc.constantFrom<unknown>(0, -1, 1.5, 2 ** 31, '../x.onnx', '/etc/x.onnx', 'a/b.onnx', '.x.onnx', 'x.onnx?y=1', 'X.ONNX', 'E3D5'.repeat(16), 'e3d5'.repeat(15), [null], [null, 0], [null, -3], [null, 2.5], [1, 3], [null, 3, 1], 'float64'),
);

/** Sets `path` (dotted, with [i]) of `object` to `value`, or removes it for `undefined`… */
function setPath(object: Json, path: string, value: unknown, remove: boolean): void {
  const keys = path.replace(/\[(\d+)\]/g, '.$1').split('.');
  let at = object as Record<string, unknown>;
  for (const key of keys.slice(0, -1)) at = at[key] as Record<string, unknown>;
  const last = keys[keys.length - 1];
  if (remove) delete at[last];
  else at[last] = value;
}

/** One edit a manifest must be refused for: where (the path the message must name) and what. */
interface Defect {
  path: string;
  edit: (m: Json) => void;
  what: string;
}

const entryDefect: fc.Arbitrary<Defect> = fc
  .tuple(fc.nat({ max: NETWORK_NAMES.length - 1 }), fc.constantFrom(...ENTRY_FIELDS), fc.boolean(), wrongValue)
  .filter(([i, [field, valid], remove, value]) =>
    remove || !(valid(value) || (field === 'number' && value === NETWORK_NUMBERS[NETWORK_NAMES[i]])),
  )
  .map(([i, [field], remove, value]) => {
    const path = `networks[${i}].${field}`;
    return { path, edit: (m: Json) => setPath(m, path, value, remove), what: remove ? `${path} removed` : `${path} = ${describeValue(value)}` };
  });

const otherDefect: fc.Arbitrary<Defect> = fc.oneof(
  fc.tuple(fc.boolean(), wrongValue.filter((v) => v !== MANIFEST_FORMAT)).map(([remove, value]) => ({
    path: 'format',
    edit: (m: Json) => setPath(m, 'format', value, remove),
    what: remove ? 'format removed' : `format = ${describeValue(value)}`,
  })),
  fc.tuple(fc.boolean(), wrongValue.filter((v) => !Array.isArray(v))).map(([remove, value]) => ({
    path: 'networks',
    edit: (m: Json) => setPath(m, 'networks', value, remove),
    what: remove ? 'networks removed' : `networks = ${describeValue(value)}`,
  })),
  fc.nat({ max: 40 }).filter((n) => n !== NETWORK_NAMES.length).map((n) => ({
    path: 'networks',
    edit: (m: Json) => {
      const list = m.networks as Json[];
      m.networks = Array.from({ length: n }, (_, k) => structuredClone(list[k % list.length]));
    },
    what: `${n} networks`,
  })),
  fc.tuple(fc.nat({ max: NETWORK_NAMES.length - 1 }), wrongValue.filter((v) => typeof v !== 'object' || v === null || Array.isArray(v))).map(([i, value]) => ({
    path: `networks[${i}]`,
    edit: (m: Json) => setPath(m, `networks[${i}]`, value, false),
    what: `networks[${i}] = ${describeValue(value)}`,
  })),
  // Entry j a copy of entry i < j: its name repeats (or, the number checked first, matches).
  fc.tuple(fc.nat({ max: NETWORK_NAMES.length - 2 }), fc.nat({ max: NETWORK_NAMES.length - 1 })).map(([i, k]) => {
    const j = i + 1 + (k % (NETWORK_NAMES.length - 1 - i));
    return {
      path: `networks[${j}].name`,
      edit: (m: Json) => {
        const list = m.networks as Json[];
        list[j] = structuredClone(list[i]);
      },
      what: `networks[${j}] a copy of networks[${i}]`,
    };
  }),
);

/** A JSON value as the exporter might add it: any data. */
const extraValue = fc.jsonValue({ maxDepth: 2 });

describe('the manifest reader under fuzzed input', () => {
  it('refuses arbitrary text with a ModelLoadError on manifest.json and nothing else', () => {
    const valid = JSON.stringify(validManifest());
    checkProperty(
      'manifest: arbitrary or cut text refused as manifest.json',
      fc.property(
        fc.oneof(fc.string(), fc.string({ unit: 'binary' }), fc.json(), fc.nat({ max: valid.length - 1 }).map((cut) => valid.slice(0, cut))),
        (text) => {
          try {
            parseManifest(text);
          } catch (error) {
            if (!(error instanceof ModelLoadError && error.file === 'manifest.json' && error.message.startsWith('manifest.json: '))) throw error;
            return;
          }
          throw new Error(`accepted ${JSON.stringify(text.slice(0, 80))}`);
        },
      ),
      400,
    );
  });

  it('refuses one wrong or missing field, naming it by its path', () => {
    checkProperty(
      'manifest: a wrong field refused by its path',
      fc.property(fc.oneof(entryDefect, otherDefect), fc.boolean(), (defect, asText) => {
        const manifest = validManifest();
        defect.edit(manifest);
        let message = '';
        try {
          // Through the text only what JSON can carry (NaN and ±∞ become null, undefined is dropped).
          if (asText) parseManifest(JSON.stringify(manifest, (_k, v) => (typeof v === 'bigint' ? Number(v) : v)) ?? 'undefined');
          else checkManifest(manifest);
        } catch (error) {
          if (!(error instanceof ModelLoadError)) throw new Error(`${defect.what}: threw ${describeValue(error)}, not a ModelLoadError`);
          message = error.message;
        }
        if (message === '') {
          // A value JSON turns into an accepted one (e.g. a Date becomes a string) is not a defect of the text.
          if (asText) return;
          throw new Error(`${defect.what}: accepted`);
        }
        // The message names the field, or one inside it (a replaced object lacks its fields).
        const named = [' ', '.', '['].some((next) => message.startsWith(`manifest.json: ${defect.path}${next}`));
        if (!named) throw new Error(`${defect.what}: ${JSON.stringify(message)} does not name ${defect.path}`);
      }),
      400,
    );
  });

  it('accepts extra fields anywhere and the networks in any order', () => {
    checkProperty(
      'manifest: extra fields and any order accepted',
      fc.property(
        fc.array(fc.tuple(fc.constantFrom('', 'networks[0]', 'networks[7].input', 'networks[14].training'), fc.string({ minLength: 1 }), extraValue), { maxLength: 4 }),
        fc.shuffledSubarray([...NETWORK_NAMES.keys()], { minLength: NETWORK_NAMES.length }),
        (extras, order) => {
          const manifest = validManifest();
          const known = new Set(['format', 'networks', 'name', 'number', 'kind', 'file', 'sha256', 'bytes', 'input', 'output', 'hidden', 'training', 'shape', 'dtype', 'layout', 'samples', 'validation_loss']);
          for (const [at, key, value] of extras) {
            if (known.has(key) || key === '__proto__') continue;
            const container = at === '' ? manifest : (at.replace(/\[(\d+)\]/g, '.$1').split('.').reduce((o, k) => o[k] as Json, manifest as Json));
            container[key] = value;
          }
          const list = manifest.networks as Json[];
          manifest.networks = order.map((k) => list[k]);
          checkManifest(manifest);
          parseManifest(JSON.stringify(manifest));
        },
      ),
      200,
    );
  });
});
