//! The page API (web/src/app/page_api.ts, docs/api.md) under fuzzed arguments, over the real
//! wasm simulation (tests/unit/page_app_support.ts): a malformed argument throws an Error
//! whose message names it, and state() — with the sim's digest, targets, activations and the
//! GUI's params — is as it was (a refused setController also tells the status line, as
//! documented); an accepted call leaves only finite numbers in state(). Sequences of calls
//! keep all of that.
import fc from 'fast-check';
import { describe, it } from 'vitest';
import { apiCall, ARGUMENT_NAMES, WELL_TYPED, type ApiCall } from './page_api_calls';
import { createTestApp, type TestApp } from './page_app_support';
import { checkProperty, describeValue } from './fuzz_support';

/** The first non-finite number in `value` (deep), named by its path; null if there is none. */
function firstNonFinite(value: unknown, path = 'state()'): string | null {
  if (typeof value === 'number') return Number.isFinite(value) ? null : `${path} = ${value}`;
  if (value === null || typeof value !== 'object') return null;
  for (const [key, v] of Object.entries(value)) {
    const bad = firstNonFinite(v, `${path}.${key}`);
    if (bad !== null) return bad;
  }
  return null;
}

/** Deep equality where NaN equals NaN (the snapshots hold numbers, strings, arrays and plain objects). */
function same(a: unknown, b: unknown): boolean {
  if (Object.is(a, b)) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  const [ka, kb] = [Object.keys(a), Object.keys(b)];
  return ka.length === kb.length && ka.every((k) => same((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k]));
}

/** Where two snapshots differ first (a path), for the failure message. */
function difference(a: unknown, b: unknown, path = ''): string {
  if (typeof a === 'object' && a !== null && typeof b === 'object' && b !== null) {
    for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) {
      const av = (a as Record<string, unknown>)[k];
      const bv = (b as Record<string, unknown>)[k];
      if (!same(av, bv)) return difference(av, bv, `${path}.${k}`);
    }
  }
  return `${path}: ${describeValue(a)} → ${describeValue(b)}`;
}

/** Runs `call` on `app` and checks it (module header); throws describing a failure. */
async function checkCall(app: TestApp, call: ApiCall): Promise<void> {
  const shown = `${call.method}(${call.args.map(describeValue).join(', ')})`;
  const before = app.snapshot();
  const warningsBefore = app.warnings.length;
  let refusal: unknown = null;
  try {
    await (app.api as unknown as Record<string, (...a: unknown[]) => unknown>)[call.method](...call.args);
  } catch (error) {
    refusal = error ?? new Error('(nothing)');
  }
  if (refusal !== null) {
    if (!(refusal instanceof Error)) throw new Error(`${shown} threw ${describeValue(refusal)}, not an Error`);
    const names = ARGUMENT_NAMES[call.method];
    if (!names.some((n) => refusal.message.includes(n))) throw new Error(`${shown} threw ${JSON.stringify(refusal.message)}, naming none of ${names.join(', ')}`);
    // A refused controller is also shown in the status line (docs/api.md, setController): that
    // warning is the one change allowed, and is taken back before comparing.
    if (call.method === 'setController') app.warnings.splice(warningsBefore);
    const after = app.snapshot();
    if (!same(before, after)) throw new Error(`${shown} was refused (${refusal.message}) but changed ${difference(before, after)}`);
    return;
  }
  if (!WELL_TYPED[call.method](call.args)) throw new Error(`${shown} was accepted, but its arguments are not of the documented types`);
  const bad = firstNonFinite(app.snapshot());
  if (bad !== null) throw new Error(`after ${shown}: ${bad}`);
}

describe('the page API under fuzzed arguments', () => {
  it('refuses a malformed argument by name with the state kept, and keeps numbers finite otherwise', async () => {
    await checkProperty(
      'page API: one call',
      fc.asyncProperty(apiCall, async (call) => {
        const app = await createTestApp();
        try {
          await checkCall(app, call);
        } finally {
          app.free();
        }
      }),
      60,
    );
  });

  it('keeps that through a sequence of calls', async () => {
    await checkProperty(
      'page API: call sequences',
      fc.asyncProperty(fc.array(apiCall, { minLength: 1, maxLength: 10 }), async (calls) => {
        const app = await createTestApp();
        try {
          for (const call of calls) await checkCall(app, call);
        } finally {
          app.free();
        }
      }),
      15,
    );
  });
});
