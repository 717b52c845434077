/**
 * How the fast-check properties of tests/unit/fuzz_*.test.ts run, and the awkward values they
 * share. `npm test` runs each property's own small number of cases from a random seed (printed
 * with any failure, with the shrunk counterexample); `npm run fuzz` (scripts/fuzz.mjs) runs
 * them long through the environment:
 *
 *   HOMUNCULUS_FUZZ_RUNS    cases per property (replaces each property's default)
 *   HOMUNCULUS_FUZZ_SEED    the fast-check seed (an integer)
 *   HOMUNCULUS_FUZZ_STATS   a file that every property that passed appends one JSON line to:
 *                           { property, runs, seed, ms }
 */
import { appendFileSync } from 'node:fs';
import fc from 'fast-check';

const RUNS = process.env.HOMUNCULUS_FUZZ_RUNS === undefined ? null : Number(process.env.HOMUNCULUS_FUZZ_RUNS);
const SEED = process.env.HOMUNCULUS_FUZZ_SEED === undefined ? null : Number(process.env.HOMUNCULUS_FUZZ_SEED);
const STATS = process.env.HOMUNCULUS_FUZZ_STATS;

/**
 * Check `property` over `defaultRuns` cases (or HOMUNCULUS_FUZZ_RUNS); throws fast-check's
 * report (seed, counterexample) on a failure; records the run for `npm run fuzz`.
 */
export function checkProperty<T>(name: string, property: fc.IProperty<T> | fc.IAsyncProperty<T>, defaultRuns: number): void | Promise<void> {
  const runs = RUNS ?? defaultRuns;
  const seed = SEED ?? (Date.now() ^ (Math.random() * 0x100000000)) | 0;
  const started = performance.now();
  const record = () => {
    if (STATS) appendFileSync(STATS, `${JSON.stringify({ property: name, runs, seed, ms: Math.round(performance.now() - started) })}\n`);
  };
  const params = { numRuns: runs, seed, endOnFailure: false };
  if (property.isAsync()) return fc.assert(property as fc.IAsyncProperty<T>, params).then(record);
  fc.assert(property as fc.IProperty<T>, params);
  record();
}

/** JavaScript values that are none of the types an argument expects, or are at their edges. */
export const oddValue: fc.Arbitrary<unknown> = fc.oneof(
  fc.constantFrom<unknown>(
    Number.NaN,
    Infinity,
    -Infinity,
    -0,
    Number.MAX_VALUE,
    -Number.MAX_VALUE,
    Number.MIN_VALUE,
    2 ** 53 + 2,
    undefined,
    null,
    true,
    false,
    '',
    ' ',
    'NaN',
    '1',
    '0x10',
    [],
    {},
    [Number.NaN],
    [1, 2],
    [1, 2, 3, 4],
    ['1', '2', '3'],
    new Float64Array(3),
    10n,
    Symbol('odd'),
    () => 0,
    new Date(Number.NaN),
    Object.create(null),
    [Object.create(null), 0, 0],
    [10n, 0, 0],
  ),
  fc.double(),
  fc.integer(),
  fc.string(),
  fc.anything({ withBigInt: true, withNullPrototype: true, withBoxedValues: true, withTypedArray: true, withSparseArray: true, maxDepth: 2 }),
);

/** A finite number in [min, max] most of the time, otherwise an odd value. */
export function mostlyIn(min: number, max: number): fc.Arbitrary<unknown> {
  return fc.oneof({ weight: 3, arbitrary: fc.double({ min, max, noNaN: true }) }, { weight: 1, arbitrary: oddValue });
}

/** A point [x, y, z] with each coordinate mostly in [min, max], or an odd value in its place. */
export function mostlyPoint(min: number, max: number): fc.Arbitrary<unknown> {
  return fc.oneof({ weight: 3, arbitrary: fc.tuple(mostlyIn(min, max), mostlyIn(min, max), mostlyIn(min, max)) }, { weight: 1, arbitrary: oddValue });
}

/** One of `valid` most of the time, otherwise a near miss (case, padding, a cut) or an odd value. */
export function mostlyOneOf(valid: readonly string[]): fc.Arbitrary<unknown> {
  const pick = fc.constantFrom(...valid);
  return fc.oneof(
    { weight: 4, arbitrary: pick },
    { weight: 1, arbitrary: pick.map((s) => s.toUpperCase()) },
    { weight: 1, arbitrary: pick.map((s) => ` ${s}`) },
    { weight: 1, arbitrary: pick.map((s) => s.slice(0, -1)) },
    { weight: 1, arbitrary: oddValue },
  );
}

/** A value as a failure message shows it, whatever it is (symbols, BigInts, null-prototype objects). */
export function describeValue(value: unknown): string {
  try {
    if (typeof value === 'string') return JSON.stringify(value);
    if (typeof value === 'bigint') return `${value}n`;
    if (Array.isArray(value)) return `[${value.map(describeValue).join(', ')}]`;
    if (typeof value === 'object' && value !== null && Object.getPrototypeOf(value) === null) return `{__proto__: null, ${Object.keys(value).join(', ')}}`;
    if (typeof value === 'object' && value !== null && (Object.getPrototypeOf(value) === Object.prototype)) {
      return JSON.stringify(value, (_key, v) => (typeof v === 'bigint' ? `${v}n` : typeof v === 'number' && !Number.isFinite(v) ? String(v) : v));
    }
    return String(value);
  } catch {
    return Object.prototype.toString.call(value);
  }
}
