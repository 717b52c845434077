/**
 * The display toggles: one typed params object, shared by the GUI (lil-gui binds to it),
 * the keyboard shortcuts and the page API's setDisplay(), validated in one place.
 */
import { jsonOrString } from '../sim/show_value';

export interface DisplayParams {
  /** Muscle lines, coloured by group and activation (key m). */
  muscles: boolean;
  /** A translucent skin over the skeleton: the body's collision capsules. */
  skin: boolean;
  /** Thin blue rays of every 20th photoreceptor (key y). */
  photoreceptorRays: boolean;
  /** Red gaze lines from the pupils. */
  gazeLines: boolean;
  /** The retina / retino-cortical map panel of each eye. */
  retinaPanels: boolean;
}

export const DISPLAY_KEYS = ['muscles', 'skin', 'photoreceptorRays', 'gazeLines', 'retinaPanels'] as const;

export const DEFAULT_DISPLAY: Readonly<DisplayParams> = {
  muscles: true,
  skin: false,
  photoreceptorRays: false,
  gazeLines: true,
  retinaPanels: true,
};

/** Check a partial DisplayParams from outside: known keys, boolean values; throws naming the bad one. */
export function checkDisplay(value: unknown): Partial<DisplayParams> {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    throw new TypeError(`display settings must be an object like {muscles: false}, got ${jsonOrString(value)}`);
  }
  const checked: Partial<DisplayParams> = {};
  for (const [key, setting] of Object.entries(value)) {
    if (!(DISPLAY_KEYS as readonly string[]).includes(key)) {
      throw new Error(`Unknown display setting ${JSON.stringify(key)} (expected one of: ${DISPLAY_KEYS.join(', ')})`);
    }
    if (typeof setting !== 'boolean') {
      throw new TypeError(`display setting ${key} must be true or false, got ${jsonOrString(setting)}`);
    }
    checked[key as keyof DisplayParams] = setting;
  }
  return checked;
}
