import { describe, expect, it } from 'vitest';
import { MIN_DOT_RADIUS, corticalImage, onvColor, retinaDots, toByte } from './retina_drawing';

describe('retinaDots', () => {
  // Photoreceptors at the centre, the eye's left edge (+x), up (+y), and half-way down-right.
  const layout = [0, 0, 1, 0, 0, 1, -0.5, -0.5];
  const dots = retinaDots(layout, 102);

  it('puts the centre in the middle and |d| = 1 on the rim (upright: d = (x, y) → (cx + xR, cy + yR))', () => {
    expect([dots.x[0], dots.y[0]]).toEqual([51, 51]);
    expect([dots.x[1], dots.y[1]]).toEqual([101, 51]); // R = size/2 − 1 = 50
    expect([dots.x[2], dots.y[2]]).toEqual([51, 101]); // looks down → drawn low
    expect([dots.x[3], dots.y[3]]).toEqual([26, 26]); // looks up and to the right of the eye → upper left
  });

  it('grows dots with eccentricity, never below the minimum, and paints outermost first', () => {
    expect(dots.radius[0]).toBeCloseTo(MIN_DOT_RADIUS, 6);
    expect(dots.radius[1]).toBeGreaterThan(dots.radius[3]);
    expect(dots.radius[1]).toBeGreaterThan(3);
    expect(dots.order[dots.order.length - 1]).toBe(0);
    expect(Array.from(dots.order.slice(0, 2)).sort()).toEqual([1, 2]);
  });
});

describe('ONV to pixels', () => {
  it('clamps responses to bytes', () => {
    expect([toByte(0), toByte(1), toByte(0.5), toByte(-1), toByte(3), toByte(Number.NaN)]).toEqual([0, 255, 128, 0, 255, 0]);
    expect(onvColor([0, 0, 0, 1, 0.5, 0], 1)).toBe('rgb(255 128 0)');
  });

  it('lays the cortical map out as rings (rows) × angles (columns) of RGBA', () => {
    const rings = 2;
    const angles = 3;
    const onv = Array.from({ length: 3 * rings * angles }, (_, i) => i / 20);
    const image = corticalImage(onv, rings, angles);
    expect(image).toHaveLength(4 * rings * angles);
    const k = 1 * angles + 2; // ring 1, angle 2
    expect(Array.from(image.slice(4 * k, 4 * k + 4))).toEqual([toByte(onv[3 * k]), toByte(onv[3 * k + 1]), toByte(onv[3 * k + 2]), 255]);
    expect(() => corticalImage(onv.slice(1), rings, angles)).toThrow('17 values');
  });
});
