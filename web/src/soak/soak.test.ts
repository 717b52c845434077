import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { Simulation } from '../sim/simulation';
import { nonFiniteState, runSoak, SOAK_EVENTS } from './soak';

const wasm = () => readFileSync(new URL('../../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));

describe('runSoak', () => {
  it('runs the oracle and the resting body through every kind of event with a finite state', { timeout: 120_000 }, async () => {
    const sim = await Simulation.load(wasm());
    try {
      const report = await runSoak(sim, null, { minutes: 0.4, seed: 3 });
      expect(report.simulatedS).toBeGreaterThanOrEqual(24);
      const events = Object.values(report.events).reduce((a, b) => a + b, 0);
      expect(events).toBeGreaterThan(8);
      expect(report.nonFinite.count).toBe(0);
      expect(report.errors).toEqual({ count: 0, examples: [] });
      expect(report.controllerS.dnn).toBe(0); // no networks given: dnn is never chosen
      expect(report.controllerS.oracle + report.controllerS.none).toBeCloseTo(report.simulatedS, 6);
      expect(Object.keys(report.events)).toEqual([...SOAK_EVENTS]);
    } finally {
      sim.free();
    }
  });

  it('refuses a length that is not a positive number, by value', async () => {
    const sim = await Simulation.load(wasm());
    try {
      await expect(runSoak(sim, null, { minutes: -1, seed: 1 })).rejects.toThrow(/-1/);
      await expect(runSoak(sim, null, { minutes: NaN, seed: 1 })).rejects.toThrow(/NaN/);
    } finally {
      sim.free();
    }
  });
});

describe('nonFiniteState', () => {
  it('names the first NaN or Inf of the state, and null when there is none', () => {
    const state = (q: number[], ballVel: number[]) =>
      ({
        time: 1.5,
        q: () => Float64Array.from(q),
        qd: () => new Float64Array(3),
        activations: () => new Float64Array(2),
        ball: () => ({ pos: [0, 1, 2], vel: ballVel, radius: 0.1 }),
      }) as unknown as Simulation;
    expect(nonFiniteState(state([0, 1, 2], [0, 0, 0]))).toBeNull();
    expect(nonFiniteState(state([0, NaN, 2], [0, 0, 0]))).toBe('q[1] = NaN at t = 1.500 s');
    expect(nonFiniteState(state([0, 1, 2], [0, Infinity, 0]))).toBe('ball.vel[1] = Infinity at t = 1.500 s');
  });
});
