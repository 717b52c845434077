import { describe, expect, it } from 'vitest';
import { gazeEnd, gazeError } from './vision_view';

const ball = (pos: [number, number, number], radius = 0.1) => ({ pos, vel: [0, 0, 0] as [number, number, number], radius });

describe('gazeError', () => {
  it('is 0 on the ball, the angle to its centre otherwise, null without a ball', () => {
    expect(gazeError([0, 1, 0], [0, 0, 1], ball([0, 1, 2]))).toBeCloseTo(0, 12);
    expect(gazeError([0, 1, 0], [0, 0, 1], ball([2, 1, 2]))).toBeCloseTo(Math.PI / 4, 12);
    expect(gazeError([0, 1, 0], [0, 0, 1], ball([0, 1, -2]))).toBeCloseTo(Math.PI, 12);
    expect(gazeError([0, 1, 0], [0, 0, 1], ball([0, 1, 2], 0))).toBeNull();
    expect(gazeError([0, 1, 0], [0, 0, 1], ball([0, 1, 0]))).toBeNull();
  });
});

describe('gazeEnd', () => {
  it('ends on the ball surface when the axis meets it', () => {
    const end = gazeEnd([0, 1, 0], [0, 0, 1], ball([0, 1, 2]));
    expect(end[2]).toBeCloseTo(1.9, 12);
  });
});
