import { describe, expect, it } from 'vitest';
import { GROUP_COLORS, IDLE_BRIGHTNESS, OTHER_GROUP_COLOR } from '../render/muscle_colors';
import { activationGradient, cssColor, hueName, legendContent, linearToSrgb } from './muscle_legend';

describe('legendContent', () => {
  it('has a swatch per group in its hue, labelled with spaces, and a neutral activation bar', () => {
    const content = legendContent(['neck', 'left_arm', 'right_arm', 'left_leg', 'right_leg', 'tail']);
    expect(content.swatches.map((s) => s.label)).toEqual(['neck', 'left arm', 'right arm', 'left leg', 'right leg', 'tail']);
    expect(content.swatches.map((s) => s.hue)).toEqual(['red', 'orange', 'magenta', 'green', 'blue', 'grey']);
    expect(content.swatches[0].full).toBe(cssColor(GROUP_COLORS.neck));
    expect(content.swatches[5].full).toBe(cssColor(OTHER_GROUP_COLOR));
    expect(content.bar).toMatch(/^linear-gradient\(to right, rgb\(.+\) 0%, .+ 100%\)$/);
    expect(content.description).toContain('activation');
    expect(content.description).toContain('left arm orange');
    expect(legendContent().swatches).toHaveLength(Object.keys(GROUP_COLORS).length);
  });

  it('runs each gradient from the idle brightness to the full colour, as the lines do', () => {
    const gradient = activationGradient([1, 1, 1]);
    const idle = Math.round(255 * linearToSrgb(IDLE_BRIGHTNESS));
    expect(gradient.startsWith(`linear-gradient(to right, rgb(${idle} ${idle} ${idle}) 0%`)).toBe(true);
    expect(gradient.endsWith('rgb(255 255 255) 100%)')).toBe(true);
  });

  it('encodes linear colour to sRGB', () => {
    expect(linearToSrgb(0)).toBe(0);
    expect(linearToSrgb(1)).toBeCloseTo(1, 12);
    expect(linearToSrgb(0.214)).toBeCloseTo(0.5, 2);
    expect(cssColor([1, 0, 2])).toBe('rgb(255 0 255)'); // clamped
    expect(hueName([0.5, 0.5, 0.52])).toBe('grey');
  });
});
