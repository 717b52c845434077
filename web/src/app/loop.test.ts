import { describe, expect, it } from 'vitest';
import { FixedStepClock, SimulationLoop, type Steppable } from './loop';

class FakeSim implements Steppable {
  dt = 0.001;
  steps = 0;
  step(n: number): void {
    if (!Number.isInteger(n) || n < 1) throw new Error(`bad n ${n}`);
    this.steps += n;
  }
  reset(): void {
    this.steps = 0;
  }
}

describe('FixedStepClock', () => {
  it('turns a 60 Hz frame into whole 1 ms steps and carries the remainder', () => {
    const clock = new FixedStepClock();
    expect(clock.advance(1 / 60, 0.001)).toBe(16);
    expect(clock.accumulator).toBeCloseTo(1 / 60 - 0.016, 12);
    let total = 16;
    for (let i = 1; i < 60; i++) total += clock.advance(1 / 60, 0.001);
    expect(total).toBe(1000); // one wall second = exactly 1000 steps, no drift
  });

  it('does not lose a step to float round-off', () => {
    const clock = new FixedStepClock();
    expect(clock.advance(0.003, 0.001)).toBe(3);
  });

  it('clamps lag: a long gap counts as at most maxLagSeconds', () => {
    const clock = new FixedStepClock({ maxLagSeconds: 0.1, maxStepsPerFrame: 1000 });
    expect(clock.advance(5, 0.001)).toBe(100);
  });

  it('caps steps per frame and drops the owed remainder', () => {
    const clock = new FixedStepClock({ maxStepsPerFrame: 50, maxLagSeconds: 1 });
    expect(clock.advance(0.2, 0.001)).toBe(50);
    expect(clock.accumulator).toBe(0);
  });

  it('scales time', () => {
    const clock = new FixedStepClock({ timeScale: 0.5 });
    expect(clock.advance(0.02, 0.001)).toBe(10);
  });

  it('ignores negative and non-finite gaps', () => {
    const clock = new FixedStepClock();
    expect(clock.advance(-1, 0.001)).toBe(0);
    expect(clock.advance(Number.NaN, 0.001)).toBe(0);
    expect(clock.advance(Infinity, 0.001)).toBe(0);
    expect(clock.accumulator).toBe(0);
  });
});

describe('SimulationLoop', () => {
  it('takes no steps on the first frame, then steps by elapsed time', () => {
    const sim = new FakeSim();
    const loop = new SimulationLoop(sim);
    expect(loop.tick(1000)).toBe(0);
    expect(loop.tick(1010)).toBe(10);
    expect(sim.steps).toBe(10);
  });

  it('does not step while paused, and does not count the pause as lag', () => {
    const sim = new FakeSim();
    const loop = new SimulationLoop(sim);
    loop.tick(0);
    loop.pause();
    expect(loop.tick(50)).toBe(0);
    expect(loop.tick(5000)).toBe(0);
    loop.resume();
    expect(loop.tick(5010)).toBe(0); // timing restarts
    expect(loop.tick(5015)).toBe(5);
  });

  it('manual step while paused runs exactly n steps', () => {
    const sim = new FakeSim();
    const loop = new SimulationLoop(sim);
    loop.pause();
    loop.step(5);
    expect(sim.steps).toBe(5);
    expect(() => loop.step(0.5)).toThrow('0.5');
    expect(sim.steps).toBe(5);
  });

  it('toggles and resets', () => {
    const sim = new FakeSim();
    const loop = new SimulationLoop(sim);
    expect(loop.togglePause()).toBe(true);
    expect(loop.isPaused).toBe(true);
    expect(loop.togglePause()).toBe(false);
    loop.step(3);
    loop.reset();
    expect(sim.steps).toBe(0);
  });

  it('runs as many fixed steps per wall second as the time scale says', () => {
    const sim = new FakeSim();
    const loop = new SimulationLoop(sim);
    loop.timeScale = 0.5;
    loop.tick(0);
    for (let frame = 1; frame <= 60; frame++) loop.tick((frame * 1000) / 60);
    expect(sim.steps).toBe(500); // 1 wall s at 0.5× of 1 ms steps
    expect(loop.timeScale).toBe(0.5);
    expect(() => (loop.timeScale = 3)).toThrow('3');
    expect(() => (loop.timeScale = Number.NaN)).toThrow('NaN');
    expect(loop.timeScale).toBe(0.5);
  });
});
