import { describe, expect, it } from 'vitest';
import {
  GROUP_COLORS,
  IDLE_BRIGHTNESS,
  OTHER_GROUP_COLOR,
  activationBrightness,
  groupPalette,
  muscleColor,
} from './muscle_colors';

describe('muscle colours', () => {
  it('are dim at activation 0, full at 1, and rise monotonically in between', () => {
    expect(activationBrightness(0)).toBe(IDLE_BRIGHTNESS);
    expect(activationBrightness(1)).toBe(1);
    // Linear in the activation above the idle floor.
    expect(activationBrightness(0.5) - IDLE_BRIGHTNESS).toBeCloseTo(0.5 * (1 - IDLE_BRIGHTNESS), 12);
    let last = -1;
    for (let a = 0; a <= 1.0001; a += 0.05) {
      const b = activationBrightness(a);
      expect(b).toBeGreaterThan(last);
      last = b;
    }
  });

  it('clamp out-of-range and NaN activations', () => {
    expect(activationBrightness(-0.3)).toBe(IDLE_BRIGHTNESS);
    expect(activationBrightness(Number.NaN)).toBe(IDLE_BRIGHTNESS);
    expect(activationBrightness(7)).toBe(1);
  });

  it('scale the group hue by the brightness', () => {
    const out = new Float32Array(6);
    muscleColor(GROUP_COLORS.neck, 1, out, 3);
    expect(Array.from(out.slice(3))).toEqual(Array.from(new Float32Array(GROUP_COLORS.neck)));
    muscleColor(GROUP_COLORS.neck, 0, out, 0);
    expect(out[0]).toBeCloseTo(GROUP_COLORS.neck[0] * IDLE_BRIGHTNESS, 6);
  });

  it('give the five groups five distinct hues, and unknown groups grey', () => {
    const names = ['neck', 'left_arm', 'right_arm', 'left_leg', 'right_leg'];
    const hue = ([r, g, b]: number[]) => Math.atan2(Math.sqrt(3) * (g - b), 2 * r - g - b);
    const hues = groupPalette(names).map(hue);
    for (let i = 0; i < hues.length; i++) {
      for (let j = i + 1; j < hues.length; j++) {
        const gap = Math.abs(Math.atan2(Math.sin(hues[i] - hues[j]), Math.cos(hues[i] - hues[j])));
        expect(gap, `${names[i]} vs ${names[j]}`).toBeGreaterThan(0.4); // > 23°
      }
    }
    expect(groupPalette(['tail'])).toEqual([OTHER_GROUP_COLOR]);
  });
});
