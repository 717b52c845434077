import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Vec3 } from '../math/vec3';
import { cameraFacingPlane, intersectPlane } from '../render/drag_plane';
import { Simulation, simConstants } from '../sim/simulation';
import { LAUNCH_DISTANCE, RELEASE_WINDOW_MS, THROW_AIM, THROW_SPEED, aimPoint, flightPath, launchPoint, releaseSpeed, throwSpeed, throwVelocity, type PointerSample } from './throw_drag';

// The sim's gravity (simConstants) needs the physics module loaded.
beforeAll(async () => (await Simulation.load(readFileSync(new URL('../../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url)))).free());

/** Where the free flight from p0 with v0 is at its closest to `target` (sampled finely). */
function closestApproach(p0: Vec3, v0: Vec3, target: Vec3, g = simConstants().GRAVITY): number {
  let best = Infinity;
  for (let t = 0; t < 5; t += 1e-4) {
    const p = [p0[0] + v0[0] * t, p0[1] + v0[1] * t - 0.5 * g * t * t, p0[2] + v0[2] * t];
    best = Math.min(best, Math.hypot(p[0] - target[0], p[1] - target[1], p[2] - target[2]));
  }
  return best;
}

describe('throwSpeed', () => {
  it('grows with the release speed from 3 m/s by 0.006 m/s per px/s and is clamped to 15 m/s', () => {
    expect(throwSpeed(0)).toBe(THROW_SPEED.min);
    expect(throwSpeed(1000)).toBeCloseTo(9, 12);
    expect(throwSpeed(1e6)).toBe(THROW_SPEED.max);
    expect(throwSpeed(-5)).toBe(THROW_SPEED.min);
    expect(throwSpeed(NaN)).toBe(THROW_SPEED.min);
  });
});

describe('releaseSpeed', () => {
  it('is the speed over the last window, not over the whole drag', () => {
    // 200 px slowly over a second, then 100 px in the last 50 ms: 2000 px/s at release.
    const samples: PointerSample[] = [];
    for (let k = 0; k <= 20; k++) samples.push([50 * k, 10 * k, 0]);
    for (let k = 1; k <= 5; k++) samples.push([1000 + 10 * k, 200 + 20 * k, 0]);
    expect(RELEASE_WINDOW_MS).toBeLessThan(100);
    expect(releaseSpeed(samples)).toBeCloseTo(2000, 6);
  });

  it('is 0 for a pointer that stopped before release, and a flick for moves faster than the clock', () => {
    expect(releaseSpeed([[0, 0, 0], [100, 50, 0], [400, 50, 0]])).toBe(0);
    expect(releaseSpeed([[0, 0, 0]])).toBe(0);
    expect(releaseSpeed([[0, 0, 0], [0, 60, 80]])).toBe((1000 * 100) / 4);
  });
});

describe('flightPath', () => {
  it('follows the throw through the aim point and ends at the aim plane', () => {
    const from: Vec3 = [0.4, 1.2, 1.6];
    const v = throwVelocity(from, THROW_AIM, 8);
    const path = flightPath(from, v, THROW_AIM, [0, 0, -1], 40);
    expect(path[0]).toEqual(from);
    const end = path[path.length - 1];
    expect(Math.hypot(end[0] - THROW_AIM[0], end[1] - THROW_AIM[1], end[2] - THROW_AIM[2])).toBeLessThan(0.05);
  });
});

describe('throwVelocity', () => {
  it('has the asked speed and its flight passes through the aim point', () => {
    const from: Vec3 = [0.4, 1.2, 1.6];
    const to: Vec3 = [0, 0.95, 0.15];
    const v = throwVelocity(from, to, 8);
    expect(Math.hypot(...v)).toBeCloseTo(8, 9);
    expect(closestApproach(from, v, to)).toBeLessThan(2e-3);
    expect(v[2]).toBeLessThan(0); // toward the human (−Z)
  });

  it('takes the flatter solution: a faster throw rises less', () => {
    const from: Vec3 = [0, 1, 2];
    const to: Vec3 = [0, 1, 0];
    const slow = throwVelocity(from, to, 6);
    const fast = throwVelocity(from, to, 14);
    expect(slow[1] / Math.hypot(...slow)).toBeGreaterThan(fast[1] / Math.hypot(...fast));
    expect(fast[1]).toBeGreaterThan(0); // still aims up a little against gravity
  });

  it('raises a speed too low to reach the aim to the least that does', () => {
    const from: Vec3 = [0, 1, 4];
    const to: Vec3 = [0, 1.5, 0];
    const v = throwVelocity(from, to, 1);
    const least = Math.sqrt(simConstants().GRAVITY * (0.5 + Math.hypot(0.5, 4)));
    expect(Math.hypot(...v)).toBeCloseTo(1.02 * least, 9);
    expect(closestApproach(from, v, to)).toBeLessThan(5e-3);
  });

  it('throws straight along a vertical line and refuses coincident points', () => {
    expect(throwVelocity([0, 2, 0], [0, 1, 0], 5)).toEqual([0, -5, 0]);
    expect(() => throwVelocity([1, 1, 1], [1, 1, 1], 5)).toThrow(/coincide/);
  });
});

describe('launchPoint and aimPoint', () => {
  const camera: Vec3 = [0, 1.2, 3];
  const forward: Vec3 = [0, 0, -1];
  const rayAt = (x: number, y: number) => ({ origin: camera, direction: (() => { const d = [x - camera[0], y - camera[1], -1]; const l = Math.hypot(...d); return d.map((c) => c / l) as Vec3; })() });

  it('starts the ball LAUNCH_DISTANCE toward the camera from the chest, on the camera-facing plane', () => {
    const p = launchPoint(rayAt(0.2, 1.1), camera, forward)!;
    const anchorZ = THROW_AIM[2] + (LAUNCH_DISTANCE * (camera[2] - THROW_AIM[2])) / Math.hypot(camera[1] - THROW_AIM[1], camera[2] - THROW_AIM[2]);
    expect(p[2]).toBeCloseTo(anchorZ, 9);
  });

  it('aims on the plane through the chest', () => {
    const p = aimPoint(rayAt(0, 1), forward)!;
    expect(p[2]).toBeCloseTo(THROW_AIM[2], 9);
    expect(intersectPlane(rayAt(0, 1), cameraFacingPlane(forward, THROW_AIM))).toEqual(p);
  });

  it('keeps the launch plane in front of a close camera', () => {
    const near: Vec3 = [0, 0.95, 0.9]; // 0.75 m from the chest
    const p = launchPoint({ origin: near, direction: [0, 0, -1] }, near, forward)!;
    expect(p[2]).toBeCloseTo(THROW_AIM[2] + 0.6 * 0.75, 9);
  });
});
