import { describe, expect, it } from 'vitest';
import { BallTrack } from './ball_track';
import { seededRandom } from '../math/random';

/** The flights' gravity (m/s², −Y): BallTrack takes g as a parameter, so any value tests it. */
const GRAVITY = 9.81;

const DT = 0.001;
const PERIOD = 20; // 50 Hz ticks

/** A ball launched at `p0` with `v0` (no drag): where it is at time t (s). */
const flight = (p0: number[], v0: number[], t: number): number[] => [p0[0] + v0[0] * t, p0[1] + v0[1] * t - 0.5 * GRAVITY * t * t, p0[2] + v0[2] * t];

describe('BallTrack', () => {
  const p0 = [0.2, 1.1, 3.5];
  const v0 = [-0.3, 1.5, -7];

  it('recovers a ballistic flight exactly from noiseless ticks, and waits for a full window', () => {
    const track = new BallTrack(GRAVITY, 5);
    let fit = null;
    for (let k = 0; k < 5; k++) {
      fit = track.update(flight(p0, v0, k * PERIOD * DT), k * PERIOD, PERIOD, DT);
      if (k < 4) expect(fit).toBeNull();
    }
    const now = 4 * PERIOD * DT;
    const here = flight(p0, v0, now);
    for (let c = 0; c < 3; c++) expect(fit!.position[c]).toBeCloseTo(here[c], 10);
    expect(fit!.velocity[0]).toBeCloseTo(v0[0], 10);
    expect(fit!.velocity[1]).toBeCloseTo(v0[1] - GRAVITY * now, 10);
    expect(fit!.velocity[2]).toBeCloseTo(v0[2], 10);
    expect(fit!.ticks).toBe(5);
  });

  it('averages out perception scatter: unbiased velocity, the ball now closer than one tick tells', () => {
    // 10 cm Gaussian scatter per axis, 8 ticks: least squares gives the newest position
    // σ·√(1/n + (t_n − t̄)²/Σ(t − t̄)²) ≈ 0.064 m (below the raw 0.1 m) and the velocity
    // σ/√Σ(t − t̄)² ≈ 0.77 m/s per axis, unbiased: the mean over 400 fits is within 0.15 m/s.
    const random = seededRandom(7);
    const gauss = () => Math.sqrt(-2 * Math.log(1 - random())) * Math.cos(2 * Math.PI * random());
    const trials = 400;
    let squared = 0;
    const velocityError = [0, 0, 0];
    for (let trial = 0; trial < trials; trial++) {
      const track = new BallTrack(GRAVITY, 8);
      let fit = null;
      for (let k = 0; k < 8; k++) fit = track.update(flight(p0, v0, k * PERIOD * DT).map((x) => x + 0.1 * gauss()), k * PERIOD, PERIOD, DT);
      const now = 7 * PERIOD * DT;
      const here = flight(p0, v0, now);
      const truth = [v0[0], v0[1] - GRAVITY * now, v0[2]];
      for (let c = 0; c < 3; c++) {
        squared += (fit!.position[c] - here[c]) ** 2 / 3;
        velocityError[c] += (fit!.velocity[c] - truth[c]) / trials;
      }
    }
    const rms = Math.sqrt(squared / trials);
    expect(rms).toBeGreaterThan(0.05);
    expect(rms).toBeLessThan(0.08);
    for (const e of velocityError) expect(Math.abs(e)).toBeLessThan(0.15);
  });

  it('answers from minTicks on, goes on over ticks without a position, and forgets positions 2 × window ticks old', () => {
    const track = new BallTrack(GRAVITY, 8, 4);
    const at = (k: number) => flight(p0, v0, k * PERIOD * DT);
    for (let k = 0; k < 3; k++) expect(track.update(at(k), k * PERIOD, PERIOD, DT)).toBeNull();
    const fit = track.update(at(3), 3 * PERIOD, PERIOD, DT)!;
    expect(fit.ticks).toBe(4);
    expect(fit.velocity[2]).toBeCloseTo(v0[2], 10);
    // No position for two ticks: the fit is over the four kept, its "now" the tick's time.
    track.update(null, 4 * PERIOD, PERIOD, DT);
    const later = track.update(null, 5 * PERIOD, PERIOD, DT)!;
    expect(later.ticks).toBe(4);
    for (let c = 0; c < 3; c++) expect(later.position[c]).toBeCloseTo(flight(p0, v0, 5 * PERIOD * DT)[c], 10);
    // 16 ticks on (2 × window), the first position is dropped: three left, no fit.
    for (let k = 6; k < 16; k++) track.update(null, k * PERIOD, PERIOD, DT);
    expect(track.update(null, 16 * PERIOD, PERIOD, DT)).toBeNull();
    expect(() => new BallTrack(GRAVITY, 8, 2)).toThrow(/minTicks must be an integer in 3…8 \(the window\), got 2/);
    expect(() => new BallTrack(GRAVITY, 8, 9)).toThrow(/got 9/);
  });

  it('starts a new fit when a position jumps farther than `jump` from the fitted flight: a ball that appears', () => {
    // Before the ball: answers scattered about one point of the empty scene, 3 m off.
    const random = seededRandom(3);
    const stale = () => [0, 1.1, 3.05].map((x) => x + 0.02 * (random() - 0.5));
    const at = (k: number) => flight([0.1, 0.9, 0.4], [0.2, 1, -6], k * PERIOD * DT); // then a flying ball
    const gated = new BallTrack(GRAVITY, 8, 4, 0.5);
    const plain = new BallTrack(GRAVITY, 8, 4);
    for (let k = 0; k < 6; k++) {
      const p = stale();
      gated.update(p, k * PERIOD, PERIOD, DT);
      plain.update(p, k * PERIOD, PERIOD, DT);
    }
    // The first ticks of the ball: without the restart the fit has it coming at metres per second.
    const first = plain.update(at(6), 6 * PERIOD, PERIOD, DT)!;
    expect(first.velocity[2]).toBeLessThan(-3);
    expect(gated.update(at(6), 6 * PERIOD, PERIOD, DT)).toBeNull(); // a new fit: one position
    let fit = null;
    for (let k = 7; k < 10; k++) fit = gated.update(at(k), k * PERIOD, PERIOD, DT);
    expect(fit!.ticks).toBe(4);
    for (const [c, v] of [0.2, 1 - GRAVITY * 9 * PERIOD * DT, -6].entries()) expect(fit!.velocity[c]).toBeCloseTo(v, 9); // the ball's alone
    // Scatter within `jump` keeps the fit going.
    expect(gated.update(at(10).map((x) => x + 0.1), 10 * PERIOD, PERIOD, DT)!.ticks).toBe(5);
    expect(() => new BallTrack(GRAVITY, 8, 4, 0)).toThrow(/jump must be a distance > 0 m \(or Infinity\), got 0/);
    expect(() => new BallTrack(GRAVITY, 8, 4, Number.NaN)).toThrow(/got NaN/);
  });

  it('starts a new fit after a gap in the ticks, and refuses a bad window or position', () => {
    const track = new BallTrack(GRAVITY, 3);
    for (let k = 0; k < 3; k++) track.update(flight(p0, v0, k * PERIOD * DT), k * PERIOD, PERIOD, DT);
    expect(track.update(flight(p0, v0, 0.2), 10 * PERIOD, PERIOD, DT)).toBeNull();
    expect(() => new BallTrack(GRAVITY, 2)).toThrow(/window must be an integer ≥ 3 ticks, got 2/);
    expect(() => new BallTrack(GRAVITY, 4.5)).toThrow(/got 4.5/);
    expect(() => track.update([0, NaN, 1], 11 * PERIOD, PERIOD, DT)).toThrow(/finite, got \[0, NaN, 1\]/);
  });
});
