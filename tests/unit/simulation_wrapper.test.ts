//! The app's wrapper (web/src/sim/simulation.ts) over the real wasm: loads from bytes,
//! turns every throw into an Error, and refuses use after free().
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { POSE_STRIDE, Simulation } from '../../web/src/sim/simulation';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));

describe('Simulation wrapper', () => {
  it('loads from bytes and steps', async () => {
    const sim = await Simulation.load(bytes);
    sim.step(20);
    expect(sim.time).toBeCloseTo(20 * sim.dt, 12);
    expect(sim.bodyPoses()).toHaveLength(POSE_STRIDE * sim.bodyCount());
    sim.free();
  });

  it('throws Errors naming the bad value', async () => {
    const sim = await Simulation.load(bytes);
    expect(() => sim.step(Number.NaN)).toThrow(Error);
    expect(() => sim.step(Number.NaN)).toThrow('NaN');
    expect(() => sim.step('5' as unknown as number)).toThrow('string');
    expect(() => sim.setDt(-0.001)).toThrow('-0.001');
    expect(sim.time).toBe(0);
    sim.free();
  });

  it('endEffector returns [x, y, z] and rejects a bad limb by name', async () => {
    const sim = await Simulation.load(bytes);
    const hand = sim.endEffector('left_arm');
    expect(hand).toHaveLength(3);
    expect(Array.isArray(hand)).toBe(true);
    expect(() => sim.endEffector('tail')).toThrow(Error);
    expect(() => sim.endEffector('tail')).toThrow("'tail'");
    expect(() => sim.endEffector(7 as unknown as string)).toThrow('7 (number)');
    expect(sim.supports()).toHaveLength(8);
    expect(sim.eyes()).toHaveLength(8);
    expect(sim.contacts).toBe(0);
    expect(sim.maxJointSpeed()).toBe(0);
    sim.free();
  });

  it('names an argument String() cannot print (a null-prototype object) in its refusal', async () => {
    const sim = await Simulation.load(bytes);
    const bare = Object.create(null) as unknown;
    expect(() => sim.step(bare as number)).toThrow('step: n must be a number, got [object Object] (object)');
    expect(() => sim.endEffector(bare as string)).toThrow('endEffector: limb must be one of');
    expect(() => sim.setGroupActive('neck', bare as boolean)).toThrow('setGroupActive: active must be true or false');
    expect(() => sim.setController(bare as string)).toThrow('controller');
    expect(sim.time).toBe(0);
    sim.free();
  });

  it('refuses use after free, and free twice is harmless', async () => {
    const sim = await Simulation.load(bytes);
    sim.free();
    sim.free();
    expect(() => sim.step(1)).toThrow('freed');
  });
});
