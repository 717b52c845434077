import { describe, expect, it } from 'vitest';
import type { Simulation } from '../sim/simulation';
import type { SceneScript } from './scene';
import { ScenePlayer } from './scene_player';

/** A stand-in for the wasm Simulation: time accumulates dt per step, as the Rust core's does. */
class FakeSim {
  readonly dt = 0.001;
  time = 0;
  readonly chunks: number[] = [];
  step(n: number): void {
    if (!Number.isInteger(n) || n < 1) throw new Error(`step: n must be an integer ≥ 1, got ${n}`);
    this.chunks.push(n);
    for (let i = 0; i < n; i++) this.time += this.dt;
  }
  reset(): void {
    this.time = 0;
  }
}

function scripted() {
  const log: string[] = [];
  const script: SceneScript = {
    restart: (sim) => log.push(`restart@${sim.time.toFixed(3)}`),
    events: [
      { at: 0.002, run: (sim) => log.push(`off@${sim.time.toFixed(3)}`) },
      { at: 0.004, run: (sim) => log.push(`on@${sim.time.toFixed(3)}`) },
    ],
    ticks: [{ period: 0.003, run: (_sim, t) => log.push(`tick@${t.toFixed(3)}`) }],
    phaseAt: (t) => (t < 0.002 - 1e-9 ? { id: 'a', caption: 'A' } : { id: 'b', caption: 'B' }),
  };
  const sim = new FakeSim();
  const player = new ScenePlayer(sim as unknown as Simulation, script);
  return { log, sim, player };
}

describe('ScenePlayer', () => {
  it('runs events at their exact step whether stepped one at a time or in one call', () => {
    const one = scripted();
    for (let i = 0; i < 7; i++) one.player.step(1);
    const bulk = scripted();
    bulk.player.step(7);
    const expected = ['restart@0.000', 'tick@0.000', 'off@0.002', 'tick@0.003', 'on@0.004', 'tick@0.006'];
    expect(one.log).toEqual(expected);
    expect(bulk.log).toEqual(expected);
    expect(bulk.sim.chunks).toEqual([2, 1, 1, 2, 1]); // split at 2, 3, 4, 6 ms
    expect(bulk.sim.time).toBeCloseTo(0.007, 12);
  });

  it('reports the phase from simulated time', () => {
    const { player } = scripted();
    expect(player.phase()?.id).toBe('a');
    player.step(2);
    expect(player.phase()?.id).toBe('b');
  });

  it('restarts the script on reset', () => {
    const { log, player } = scripted();
    player.step(5);
    log.length = 0;
    player.reset();
    player.step(2);
    expect(log).toEqual(['restart@0.000', 'tick@0.000', 'off@0.002']);
  });

  it('runs afterRestart after the script restart, at build and on every reset, before t = 0 ticks', () => {
    const log: string[] = [];
    const sim = new FakeSim();
    const script: SceneScript = {
      restart: () => log.push('restart'),
      ticks: [{ period: 0.003, run: (_sim, t) => log.push(`tick@${t.toFixed(3)}`) }],
    };
    const player = new ScenePlayer(sim as unknown as Simulation, script, () => log.push('after'));
    player.step(2);
    player.reset();
    expect(log).toEqual(['restart', 'after', 'tick@0.000', 'restart', 'after', 'tick@0.000']);
    const plain = new ScenePlayer(new FakeSim() as unknown as Simulation, null, () => log.push('plain'));
    plain.reset();
    expect(log.slice(-2)).toEqual(['plain', 'plain']);
  });

  it('passes a bad n to the simulation untouched (its error names it), and works without a script', () => {
    const { player, sim } = scripted();
    expect(() => player.step(Number.NaN)).toThrow('NaN');
    expect(() => player.step(0.5)).toThrow('0.5');
    expect(sim.time).toBe(0);
    const plain = new FakeSim();
    const unscripted = new ScenePlayer(plain as unknown as Simulation);
    unscripted.step(1000);
    expect(plain.chunks).toEqual([1000]);
    expect(unscripted.phase()).toBeNull();
  });
});
