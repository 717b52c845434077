import { describe, expect, it } from 'vitest';
import { boxCorners, frameCamera, ndcOfArea, projectNdc } from './framing';
import { seededRandom } from '../math/random';

const HUMAN = boxCorners([-0.3, 0, -0.35], [0.3, 1.3, 0.45]);

describe('frameCamera', () => {
  it('puts every point inside the rectangle, touching it on the binding side', () => {
    const random = seededRandom(7);
    for (let trial = 0; trial < 50; trial++) {
      const points = Array.from({ length: 12 }, () => [random() * 4 - 2, random() * 2, random() * 4]);
      const forward = [random() - 0.5, -0.3 * random(), random() - 0.5];
      const rect = { left: -0.6 + 0.3 * random(), right: 0.4 + 0.5 * random(), bottom: -0.8 + 0.3 * random(), top: 0.5 + 0.4 * random() };
      const aspect = 0.5 + 1.5 * random();
      const { position } = frameCamera(points, forward, 40, aspect, rect);
      const projected = points.map((p) => projectNdc(p, position, forward, 40, aspect));
      for (const [x, y, z] of projected) {
        expect(z).toBeGreaterThan(0);
        expect(x).toBeGreaterThanOrEqual(rect.left - 1e-9);
        expect(x).toBeLessThanOrEqual(rect.right + 1e-9);
        expect(y).toBeGreaterThanOrEqual(rect.bottom - 1e-9);
        expect(y).toBeLessThanOrEqual(rect.top + 1e-9);
      }
      // As close as it can be: on one axis the points span the whole rectangle.
      const xs = projected.map((p) => p[0]);
      const ys = projected.map((p) => p[1]);
      const fillsX = Math.abs(Math.min(...xs) - rect.left) < 1e-6 && Math.abs(Math.max(...xs) - rect.right) < 1e-6;
      const fillsY = Math.abs(Math.min(...ys) - rect.bottom) < 1e-6 && Math.abs(Math.max(...ys) - rect.top) < 1e-6;
      expect(fillsX || fillsY).toBe(true);
    }
  });

  it('centres a box seen head-on in a symmetric rectangle, and aims the orbit at its centre', () => {
    const { position, target } = frameCamera(HUMAN, [0, 0, -1], 40, 1.5, { left: -0.9, right: 0.9, bottom: -0.9, top: 0.9 });
    expect(position[0]).toBeCloseTo(0, 9);
    expect(position[1]).toBeCloseTo(0.65, 9);
    expect(position[2]).toBeGreaterThan(0.45);
    expect(target[0]).toBeCloseTo(0, 9);
    expect(target[1]).toBeCloseTo(0.65, 9);
    expect(target[2]).toBeCloseTo(0.05, 9);
  });

  it('shifts the box into an off-centre rectangle (a panel on the left)', () => {
    const rect = ndcOfArea({ left: 400, top: 0, width: 800, height: 900 }, 1200, 900);
    const { position } = frameCamera(HUMAN, [0, 0, -1], 40, 1200 / 900, rect);
    const xs = HUMAN.map((p) => projectNdc(p, position, [0, 0, -1], 40, 1200 / 900)[0]);
    expect(Math.min(...xs)).toBeGreaterThanOrEqual(rect.left - 1e-9);
    expect(position[0]).toBeLessThan(0); // the camera moves left, so the box appears to the right
  });

  it('names what it cannot frame', () => {
    expect(() => frameCamera([], [0, 0, -1], 40, 1, { left: -1, right: 1, bottom: -1, top: 1 })).toThrow(/no points/);
    expect(() => frameCamera(HUMAN, [0, -1, 0], 40, 1, { left: -1, right: 1, bottom: -1, top: 1 })).toThrow(/straight up or down/);
    expect(() => frameCamera(HUMAN, [0, 0, -1], 40, 1, { left: 0.5, right: 0.5, bottom: -1, top: 1 })).toThrow(/empty screen rectangle/);
  });
});

describe('ndcOfArea', () => {
  it('maps CSS pixels to NDC with y up, inside a margin', () => {
    expect(ndcOfArea({ left: 0, top: 0, width: 100, height: 50 }, 100, 50)).toEqual({ left: -1, right: 1, top: 1, bottom: -1 });
    const r = ndcOfArea({ left: 50, top: 0, width: 50, height: 50 }, 100, 50, 0.1);
    expect(r.left).toBeCloseTo(0.1, 12);
    expect(r.right).toBeCloseTo(0.9, 12);
    expect(r.top).toBeCloseTo(0.8, 12);
    expect(r.bottom).toBeCloseTo(-0.8, 12);
  });
});
