/**
 * URL parameters of the app page, parsed and validated in one place.
 *
 *   ?renderer=auto|webgpu|webgl2   graphics backend (auto: WebGPU where available, else WebGL2)
 *   ?scene=<name>                  a scene from the registry in scenes/index.ts
 *   ?speed=<number>                time scale in [0.1, 2] (simulated s per wall s; default 1)
 *
 * A bad value never stops the page: it falls back to the default and yields a
 * problem message (naming the bad value) for the status line.
 */

import { TIME_SCALE_LIMITS } from './loop';

/** Graphics backend the user asked for. */
export const RENDERER_PREFERENCES = ['auto', 'webgpu', 'webgl2'] as const;
export type RendererPreference = (typeof RENDERER_PREFERENCES)[number];

/** The validated, typed parameters of one page load. */
export interface AppParams {
  renderer: RendererPreference;
  scene: string;
  /** Time scale: simulated s per wall-clock s. */
  speed: number;
}

/** Result of parsing: the usable params plus human-readable problems (empty when all good). */
export interface ParsedParams {
  params: AppParams;
  problems: string[];
}

/**
 * Parse a query string (`location.search`, with or without the leading '?').
 * @param sceneNames names in the scene registry; the first is the default scene.
 */
export function parseParams(search: string, sceneNames: readonly string[]): ParsedParams {
  if (sceneNames.length === 0) throw new Error('parseParams: the scene registry is empty');
  const query = new URLSearchParams(search);
  const problems: string[] = [];

  const renderer = pickOne(query, 'renderer', RENDERER_PREFERENCES, 'auto', problems);
  const scene = pickOne(query, 'scene', sceneNames, sceneNames[0], problems);
  const speed = pickNumber(query, 'speed', TIME_SCALE_LIMITS, 1, problems);
  return { params: { renderer, scene, speed }, problems };
}

/** Read `key` as a number and accept it only within [min, max]. */
function pickNumber(
  query: URLSearchParams,
  key: string,
  [min, max]: readonly [number, number],
  fallback: number,
  problems: string[],
): number {
  const raw = query.get(key);
  if (raw === null) return fallback;
  const value = raw.trim() === '' ? NaN : Number(raw);
  if (value >= min && value <= max) return value;
  problems.push(
    `Bad ${key} ${JSON.stringify(raw)} in the URL (expected a number from ${min} to ${max}); using ${fallback}.`,
  );
  return fallback;
}

/** Read `key` and accept it only if it is one of `allowed` (case-insensitive). */
function pickOne<T extends string>(
  query: URLSearchParams,
  key: string,
  allowed: readonly T[],
  fallback: T,
  problems: string[],
): T {
  const raw = query.get(key);
  if (raw === null) return fallback;
  const wanted = raw.trim().toLowerCase();
  const match = allowed.find((name) => name.toLowerCase() === wanted);
  if (match !== undefined) return match;
  problems.push(
    `Unknown ${key} ${JSON.stringify(raw)} in the URL (expected one of: ${allowed.join(', ')}); ` +
      `using ${JSON.stringify(fallback)}.`,
  );
  return fallback;
}
