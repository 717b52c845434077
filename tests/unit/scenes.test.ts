//! The scene registry with the real wasm: every scene builds a room from supports(), and
//! "arm-without-muscles" (thesis 5.1) restarts the simulation from its raised-arm pose
//! and captions what to watch for; "muscle-deactivation" (5.1.1) switches the neck off at
//! 2 s and on at 4 s of simulated time however the steps are chunked; "ball-tracking" moves
//! the ball along its path; "reach" presets the oracle and a target within the right hand's
//! reach (tests/unit/reach_control.test.ts follows it).
import { readFileSync } from 'node:fs';
import * as THREE from 'three/webgpu';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BALL_TICK, ballOnPath } from '../../web/src/scenes/ball_tracking';
import { SCENES, SCENE_NAMES } from '../../web/src/scenes/index';
import { ScenePlayer } from '../../web/src/scenes/scene_player';
import { Simulation } from '../../web/src/sim/simulation';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));
let sim: Simulation;
beforeAll(async () => {
  sim = await Simulation.load(bytes);
});
afterAll(() => sim.free());

describe('scenes', () => {
  it('lists default first, then the thesis scenes', () => {
    expect(SCENE_NAMES).toEqual(['default', 'arm-without-muscles', 'muscle-deactivation', 'ball-tracking', 'reach', 'cannon']);
  });

  it.each(SCENE_NAMES)('%s adds the stool with its seat at the simulated seat height', (name) => {
    const scene = new THREE.Scene();
    SCENES[name]({ scene, sim });
    const stool = scene.getObjectByName('stool')!;
    expect(stool).toBeDefined();
    scene.updateMatrixWorld(true);
    expect(new THREE.Box3().setFromObject(stool).max.y).toBeCloseTo(sim.supports()[4], 6);
  });

  it('arm-without-muscles resets to the raised-arm pose and has a caption', () => {
    sim.step(1500);
    const info = SCENES['arm-without-muscles']({ scene: new THREE.Scene(), sim });
    expect(sim.time).toBe(0);
    expect(sim.maxJointSpeed()).toBe(0);
    expect(sim.endEffector('left_arm')[1]).toBeGreaterThan(0.9);
    expect(info.caption).toMatch(/^Arm without muscles/);
  });
});

/** Head pitch (deg) from the skull pose: forward f = R·(0, 0, 1), pitch = atan2(−f.y, f.z). */
function headPitch(sim: Simulation): number {
  const i = sim.bodyNames().indexOf('skull');
  const [x, y, z, w] = Array.from(sim.bodyPoses().slice(7 * i + 3, 7 * i + 7));
  const f = new THREE.Vector3(0, 0, 1).applyQuaternion(new THREE.Quaternion(x, y, z, w));
  return (Math.atan2(-f.y, f.z) * 180) / Math.PI;
}

describe('muscle-deactivation', () => {
  it('holds the head, drops it with the neck off from 2 s, lifts it from 4 s', () => {
    const info = SCENES['muscle-deactivation']({ scene: new THREE.Scene(), sim });
    const player = new ScenePlayer(sim, info.script);
    expect(sim.time).toBe(0);
    expect(player.phase()?.id).toBe('hold');
    player.step(1999);
    expect(Math.abs(headPitch(sim))).toBeLessThan(1);
    expect(sim.isGroupActive('neck')).toBe(true);
    player.step(1); // t = 2 s exactly
    expect(sim.isGroupActive('neck')).toBe(false);
    expect(player.phase()?.id).toBe('neck-off');
    player.step(500);
    expect(headPitch(sim)).toBeGreaterThan(15);
    player.step(3000); // across t = 4 s in one call
    expect(sim.isGroupActive('neck')).toBe(true);
    expect(player.phase()?.id).toBe('neck-on');
    expect(Math.abs(headPitch(sim))).toBeLessThan(3);
    expect(sim.warnings).toBe(0);
  });

  it('restarts held, with the neck on, after a reset in the neck-off phase', () => {
    const info = SCENES['muscle-deactivation']({ scene: new THREE.Scene(), sim });
    const player = new ScenePlayer(sim, info.script);
    player.step(2500);
    expect(sim.isGroupActive('neck')).toBe(false);
    player.reset();
    expect(sim.time).toBe(0);
    expect(sim.isGroupActive('neck')).toBe(true);
    player.step(1000);
    expect(Math.abs(headPitch(sim))).toBeLessThan(1);
  });
});

describe('reach', () => {
  it('presets the oracle and a target in front of the chest, right hand reaching', () => {
    const info = SCENES.reach({ scene: new THREE.Scene(), sim });
    expect(info.control).toMatchObject({ controller: 'oracle', limb: 'right_arm' });
    const [x, y, z] = info.control!.target!;
    expect(x).toBeLessThan(0); // the human's right
    expect(y).toBeGreaterThan(0.7);
    expect(z).toBeGreaterThan(0.2); // in front of the chest
    expect(info.caption).toMatch(/^Reach/);
  });
});

describe('ball-tracking', () => {
  it('moves the ball along its path with the eyes straight ahead', () => {
    const info = SCENES['ball-tracking']({ scene: new THREE.Scene(), sim });
    const player = new ScenePlayer(sim, info.script);
    expect(sim.ball().pos).toEqual(ballOnPath(0).pos);
    player.step(1234);
    const expected = ballOnPath(1.234).pos;
    sim.ball().pos.forEach((v, c) => expect(v).toBeCloseTo(expected[c], 3)); // linear between ticks
    expect(BALL_TICK).toBe(0.01);
    expect(sim.eyeAngles('left')).toEqual([0, 0]);
    expect(info.display?.photoreceptorRays).toBe(true);
  });
});
