import { describe, expect, it } from 'vitest';
import { SERIES, SampleRing, angleBetween, plotSample, type PlotSim } from './plots';

describe('SampleRing', () => {
  it('keeps the newest rows, oldest first, once full', () => {
    const ring = new SampleRing(2, 3);
    for (let t = 1; t <= 5; t++) ring.push([t, 10 * t]);
    expect(ring.length).toBe(3);
    expect(ring.columns(100)).toEqual([[3, 4, 5], [30, 40, 50]]);
  });

  it('shows only the last `seconds` of sim time and turns NaN into gaps', () => {
    const ring = new SampleRing(2, 10);
    ring.push([0, 1]);
    ring.push([5, Number.NaN]);
    ring.push([12, 3]);
    expect(ring.columns(10)).toEqual([[5, 12], [null, 3]]);
  });

  it('replaces the newest row at the same time (paused) and starts over on a reset', () => {
    const ring = new SampleRing(2, 10);
    ring.push([1, 1]);
    ring.push([2, 2]);
    ring.push([2, 9]);
    expect(ring.columns(10)).toEqual([[1, 2], [1, 9]]);
    ring.push([0, 7]);
    expect(ring.columns(10)).toEqual([[0], [7]]);
  });

  it('refuses a row of the wrong width', () => {
    expect(() => new SampleRing(3, 2).push([1, 2])).toThrow('2 values, expected 3');
  });
});

describe('plotSample', () => {
  const sim: PlotSim = {
    time: 0.25,
    eyeAngles: (eye) => (eye === 'left' ? [Math.PI / 18, 0] : [0, -Math.PI / 36]),
    headOrientation: () => [0, 0],
    headTarget: () => [Math.PI / 2, 0],
    endEffector: (limb) => (limb === 'left_arm' ? [0.3, 1, 0.6] : [0, 1, 1]),
    pupil: () => [0, 1, 0],
    gaze: () => [0, 0, 1],
    ball: () => ({ pos: [0, 1, 1], vel: [0, 0, 0], radius: 0.05 }),
  };

  it('gives time, eye angles (°), head and gaze errors (°) and hand–ball distances (m)', () => {
    const row = Array.from(plotSample(sim));
    expect(row).toHaveLength(1 + SERIES.length);
    const expected = [0.25, 10, 0, 0, -5, 90, 0, 0, 0.5, 0];
    row.forEach((v, k) => expect(v).toBeCloseTo(expected[k], 9));
  });

  it('leaves gaps without a ball', () => {
    const row = plotSample({ ...sim, ball: () => ({ pos: [0, 1, 1], vel: [0, 0, 0], radius: 0 }) });
    expect(Array.from(row.slice(6))).toEqual([NaN, NaN, NaN, NaN]);
  });

  it('measures the angle between egocentric directions', () => {
    expect(angleBetween([0, 0], [0, Math.PI / 2])).toBeCloseTo(Math.PI / 2, 12);
    expect(angleBetween([0.3, 0.2], [0.3, 0.2])).toBeCloseTo(0, 6);
  });
});
