import { describe, expect, it } from 'vitest';
import { BallTrail, SAMPLE_SPACING, TRAIL_CAPACITY, TRAIL_SECONDS, TrailBuffer, trailFade } from './ball_trail';

const times = (buffer: TrailBuffer) => Array.from({ length: buffer.length }, (_, i) => buffer.time(i));

describe('TrailBuffer', () => {
  it('keeps the last second of samples, oldest first, a sample at most every SAMPLE_SPACING', () => {
    const buffer = new TrailBuffer();
    const dt = 0.001;
    for (let step = 0; step <= 3000; step++) buffer.add(step * dt, 0.001 * step, 1, 0); // 1 m/s along x
    const t = times(buffer);
    expect(t[t.length - 1]).toBeGreaterThan(3 - SAMPLE_SPACING); // the newest stored sample; the live ball stands in after it
    expect(t[0]).toBeGreaterThanOrEqual(3 - TRAIL_SECONDS - 1e-9);
    expect(t[0]).toBeLessThan(3 - TRAIL_SECONDS + 2 * SAMPLE_SPACING);
    for (let i = 1; i < t.length; i++) expect(t[i] - t[i - 1]).toBeGreaterThanOrEqual(SAMPLE_SPACING - 1e-9);
    expect(buffer.length).toBeLessThanOrEqual(TRAIL_CAPACITY);
    expect(buffer.coordinate(buffer.length - 1, 0)).toBeCloseTo(t[t.length - 1], 9);
    expect(buffer.coordinate(0, 1)).toBe(1);
  });

  it('wraps around its ring without losing order when it is full', () => {
    const buffer = new TrailBuffer(4, 10, 0);
    for (let i = 0; i < 10; i++) buffer.add(i * 0.01, 0, 0, 0);
    expect(times(buffer).map((t) => Math.round(t * 100))).toEqual([6, 7, 8, 9]);
  });

  it('clears on a reset (time going back) and on a teleport, not on a fast flight', () => {
    const buffer = new TrailBuffer();
    for (let i = 0; i < 50; i++) buffer.add(i * 0.01, 0, 1, 3.5 - 0.3 * i); // 30 m/s: 0.3 m a sample
    expect(buffer.length).toBe(50);
    buffer.add(0.2, 0, 1, 0); // reset: time went back
    expect(times(buffer)).toEqual([0.2]);
    buffer.add(0.21, 0, 1, 0.05);
    buffer.add(0.22, 2, 1, 0.05); // 2 m in 10 ms: a teleport
    expect(times(buffer)).toEqual([0.22]);
    buffer.add(0.22, 2, 1, 3.5); // paused and placed elsewhere
    expect(buffer.length).toBe(1);
    expect(buffer.coordinate(0, 2)).toBe(3.5);
    buffer.add(0.22 + SAMPLE_SPACING / 2, 2, 1, 3.5); // too soon: kept out
    expect(buffer.length).toBe(1);
    buffer.add(NaN, 0, 0, 0);
    expect(buffer.length).toBe(1);
    buffer.clear();
    expect(buffer.length).toBe(0);
  });
});

describe('trailFade', () => {
  it('is 1 at the ball and falls to 0 at the window', () => {
    expect(trailFade(0)).toBe(1);
    expect(trailFade(TRAIL_SECONDS)).toBe(0);
    expect(trailFade(2 * TRAIL_SECONDS)).toBe(0);
    expect(trailFade(0.5 * TRAIL_SECONDS)).toBeCloseTo(0.5, 12);
    expect(trailFade(-0.1)).toBe(1);
  });
});

describe('BallTrail', () => {
  it('draws the samples and the live ball, fading toward the old end, and hides without a ball', () => {
    const sim = { time: 0, ball: () => ({ pos: [0, 1, 3 - 8 * sim.time] as [number, number, number], vel: [0, 0, -8] as [number, number, number], radius: sim.radius }), radius: 0.1 };
    const trail = new BallTrail(sim);
    expect(trail.line.visible).toBe(false); // one point is no line
    for (let frame = 1; frame <= 30; frame++) {
      sim.time = frame / 60;
      trail.sync(sim);
    }
    expect(trail.line.visible).toBe(true);
    const drawn = trail.line.geometry.drawRange.count;
    expect(drawn).toBe(31);
    const colors = trail.line.geometry.getAttribute('color');
    expect(colors.getW(0)).toBeLessThan(colors.getW(drawn - 1)); // the old end is fainter
    const positions = trail.line.geometry.getAttribute('position');
    expect(positions.getZ(drawn - 1)).toBeCloseTo(3 - 8 * 0.5, 5);
    sim.radius = 0;
    trail.sync(sim);
    expect(trail.line.visible).toBe(false);
    expect(trail.samples.length).toBe(0);
    trail.dispose();
  });
});
