//! The wrapper's muscle and vision calls (web/src/sim/simulation.ts) over the real wasm:
//! sizes and layouts the views rely on, the group on/off record, and bad input rejected
//! with an Error naming the value while the simulation keeps its state.
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { EYE_NAMES, Simulation, simConstants } from '../../web/src/sim/simulation';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));
let sim: Simulation;
beforeAll(async () => {
  sim = await Simulation.load(bytes);
});
afterAll(() => sim.free());

const GROUPS = ['neck', 'left_arm', 'right_arm', 'left_leg', 'right_leg'];

describe('muscles through the wrapper', () => {
  it('has 352 uniquely named muscles in five groups', () => {
    expect(sim.muscleCount).toBe(352);
    const names = sim.muscleNames();
    expect(new Set(names).size).toBe(352);
    expect(sim.muscleGroupNames()).toEqual(GROUPS);
    const ids = sim.muscleGroupIds();
    const perGroup = GROUPS.map((_, g) => ids.filter((id) => id === g).length);
    expect(perGroup).toEqual([216, 29, 29, 39, 39]);
    expect(sim.muscleIndex(names[300])).toBe(300);
  });

  it('gives paths of ≥ 2 finite world points per muscle, consistent with the offsets', () => {
    const offsets = sim.musclePathOffsets();
    const points = sim.musclePaths();
    expect(offsets).toHaveLength(353);
    expect(offsets[0]).toBe(0);
    expect(points).toHaveLength(3 * offsets[352]);
    for (let k = 0; k < 352; k++) expect(offsets[k + 1] - offsets[k]).toBeGreaterThanOrEqual(2);
    expect(points.every(Number.isFinite)).toBe(true);
    expect(sim.muscleLengths()).toHaveLength(352);
    expect(sim.muscleTensions()).toHaveLength(352);
  });

  it('holds the neck, records group switches, and activations follow', () => {
    sim.reset();
    expect(sim.holdPose('neck')).toBeLessThan(1e-3);
    const neck = sim.muscleGroupIds().map((g) => (g === 0 ? 1 : 0));
    const voluntary = sim.activations().reduce((sum, a, i) => sum + a * neck[i], 0);
    expect(voluntary).toBeGreaterThan(0);
    sim.step(10);
    expect(sim.effectiveActivations().reduce((sum, a, i) => sum + a * neck[i], 0)).toBeGreaterThan(0);

    sim.setGroupActive('neck', false);
    expect(sim.isGroupActive('neck')).toBe(false);
    sim.step(10);
    expect(sim.effectiveActivations().reduce((sum, a, i) => sum + a * neck[i], 0)).toBe(0);
    sim.setGroupActive('neck', true);
    expect(sim.isGroupActive('neck')).toBe(true);
  });

  it('names an unknown muscle or group and a non-boolean switch; the state is kept', () => {
    sim.reset();
    sim.step(3);
    const digest = sim.stateDigest();
    expect(() => sim.muscleIndex('tail_wagger')).toThrow("Unknown muscle 'tail_wagger'");
    expect(() => sim.muscleIndex(7 as unknown as string)).toThrow('7 (number)');
    expect(() => sim.setGroupActive('tail', false)).toThrow("'tail'");
    expect(() => sim.holdPose('tail')).toThrow("'tail'");
    expect(() => sim.setGroupActive('neck', 'no' as unknown as boolean)).toThrow('got no (string)');
    expect(() => sim.isGroupActive('tail')).toThrow("'tail'");
    expect(() => sim.setActivations(new Float64Array(352).fill(Number.NaN))).toThrow(/NaN/);
    expect(sim.isGroupActive('neck')).toBe(true);
    expect(sim.stateDigest()).toBe(digest);
  });
});

describe('world and eyes through the wrapper', () => {
  it('starts with the ball in front of the face and the eyes straight ahead', () => {
    sim.reset();
    expect(sim.ball()).toEqual({ pos: [0, 1.1, 2], vel: [0, 0, 0], radius: 0.1 });
    for (const eye of EYE_NAMES) {
      expect(sim.eyeAngles(eye)).toEqual([0, 0]);
      const gaze = sim.gaze(eye);
      expect(Math.hypot(...gaze)).toBeCloseTo(1, 12);
      expect(gaze[2]).toBeCloseTo(1, 9); // along +Z
      expect(sim.pupil(eye)[2]).toBeGreaterThan(0);
    }
  });

  it('gives ONVs of 40 × 90 × RGB in [0, 1]; the cortical map is the same array', () => {
    sim.reset();
    const onv = sim.onv('left');
    expect(onv).toBeInstanceOf(Float32Array);
    expect(onv).toHaveLength(3 * simConstants().RETINA_RINGS * simConstants().RETINA_ANGLES);
    expect(onv.every((v) => v >= 0 && v <= 1)).toBe(true);
    expect(Array.from(sim.corticalMap('left'))).toEqual(Array.from(onv));
    expect(sim.retinaLayout('right')).toHaveLength(2 * simConstants().RETINA_RINGS * simConstants().RETINA_ANGLES);
  });

  it('moves the ball, turns the eyes, and gives unit ray directions', () => {
    sim.reset();
    sim.setBall([0.3, 1.2, 1.5], [0, 0, -1], 0.05);
    expect(sim.ball()).toEqual({ pos: [0.3, 1.2, 1.5], vel: [0, 0, -1], radius: 0.05 });
    sim.setBall([0, 1.2, 1.5]); // at rest, radius kept
    expect(sim.ball()).toEqual({ pos: [0, 1.2, 1.5], vel: [0, 0, 0], radius: 0.05 });
    sim.setEyeAngles('right', 0.2, -0.1);
    expect(sim.eyeAngles('right')).toEqual([0.2, -0.1]);
    const g = sim.gaze('right');
    expect(g[0]).toBeCloseTo(Math.sin(0.2) * Math.cos(0.1), 9);
    expect(g[1]).toBeCloseTo(-Math.sin(0.1), 9);
    const directions = sim.photoreceptorDirections('left', 20);
    expect(directions).toHaveLength((3 * 3600) / 20);
    for (let i = 0; i < directions.length; i += 3) {
      expect(Math.hypot(directions[i], directions[i + 1], directions[i + 2])).toBeCloseTo(1, 9);
    }
  });

  it('names a bad eye, stride or ball value and keeps the ball', () => {
    sim.reset();
    const before = sim.ball();
    expect(() => sim.setBall([0, Number.NaN, 1])).toThrow('ball position[1] must be finite, got NaN');
    expect(() => sim.setBall([0, 1, 1], [0, 0, Infinity])).toThrow('ball velocity[2]');
    expect(() => sim.setBall([0, 1, 1], [0, 0, 0], -1)).toThrow('-1');
    expect(() => sim.setBall([0, 1])).toThrow('length');
    expect(sim.ball()).toEqual(before);
    expect(() => sim.onv('middle')).toThrow("'middle'");
    expect(() => sim.eyeAngles(3 as unknown as string)).toThrow('3 (number)');
    expect(() => sim.setEyeAngles('left', 2, 0)).toThrow('2');
    expect(() => sim.photoreceptorDirections('left', 0)).toThrow('stride must be an integer ≥ 1, got 0');
    expect(() => sim.photoreceptorDirections('left', 1.5)).toThrow('1.5');
  });
});
