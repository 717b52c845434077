//! The seated skeleton's query functions in the real wasm (Node): the supports the body
//! rests on, end effectors (a bad limb name is rejected by name, state kept), the eyes,
//! joint speed, and contacts once the unmuscled body has settled (thighs on the seat,
//! feet on the floor).
import { readFileSync } from 'node:fs';
import { afterEach, beforeAll, beforeEach, describe, expect, it } from 'vitest';
import init, { Simulation } from '../../sim-wasm/pkg/homunculus_sim.js';

const WASM = new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url);
const LIMBS = ['left_arm', 'right_arm', 'left_leg', 'right_leg'];

beforeAll(async () => {
  await init({ module_or_path: readFileSync(WASM) });
});

describe('seated skeleton (wasm)', () => {
  let sim: Simulation;
  beforeEach(() => {
    sim = new Simulation();
  });
  afterEach(() => sim.free());

  it('supports(): the floor (infinite radius) and the stool seat, 4 floats each', () => {
    const s = Array.from(sim.supports());
    expect(s.length % 4).toBe(0);
    const supports = Array.from({ length: s.length / 4 }, (_, k) => s.slice(4 * k, 4 * k + 4));
    const floor = supports.find(([, , , radius]) => radius === Infinity);
    expect(floor?.[0]).toBe(0);
    const seats = supports.filter(([, , , radius]) => Number.isFinite(radius));
    expect(seats).toHaveLength(1);
    const [height, x, z, radius] = seats[0];
    expect(height).toBeCloseTo(0.43, 6);
    expect([x, z]).toEqual([0, 0.15]);
    expect(radius).toBeCloseTo(0.22, 6);
  });

  it('end_effector: a finite world point per limb, the raised left hand above the shoulder line', () => {
    for (const limb of LIMBS) {
      const p = sim.end_effector(limb);
      expect(p).toHaveLength(3);
      expect(Array.from(p).every(Number.isFinite)).toBe(true);
    }
    expect(sim.end_effector('left_arm')[0]).toBeGreaterThan(0); // the human's left is +X
    expect(sim.end_effector('right_arm')[0]).toBeLessThan(0);
    expect(sim.end_effector('left_arm')[1]).toBeGreaterThan(0.9); // raised forward
    expect(sim.end_effector('left_leg')[1]).toBeLessThan(0.05); // the foot on the floor
  });

  it.each(['tail', '', 'LEFT_ARM', 'left arm'])('end_effector(%j) throws naming it and keeps the state', (bad) => {
    sim.step(5);
    const digest = sim.state_digest();
    let message = '';
    try {
      sim.end_effector(bad);
    } catch (error) {
      message = error instanceof Error ? error.message : String(error);
    }
    expect(message).toContain(`'${bad}'`);
    expect(message).toContain('left_arm');
    expect(sim.state_digest()).toBe(digest);
  });

  it('eyes(): two eyes of radius 12 mm, left (+X) first, in front of the skull at head height', () => {
    const eyes = sim.eyes();
    expect(eyes).toHaveLength(8);
    const [left, right] = [eyes.slice(0, 4), eyes.slice(4, 8)];
    expect(left[3]).toBeCloseTo(0.012, 9);
    expect(right[3]).toBeCloseTo(0.012, 9);
    expect(left[0]).toBeGreaterThan(0);
    expect(right[0]).toBeCloseTo(-left[0], 9);
    expect(left[1]).toBeCloseTo(right[1], 9);
    const skull = sim.body_names().indexOf('skull');
    const pose = sim.body_poses();
    expect(left[1]).toBeGreaterThan(pose[7 * skull + 1]);
    expect(left[2]).toBeGreaterThan(pose[7 * skull + 2]);
    expect(Math.abs(left[0] - right[0])).toBeGreaterThan(0.05); // inter-pupillary distance
    expect(Math.abs(left[0] - right[0])).toBeLessThan(0.075);
  });

  it('max_joint_speed: 0 at rest, fast while the arms fall, small once settled', () => {
    expect(sim.max_joint_speed()).toBe(0);
    sim.step(1000);
    expect(sim.max_joint_speed()).toBeGreaterThan(1);
    sim.step(19000);
    expect(sim.max_joint_speed()).toBeLessThan(0.1);
  });

  it('after settling: contacts with the seat and the floor; thighs at seat height, feet on the floor', () => {
    sim.step(5000);
    expect(sim.contacts).toBeGreaterThan(0);
    const names = sim.body_names();
    const poses = sim.body_poses();
    const seatTop = sim.supports()[4];
    for (const side of ['left', 'right']) {
      const knee = names.indexOf(`${side}_shank`);
      const kneeHeight = poses[7 * knee + 1];
      expect(kneeHeight).toBeGreaterThan(seatTop); // thighs resting on the seat, not sunk through it
      expect(kneeHeight).toBeLessThan(seatTop + 0.15);
      expect(sim.end_effector(`${side}_leg`)[1]).toBeLessThan(0.03); // feet on the floor
      expect(sim.end_effector(`${side}_leg`)[1]).toBeGreaterThan(-0.01);
    }
    expect(sim.warnings).toBe(0);
  });
});
