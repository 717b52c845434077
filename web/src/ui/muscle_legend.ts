/**
 * The key to the muscles' colours (render/muscle_colors.ts): a bar "activation 0 → 1" whose
 * brightness rises as the lines' does, from the idle floor (IDLE_BRIGHTNESS) to full, in a
 * neutral grey, and a swatch per muscle group in its hue, itself running idle → full. Dark
 * text on a light card (WCAG AA); one figure with an aria-label that says it all in words,
 * since colour alone tells a screen reader nothing. It follows the muscles toggle (`shown`).
 *
 * The colours are the renderer's: muscle_colors.ts gives linear RGB, which the canvas shows
 * as sRGB, so the CSS colours here are the same values encoded to sRGB.
 */
import { GROUP_COLORS, OTHER_GROUP_COLOR, activationBrightness, type Rgb } from '../render/muscle_colors';

/** The grey the activation bar runs in (linear RGB): light, hue-free. */
const NEUTRAL: Rgb = [0.85, 0.85, 0.85];
/** Colour stops along a gradient: enough for the linear-light ramp to look smooth once encoded to sRGB. */
const GRADIENT_STOPS = 5;

/** A group's key: its label and its CSS gradient, idle → full. */
export interface LegendSwatch {
  group: string;
  label: string;
  /** The hue's name in words ("red", "blue"…), for the aria-label. */
  hue: string;
  /** CSS colour of the group at full activation. */
  full: string;
  /** CSS linear-gradient, left (activation 0) to right (1). */
  gradient: string;
}

export interface LegendContent {
  title: string;
  /** CSS linear-gradient of the activation bar, left (0) to right (1). */
  bar: string;
  swatches: LegendSwatch[];
  /** The whole key in words (the figure's aria-label). */
  description: string;
}

/** One linear-light channel in [0, 1] encoded to sRGB in [0, 1]. */
export function linearToSrgb(c: number): number {
  const x = Math.min(1, Math.max(0, c));
  return x <= 0.0031308 ? 12.92 * x : 1.055 * Math.pow(x, 1 / 2.4) - 0.055;
}

/** A linear RGB colour as CSS `rgb(r g b)` (0–255, sRGB). */
export function cssColor(rgb: Rgb): string {
  const [r, g, b] = rgb.map((c) => Math.round(255 * linearToSrgb(c)));
  return `rgb(${r} ${g} ${b})`;
}

/** The colour at activation 0 … 1 of `rgb` as a left-to-right CSS linear-gradient. */
export function activationGradient(rgb: Rgb): string {
  const stops: string[] = [];
  for (let i = 0; i < GRADIENT_STOPS; i++) {
    const a = i / (GRADIENT_STOPS - 1);
    const k = activationBrightness(a);
    stops.push(`${cssColor([rgb[0] * k, rgb[1] * k, rgb[2] * k])} ${Math.round(100 * a)}%`);
  }
  return `linear-gradient(to right, ${stops.join(', ')})`;
}

/** The name of a colour's hue in words (on its sRGB encoding); "grey" when nearly unsaturated. */
export function hueName(rgb: Rgb): string {
  const [r, g, b] = rgb.map(linearToSrgb);
  const max = Math.max(r, g, b);
  const min = Math.min(r, g, b);
  if (max - min < 0.15) return 'grey';
  const span = max - min;
  let hue = max === r ? ((g - b) / span) * 60 : max === g ? (2 + (b - r) / span) * 60 : (4 + (r - g) / span) * 60;
  if (hue < 0) hue += 360;
  const names: Array<[number, string]> = [
    [15, 'red'],
    [45, 'orange'],
    [70, 'yellow'],
    [165, 'green'],
    [195, 'cyan'],
    [255, 'blue'],
    [285, 'purple'],
    [340, 'magenta'],
    [360, 'red'],
  ];
  return names.find(([limit]) => hue < limit)?.[1] ?? 'red';
}

/** What the legend shows for these muscle groups (sim.muscleGroupNames(); default the five of GROUP_COLORS). */
export function legendContent(groupNames: readonly string[] = Object.keys(GROUP_COLORS)): LegendContent {
  const swatches = groupNames.map((group): LegendSwatch => {
    const rgb = GROUP_COLORS[group] ?? OTHER_GROUP_COLOR;
    return { group, label: group.replaceAll('_', ' '), hue: hueName(rgb), full: cssColor(rgb), gradient: activationGradient(rgb) };
  });
  const groups = swatches.map((s) => `${s.label} ${s.hue}`).join(', ');
  return {
    title: 'Muscle colours',
    bar: activationGradient(NEUTRAL),
    swatches,
    description:
      `Muscle colours: a line's brightness rises with its activation, dim at 0, full at 1; ` +
      `its hue is its group's${groups === '' ? '' : `: ${groups}`}.`,
  };
}

export class MuscleLegend {
  /** The legend's figure; place it in the page once. */
  readonly element: HTMLElement;

  constructor(groupNames?: readonly string[], doc: Document = document) {
    const content = legendContent(groupNames);
    const figure = doc.createElement('figure');
    figure.className = 'muscle-legend';
    figure.setAttribute('role', 'img');
    figure.setAttribute('aria-label', content.description);

    const title = doc.createElement('figcaption');
    title.className = 'muscle-legend-title';
    title.textContent = content.title;

    const bar = doc.createElement('div');
    bar.className = 'muscle-legend-bar';
    bar.style.background = content.bar;
    const scale = doc.createElement('div');
    scale.className = 'muscle-legend-scale';
    const [low, label, high] = ['0', 'activation', '1'].map((text) => {
      const span = doc.createElement('span');
      span.textContent = text;
      return span;
    });
    scale.append(low, label, high);

    const list = doc.createElement('ul');
    list.className = 'muscle-legend-groups';
    for (const swatch of content.swatches) {
      const item = doc.createElement('li');
      item.dataset.group = swatch.group;
      const chip = doc.createElement('span');
      chip.className = 'muscle-legend-swatch';
      chip.style.background = swatch.gradient;
      const name = doc.createElement('span');
      name.textContent = swatch.label;
      item.append(chip, name);
      list.append(item);
    }
    figure.append(title, bar, scale, list);
    this.element = figure;
  }

  /** Whether the legend shows (it follows the muscles toggle). */
  get shown(): boolean {
    return !this.element.hidden;
  }
  set shown(shown: boolean) {
    this.element.hidden = !shown;
  }
}
