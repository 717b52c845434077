/**
 * The manifest of the 15 controller networks (thesis ch. 4; docs/design.md, the 15 networks)
 * and its validation: one contract with two readers' ends. The writer is the training
 * exporter (training/training/export.py, `export_all`), which puts it beside the ONNX files
 * as `manifest.json`; this module is the web loader's check of it. The shipped set lives
 * in public/models/ (served as `models/` relative to the page).
 *
 * The contract, `format: "homunculus-models v1"`:
 *
 *   { format, config?, created?, torch?, onnxruntime?, total_bytes?,
 *     networks: [15 × {
 *       name       one of NETWORK_NUMBERS' keys, unique
 *       number     its thesis number (1…15, unique; must match the name as in docs/design.md)
 *       kind       'foveation' | 'limb_perception' | 'motor'
 *       file       '<name>.onnx', a plain file name beside manifest.json
 *       sha256     64 lowercase hex digits of the file's bytes
 *       bytes      the file's size (bytes), a positive integer
 *       input, output: { name (the ONNX value name), shape [null, n] (null = batch rows,
 *                        n > 0 values per row), dtype 'float32', layout (prose) }
 *       hidden     hidden-layer widths, positive integers
 *       training   { samples (integer), validation_loss (number), … }
 *       …          further fields (normalisation, closed_loop, …) are carried, not checked
 *     }] }
 *
 * Every problem is a ModelLoadError on 'manifest.json' naming the field by its path,
 * e.g. "manifest.json: networks[3].bytes missing".
 */
import { ModelLoadError } from './load_error';
import { jsonOrString, safeString } from '../sim/show_value';

export const MANIFEST_FORMAT = 'homunculus-models v1';
export const MANIFEST_FILE = 'manifest.json';

/** Thesis number of each network (docs/design.md, thesis Fig. 4.13). */
export const NETWORK_NUMBERS = {
  foveation_left: 1,
  perception_right_eye_left_arm: 2,
  perception_right_eye_right_arm: 3,
  perception_right_eye_left_leg: 4,
  perception_right_eye_right_leg: 5,
  foveation_right: 6,
  perception_left_eye_left_arm: 7,
  perception_left_eye_right_arm: 8,
  perception_left_eye_left_leg: 9,
  perception_left_eye_right_leg: 10,
  motor_neck: 11,
  motor_left_arm: 12,
  motor_right_arm: 13,
  motor_left_leg: 14,
  motor_right_leg: 15,
} as const;
export type NetworkName = keyof typeof NETWORK_NUMBERS;
export const NETWORK_NAMES = Object.keys(NETWORK_NUMBERS) as NetworkName[];

export const NETWORK_KINDS = ['foveation', 'limb_perception', 'motor'] as const;
export type NetworkKind = (typeof NETWORK_KINDS)[number];

/** One ONNX input or output: a float32 matrix of `rows × width` (shape [null, width]). */
export interface TensorSpec {
  name: string;
  shape: [null, number];
  dtype: 'float32';
  layout: string;
}

export interface NetworkEntry {
  name: NetworkName;
  number: number;
  kind: NetworkKind;
  file: string;
  sha256: string;
  bytes: number;
  input: TensorSpec;
  output: TensorSpec;
  hidden: number[];
  training: { samples: number; validation_loss: number; [key: string]: unknown };
  [key: string]: unknown;
}

export interface Manifest {
  format: typeof MANIFEST_FORMAT;
  networks: NetworkEntry[];
  [key: string]: unknown;
}

/** Parse and check manifest.json's text; throws a ModelLoadError naming the bad field. */
export function parseManifest(text: string): Manifest {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (cause) {
    throw new ModelLoadError(MANIFEST_FILE, `not valid JSON (${(cause as Error).message})`, { cause });
  }
  return checkManifest(json);
}

/** Check an already-parsed manifest; returns it typed, or throws naming the bad field. */
export function checkManifest(json: unknown): Manifest {
  const root = record(json, '(the top level)');
  const format = field(root, 'format', '', 'string');
  if (format !== MANIFEST_FORMAT) {
    fail('format', `is ${show(format)}, expected '${MANIFEST_FORMAT}' (a manifest from another exporter version?)`);
  }
  const networks = field(root, 'networks', '', 'array') as unknown[];
  if (networks.length !== NETWORK_NAMES.length) {
    fail('networks', `has ${networks.length} entries, expected ${NETWORK_NAMES.length} (one per network of docs/design.md)`);
  }
  const entries = networks.map((value, index) => checkEntry(value, `networks[${index}]`));
  const seenNames = new Map<string, string>();
  const seenNumbers = new Map<number, string>();
  entries.forEach((entry, index) => {
    const at = `networks[${index}]`;
    const nameTwin = seenNames.get(entry.name);
    if (nameTwin) fail(`${at}.name`, `'${entry.name}' repeats ${nameTwin}.name`);
    const numberTwin = seenNumbers.get(entry.number);
    if (numberTwin) fail(`${at}.number`, `${entry.number} repeats ${numberTwin}.number`);
    seenNames.set(entry.name, at);
    seenNumbers.set(entry.number, at);
  });
  return root as Manifest;
}

