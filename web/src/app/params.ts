/**
 * URL parameters of the app page, parsed and validated in one place.
 *
 *   ?renderer=auto|webgpu|webgl2   graphics backend (auto: WebGPU where available, else WebGL2)
 *   ?scene=<name>                  a scene from the registry in scenes/index.ts
 *   ?speed=<number>                time scale in [0.1, 2] (simulated s per wall s; default 1)
 *   ?controller=dnn|oracle|none    the controller to start with (default the scene's own)
 *   ?panels=retina,plots|none      the panels shown (default: the retina panels, and the plots
 *                                  on a wide page); `map` names the retina panel too, which
 *                                  carries each eye's retino-cortical map beside its retina
 *   ?skin=1|0                      start with the translucent skin over the skeleton shown
 *                                  (the display toggle `skin`; also true|false, on|off)
 *   ?eye=thesis|main_sequence      how the eyes move: the thesis's 900°/s (default) or saccades
 *                                  of human duration and peak speed (docs/fidelity.md)
 *
 * A bad value never stops the page: it falls back to the default and yields a
 * problem message (naming the bad value) for the status line.
 */

import { TIME_SCALE_LIMITS } from './loop';
import { EYE_MOTIONS, type EyeMotion } from '../sim/sim_types';

/** Graphics backend the user asked for. */
export const RENDERER_PREFERENCES = ['auto', 'webgpu', 'webgl2'] as const;
export type RendererPreference = (typeof RENDERER_PREFERENCES)[number];

/** The controllers a page may start with. */
export const START_CONTROLLERS = ['dnn', 'oracle', 'none'] as const;
export type StartController = (typeof START_CONTROLLERS)[number];
/** The values `skin` accepts, on and off. */
export const SWITCH_ON = ['1', 'true', 'on'] as const;
export const SWITCH_OFF = ['0', 'false', 'off'] as const;
/** The panels `panels` may name ('map' is the retina panel: each eye's map stands beside its retina). */
export const PANEL_NAMES = ['retina', 'map', 'plots'] as const;
export interface PanelChoice {
  retina: boolean;
  plots: boolean;
}

/** The validated, typed parameters of one page load. */
export interface AppParams {
  renderer: RendererPreference;
  scene: string;
  /** Time scale: simulated s per wall-clock s. */
  speed: number;
  /** The controller to start with, or null: the scene's own. */
  controller: StartController | null;
  /** The panels to show, or null: the defaults (the retina panels; the plots on a wide page). */
  panels: PanelChoice | null;
  /** Show the translucent skin from the start (the display toggle `skin`). */
  skin: boolean;
  /** How the eyes move (Simulation.setEyeMotion). */
  eye: EyeMotion;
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
export function parseParams(search: string | URLSearchParams, sceneNames: readonly string[], source = 'the URL'): ParsedParams {
  if (sceneNames.length === 0) throw new Error('parseParams: the scene registry is empty');
  const query = typeof search === 'string' ? new URLSearchParams(search) : search;
  const problems: string[] = [];

  const renderer = pickOne(query, 'renderer', RENDERER_PREFERENCES, 'auto', problems, source);
  const scene = pickOne(query, 'scene', sceneNames, sceneNames[0], problems, source);
  const speed = pickNumber(query, 'speed', TIME_SCALE_LIMITS, 1, problems, source);
  const controller = query.get('controller') === null ? null : pickOne(query, 'controller', START_CONTROLLERS, null, problems, source);
  const panels = pickPanels(query, problems, source);
  const skin = (SWITCH_ON as readonly string[]).includes(pickOne(query, 'skin', [...SWITCH_ON, ...SWITCH_OFF], '0', problems, source));
  const eye = pickOne(query, 'eye', EYE_MOTIONS, 'thesis', problems, source);
  return { params: { renderer, scene, speed, controller, panels, skin, eye }, problems };
}

/** `panels`: a comma-separated list of PANEL_NAMES, or `none`; null when not given or bad (the defaults). */
function pickPanels(query: URLSearchParams, problems: string[], source: string): PanelChoice | null {
  const raw = query.get('panels');
  if (raw === null) return null;
  const names = raw.split(',').map((name) => name.trim().toLowerCase()).filter((name) => name !== '');
  if (names.length === 1 && names[0] === 'none') return { retina: false, plots: false };
  const bad = names.filter((name) => !(PANEL_NAMES as readonly string[]).includes(name));
  if (bad.length > 0 || names.length === 0) {
    problems.push(
      `Bad panels ${JSON.stringify(raw)} in ${source} (expected none or a comma-separated list of ${PANEL_NAMES.join(', ')}); using the default panels.`,
    );
    return null;
  }
  return { retina: names.includes('retina') || names.includes('map'), plots: names.includes('plots') };
}

/** Read `key` as a number and accept it only within [min, max]. */
function pickNumber(
  query: URLSearchParams,
  key: string,
  [min, max]: readonly [number, number],
  fallback: number,
  problems: string[],
  source = 'the URL',
): number {
  const raw = query.get(key);
  if (raw === null) return fallback;
  const value = raw.trim() === '' ? NaN : Number(raw);
  if (value >= min && value <= max) return value;
  problems.push(
    `Bad ${key} ${JSON.stringify(raw)} in ${source} (expected a number from ${min} to ${max}); using ${fallback}.`,
  );
  return fallback;
}

/** Read `key` and accept it only if it is one of `allowed` (case-insensitive). */
function pickOne<T extends string, F extends T | null>(
  query: URLSearchParams,
  key: string,
  allowed: readonly T[],
  fallback: F,
  problems: string[],
  source = 'the URL',
): T | F {
  const raw = query.get(key);
  if (raw === null) return fallback;
  const wanted = raw.trim().toLowerCase();
  const match = allowed.find((name) => name.toLowerCase() === wanted);
  if (match !== undefined) return match;
  problems.push(
    `Unknown ${key} ${JSON.stringify(raw)} in ${source} (expected one of: ${allowed.join(', ')}); ` +
      (fallback === null ? 'using the default.' : `using ${JSON.stringify(fallback)}.`),
  );
  return fallback;
}
