/**
 * How the sim/ modules call into the wasm package: every thrown value becomes an Error, and a
 * string argument is checked before wasm sees it (wasm would only say "expected a string").
 */
import { safeString } from './show_value';

/** Run a wasm call and rethrow anything it throws as an Error (wasm may throw strings). */
export function guard<T>(call: () => T): T {
  try {
    return call();
  } catch (thrown) {
    throw thrown instanceof Error ? thrown : new Error(messageOf(thrown));
  }
}

/** `value` if it is a string; otherwise a TypeError naming it. */
export function checkedString(name: string, value: unknown): string {
  if (typeof value !== 'string') throw new TypeError(`${name} must be a string, got ${safeString(value)} (${typeof value})`);
  return value;
}

/** The message of anything thrown. */
export function messageOf(thrown: unknown): string {
  return thrown instanceof Error ? thrown.message : safeString(thrown);
}