function checkEntry(value: unknown, at: string): NetworkEntry {
  const entry = record(value, at);
  const name = field(entry, 'name', at, 'string') as string;
  if (!(name in NETWORK_NUMBERS)) {
    fail(`${at}.name`, `'${name}' is not one of the 15 networks (${NETWORK_NAMES.join(', ')})`);
  }
  const number = field(entry, 'number', at, 'integer') as number;
  const expected = NETWORK_NUMBERS[name as NetworkName];
  if (number !== expected) fail(`${at}.number`, `is ${number}, but ${name} is thesis network ${expected}`);
  const kind = field(entry, 'kind', at, 'string');
  if (!(NETWORK_KINDS as readonly unknown[]).includes(kind)) {
    fail(`${at}.kind`, `is ${show(kind)}, expected one of ${NETWORK_KINDS.join(', ')}`);
  }
  const file = field(entry, 'file', at, 'string') as string;
  // A plain name beside manifest.json: no directories, no URL tricks.
  if (!/^[A-Za-z0-9_.-]+\.onnx$/.test(file) || file.startsWith('.')) {
    fail(`${at}.file`, `${show(file)} is not a plain '<name>.onnx' file name`);
  }
  const sha256 = field(entry, 'sha256', at, 'string') as string;
  if (!/^[0-9a-f]{64}$/.test(sha256)) fail(`${at}.sha256`, `${show(sha256)} is not 64 lowercase hex digits`);
  const bytes = field(entry, 'bytes', at, 'integer') as number;
  if (bytes <= 0) fail(`${at}.bytes`, `is ${bytes}, expected a positive byte count`);
  checkTensor(entry, 'input', at);
  checkTensor(entry, 'output', at);
  const hidden = field(entry, 'hidden', at, 'array') as unknown[];
  // An index loop, not forEach: a hole of a sparse array (which JSON cannot give, but a caller's
  // object can) is refused as undefined rather than skipped.
  for (let i = 0; i < hidden.length; i++) {
    const width = hidden[i];
    if (!Number.isInteger(width) || (width as number) <= 0) {
      fail(`${at}.hidden[${i}]`, `is ${show(width)}, expected a positive integer layer width`);
    }
  }
  const training = record(field(entry, 'training', at, 'object'), `${at}.training`);
  field(training, 'samples', `${at}.training`, 'integer');
  field(training, 'validation_loss', `${at}.training`, 'number');
  return entry as NetworkEntry;
}

function checkTensor(entry: Record<string, unknown>, key: 'input' | 'output', at: string): void {
  const path = `${at}.${key}`;
  const tensor = record(field(entry, key, at, 'object'), path);
  field(tensor, 'name', path, 'string');
  const shape = field(tensor, 'shape', path, 'array') as unknown[];
  const width = shape[1];
  if (shape.length !== 2 || shape[0] !== null || !Number.isInteger(width) || (width as number) <= 0) {
    fail(`${path}.shape`, `is ${jsonOrString(shape)}, expected [null, n] (batch rows × n > 0 values)`);
  }
  const dtype = field(tensor, 'dtype', path, 'string');
  if (dtype !== 'float32') fail(`${path}.dtype`, `is ${show(dtype)}, expected 'float32'`);
  field(tensor, 'layout', path, 'string');
}

type FieldType = 'string' | 'number' | 'integer' | 'array' | 'object';
const EXPECTED: Record<FieldType, string> = {
  string: 'a string',
  number: 'a finite number',
  integer: 'an integer',
  array: 'an array',
  object: 'an object',
};

/** `object[key]`, which must exist and be of `type`; `at` is the path of `object`. */
function field(object: Record<string, unknown>, key: string, at: string, type: FieldType): unknown {
  const path = at ? `${at}.${key}` : key;
  if (!(key in object) || object[key] === undefined) fail(path, 'missing');
  const value = object[key];
  const ok =
    type === 'array'
      ? Array.isArray(value)
      : type === 'object'
        ? typeof value === 'object' && value !== null && !Array.isArray(value)
        : type === 'integer'
          ? Number.isInteger(value)
          : type === 'number'
            ? typeof value === 'number' && Number.isFinite(value)
            : typeof value === type;
  if (!ok) fail(path, `is ${show(value)}, expected ${EXPECTED[type]}`);
  return value;
}

function record(value: unknown, at: string): Record<string, unknown> {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) fail(at, `is ${show(value)}, expected an object`);
  return value as Record<string, unknown>;
}

function fail(path: string, problem: string): never {
  throw new ModelLoadError(MANIFEST_FILE, `${path} ${problem}`);
}

/** A value as the message shows it: strings quoted, long ones cut, types named. */
function show(value: unknown): string {
  if (typeof value === 'string') return `'${value.length > 40 ? `${value.slice(0, 40)}…` : value}'`;
  if (Array.isArray(value)) return 'an array';
  if (value === null) return 'null';
  if (typeof value === 'object') return 'an object';
  return `${safeString(value)} (${typeof value})`;
}
