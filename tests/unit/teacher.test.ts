/**
 * The teacher through wasm (web/src/sim/teacher.ts over sim-wasm/src/control/teacher.rs): one
 * tick sends the chosen arm to where the ball's path crosses its plane, aims the eyes as
 * foveatingAngles does and keeps the plane through the throw; a still ball out of reach sends
 * no limb; no ball, no eye targets; a bad setting is refused by name with the targets kept.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { Simulation, simConstants, LIMBS } from '../../web/src/sim/simulation';
import { interceptPoint, teacherTick, type TeacherSettings } from '../../web/src/sim/teacher';
import { defaultCycleParams } from '../../web/src/cycle/params';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));

describe('the teacher', () => {
  let sim: Simulation;
  let settings: TeacherSettings;
  beforeAll(async () => {
    sim = await Simulation.load(bytes);
    settings = defaultCycleParams();
  });
  afterAll(() => sim.free());

  it('sends the chosen arm to the crossing of its plane, keeps the plane and aims the eyes', () => {
    sim.reset();
    sim.setController('oracle');
    const pos = [0.15, 1.0, 4.0];
    const vel = [0, 1.5, -8];
    sim.setBall(pos, vel, 0.06);
    const g = simConstants().GRAVITY;
    const first = teacherTick(sim, settings);
    expect(first.reaching === 'left_arm' || first.reaching === 'right_arm').toBe(true);
    const limb = first.reaching!;
    const aim = first.aims[limb];
    expect(aim[2]).toBeGreaterThanOrEqual(settings.interceptZ);
    expect(aim[2]).toBeLessThanOrEqual(settings.oracleFarZ);
    expect(aim).toEqual(interceptPoint(pos, vel, aim[2], g, 0));
    expect(first.eyes!.left.target).toEqual(sim.sensorimotor.foveatingAngles('left', pos));
    expect(first.eyes!.right.retinal).toEqual(sim.sensorimotor.retinalAngles('right', pos));
    for (const other of LIMBS) expect(first.effectors[other]).toEqual(sim.endEffector(other));
    sim.step(100);
    const ball = sim.ball();
    const later = teacherTick(sim, settings);
    expect(later.reaching).toBe(limb);
    expect(later.aims[limb][2]).toBe(aim[2]);
    expect(later.aims[limb]).toEqual(interceptPoint(ball.pos, ball.vel, aim[2], g, 0));
  });

  it('sends no limb for a still ball out of reach and sets no eyes without a ball', () => {
    sim.reset();
    sim.setBall([0, 1, 3], [0, 0, 0], 0.06);
    const still = teacherTick(sim, settings);
    expect(still.reaching).toBeNull();
    for (const limb of LIMBS) expect(still.aims[limb]).toEqual([0, 1, 3]);
    sim.setBall([0, 1, 3], [0, 0, 0], 0);
    expect(teacherTick(sim, settings).eyes).toBeNull();
  });

  it('refuses a bad setting by name', () => {
    sim.reset();
    expect(() => teacherTick(sim, { ...settings, oracleHandSpeed: 0 })).toThrow('teacher hand speed');
    expect(() => teacherTick(sim, { ...settings, oracleFarZ: 0.1 })).toThrow('teacher far plane z');
    expect(() => teacherTick(sim, { ...settings, limbChoice: 'closest' as never })).toThrow("'closest'");
  });
});
