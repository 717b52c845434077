//! The sensorimotor cycle's oracle path (web/src/cycle/sensorimotor_cycle.ts) with the real
//! wasm module: the eyes foveate a ball held still to within 1°, the head turns toward it, the
//! limb choice sends an arm to a high ball and a leg to a low one, and 'none' leaves the
//! activations as set. Seeded: fixed ball positions, deterministic physics.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { SensorimotorCycle } from '../../web/src/cycle/sensorimotor_cycle';
import { restInHoldingPose } from '../../web/src/scenes/holding_pose';
import { EYE_NAMES, Simulation } from '../../web/src/sim/simulation';
import { gazeMissDeg } from '../../web/src/eval/common';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));


describe('sensorimotor cycle, oracle path', () => {
  it('foveates a static ball to within 1° and turns the head toward it', async () => {
    const sim = await Simulation.load(bytes);
    restInHoldingPose(sim);
    const ball: [number, number, number] = [0.45, 1.35, 0.9]; // up and to the human's left
    sim.setBall(ball, [0, 0, 0], 0.1);
    const cycle = new SensorimotorCycle(sim, null);
    cycle.setMode('oracle');
    expect(sim.controller).toBe('oracle');
    const head0 = sim.headOrientation();
    const wanted = sim.headAnglesToward(ball);
    // The ball has gravity now: hold it in place (re-placed at rest every control period).
    for (let k = 0; k < 75; k++) {
      sim.setBall(ball, [0, 0, 0], 0.1);
      await cycle.advance(cycle.periodSteps); // 1.5 s in all: 75 control ticks
    }
    const head = sim.headOrientation();
    const misses = EYE_NAMES.map((eye) => gazeMissDeg(sim, eye, ball));
    console.log(`cycle_oracle: gaze → ball ${misses.map((m) => m.toFixed(3)).join(', ')} deg; head (${head.map((a) => a.toFixed(3))}) rad from (${head0.map((a) => a.toFixed(3))}), look-at (${wanted.map((a) => a.toFixed(3))})`);
    for (const miss of misses) expect(miss).toBeLessThan(1);
    expect(head[0]).toBeGreaterThan(head0[0] + 0.5 * (wanted[0] - head0[0])); // turned left, most of the way
    expect(head[1]).toBeGreaterThan(head0[1] + 0.5 * (wanted[1] - head0[1])); // and up
    expect(cycle.last?.mode).toBe('oracle');
    expect(cycle.reachingLimb).toBe('left_arm'); // the nearer arm for a high ball on the left
    sim.free();
  }, 60_000);

  it('sends a leg to a low ball and no limb to a far one', async () => {
    const sim = await Simulation.load(bytes);
    restInHoldingPose(sim);
    const cycle = new SensorimotorCycle(sim, null);
    cycle.setMode('oracle');
    sim.setBall([-0.25, 0.3, 0.7], [0, 0, 0], 0.1); // low, on the human's right
    await cycle.advance(1);
    expect(cycle.reachingLimb).toBe('right_leg');
    sim.setBall([0, 1.2, 4], [0, 0, 0], 0.1); // across the room
    await cycle.advance(cycle.periodSteps);
    expect(cycle.reachingLimb).toBeNull();
    sim.free();
  }, 60_000);

  it("under 'none' ticks nothing and leaves the activations as set", async () => {
    const sim = await Simulation.load(bytes);
    restInHoldingPose(sim);
    const before = sim.activations();
    const cycle = new SensorimotorCycle(sim, null);
    cycle.setMode('none');
    await cycle.advance(100);
    expect(cycle.last).toBeNull();
    expect(sim.activations()).toEqual(before);
    expect(sim.time).toBeCloseTo(100 * sim.dt, 12);
    sim.free();
  });
});
