/**
 * Muscle colours: one hue per muscle group, brightness rising with the muscle's effective
 * activation — dark at a = 0, full colour at a = 1 (as in the red-muscles-over-bones figures
 * of Lee, Park, Lee & Lee, SIGGRAPH 2018 / Nakada 2017 Fig. 5.2).
 *
 * Brightness rises linearly with a (the issue asks for brightness proportional to activation),
 * over a small idle floor so that inactive muscles stay visible as dim lines.
 */

/** Linear RGB in [0, 1]. */
export type Rgb = [number, number, number];

/** Full-activation colour per group name (distinct hues). */
export const GROUP_COLORS: Readonly<Record<string, Rgb>> = {
  neck: [0.95, 0.12, 0.1], // red
  left_arm: [1.0, 0.55, 0.05], // orange
  right_arm: [0.85, 0.15, 0.9], // magenta
  left_leg: [0.1, 0.75, 0.2], // green
  right_leg: [0.1, 0.45, 1.0], // blue
};
/** A group not in GROUP_COLORS (a loaded muscle file with new groups). */
export const OTHER_GROUP_COLOR: Rgb = [0.6, 0.6, 0.6];
/** The selected muscle, whatever its activation. */
export const HIGHLIGHT_COLOR: Rgb = [1.0, 0.95, 0.2];
/** Fraction of the full colour shown at zero activation (so idle muscles stay visible). */
export const IDLE_BRIGHTNESS = 0.28;

/** Brightness factor in [IDLE_BRIGHTNESS, 1] for an activation (clamped to [0, 1]; NaN → idle). */
export function activationBrightness(activation: number): number {
  const a = activation > 0 ? Math.min(activation, 1) : 0; // also maps NaN to 0
  return IDLE_BRIGHTNESS + (1 - IDLE_BRIGHTNESS) * a;
}

/** Write the colour of a muscle of `groupColor` at `activation` into `out` at `offset`. */
export function muscleColor(groupColor: Rgb, activation: number, out: Float32Array | number[], offset = 0): void {
  const k = activationBrightness(activation);
  out[offset] = groupColor[0] * k;
  out[offset + 1] = groupColor[1] * k;
  out[offset + 2] = groupColor[2] * k;
}

/** The full-activation colour of each group name, in the given order. */
export function groupPalette(groupNames: readonly string[]): Rgb[] {
  return groupNames.map((name) => GROUP_COLORS[name] ?? OTHER_GROUP_COLOR);
}
