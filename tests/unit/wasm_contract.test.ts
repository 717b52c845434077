//! The real wasm package (sim-wasm/pkg, from `bash scripts/build-wasm.sh`) loaded in Node:
//! checks the contract the browser relies on — fixed-step time, finite energy, poses and
//! shapes of the documented sizes, and bad input rejected by a message naming the value
//! with the state left exactly as it was.
import { readFileSync } from 'node:fs';
import { beforeAll, beforeEach, describe, expect, it } from 'vitest';
import init, { Simulation } from '../../sim-wasm/pkg/homunculus_sim.js';

const WASM = new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url);

beforeAll(async () => {
  await init({ module_or_path: readFileSync(WASM) });
});

/** Message of what `call` throws (fails the test if it does not throw). */
function thrownMessage(call: () => unknown): string {
  try {
    call();
  } catch (error) {
    return error instanceof Error ? error.message : String(error);
  }
  throw new Error('expected a throw');
}

describe('Simulation (wasm)', () => {
  let sim: Simulation;
  beforeEach(() => {
    sim?.free();
    sim = new Simulation();
  });

  it('starts at time 0 with a 1 ms step and consistent sizes', () => {
    expect(sim.time).toBe(0);
    expect(sim.dt).toBe(0.001);
    expect(sim.nv).toBeGreaterThan(0);
    expect(sim.q()).toHaveLength(sim.nv);
    expect(sim.qd()).toHaveLength(sim.nv);
    expect(sim.joint_names()).toHaveLength(sim.nv);
    expect(sim.warnings).toBe(0);
  });

  it('advances time by exactly n·dt after step(n)', () => {
    sim.step(1);
    expect(sim.time).toBeCloseTo(sim.dt, 12);
    sim.step(250);
    expect(sim.time).toBeCloseTo(251 * sim.dt, 12);
  });

  it('keeps energy finite, and the arms move under gravity', () => {
    const q0 = sim.q();
    expect(Number.isFinite(sim.energy())).toBe(true);
    sim.step(500);
    expect(Number.isFinite(sim.energy())).toBe(true);
    const q1 = sim.q();
    expect(q1.every(Number.isFinite)).toBe(true);
    expect(q1.some((value, i) => Math.abs(value - q0[i]) > 1e-3)).toBe(true);
    expect(sim.warnings).toBe(0);
  });

  it('exposes poses and shapes of 7 floats per body, with unit quaternions', () => {
    const n = sim.body_count();
    expect(sim.body_names()).toHaveLength(n);
    const poses = sim.body_poses();
    const shapes = sim.body_shapes();
    expect(poses).toHaveLength(7 * n);
    expect(shapes).toHaveLength(7 * n);
    for (let i = 0; i < n; i++) {
      const [qx, qy, qz, qw] = poses.slice(7 * i + 3, 7 * i + 7);
      expect(Math.hypot(qx, qy, qz, qw)).toBeCloseTo(1, 9);
      expect(shapes[7 * i + 6]).toBeGreaterThanOrEqual(0);
    }
    const fixed = sim.fixed_shapes();
    expect(fixed.length % 7).toBe(0);
    expect(fixed.length).toBeGreaterThan(0);
    expect([...poses, ...shapes, ...fixed].every(Number.isFinite)).toBe(true);
  });

  it.each([Number.NaN, -1, 0, 0.5, 1e6 + 1])('step(%s) throws naming the value and keeps the state', (n) => {
    sim.step(10);
    const [time, q, digest] = [sim.time, sim.q(), sim.state_digest()];
    expect(thrownMessage(() => sim.step(n))).toContain(String(n));
    expect(sim.time).toBe(time);
    expect(sim.q()).toEqual(q);
    expect(sim.state_digest()).toBe(digest);
  });

  it.each([Number.NaN, -0.001, 0])('set_dt(%s) throws naming the value and keeps dt and state', (dt) => {
    sim.step(3);
    const [time, q] = [sim.time, sim.q()];
    expect(thrownMessage(() => sim.set_dt(dt))).toContain(String(dt));
    expect(sim.dt).toBe(0.001);
    expect(sim.time).toBe(time);
    expect(sim.q()).toEqual(q);
  });

  it('set_dt accepts a valid step', () => {
    sim.set_dt(0.002);
    sim.step(10);
    expect(sim.time).toBeCloseTo(0.02, 12);
  });

  it('set_q rejects a wrong length or a non-finite entry, naming it, and keeps q', () => {
    const q = sim.q();
    const short = new Float64Array(sim.nv - 1);
    expect(thrownMessage(() => sim.set_q(short))).toContain(String(sim.nv - 1));
    const bad = Float64Array.from(q);
    bad[2] = Number.NaN;
    const message = thrownMessage(() => sim.set_q(bad));
    expect(message).toContain('NaN');
    expect(message).toContain('2');
    expect(sim.q()).toEqual(q);
  });

  it('reset restores the initial q and time 0', () => {
    const q0 = sim.q();
    const digest0 = sim.state_digest();
    sim.step(300);
    sim.reset();
    expect(sim.time).toBe(0);
    expect(sim.q()).toEqual(q0);
    expect(sim.qd().every((v) => v === 0)).toBe(true);
    expect(sim.state_digest()).toBe(digest0);
  });

  it('is deterministic: two simulations agree bit for bit', () => {
    const other = new Simulation();
    sim.step(777);
    other.step(777);
    expect(other.state_digest()).toBe(sim.state_digest());
    other.free();
  });
});
