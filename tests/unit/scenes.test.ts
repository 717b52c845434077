//! The scene registry with the real wasm: every scene builds a room from supports(), and
//! "arm-without-muscles" (thesis 5.1) restarts the simulation from its raised-arm pose
//! and captions what to watch for.
import { readFileSync } from 'node:fs';
import * as THREE from 'three/webgpu';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { SCENES, SCENE_NAMES } from '../../web/src/scenes/index';
import { Simulation } from '../../web/src/sim/simulation';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));
let sim: Simulation;
beforeAll(async () => {
  sim = await Simulation.load(bytes);
});
afterAll(() => sim.free());

describe('scenes', () => {
  it('lists default first, then arm-without-muscles', () => {
    expect(SCENE_NAMES.slice(0, 2)).toEqual(['default', 'arm-without-muscles']);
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
