//! The controller choice and the reach target (web/src/app/reach_control.ts) over the
//! real wasm: the head looks at the target through the Rust look-at and the chosen hand
//! reaches it under the oracle; 'dnn' is refused by name and the oracle kept; a reset of
//! the reach scene restarts it under the oracle; bad targets and limbs change nothing.
import { readFileSync } from 'node:fs';
import * as THREE from 'three/webgpu';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_TARGET, ReachControl, TARGET_BOUNDS, checkTargetLimb, clampTarget } from '../../web/src/app/reach_control';
import { SCENES } from '../../web/src/scenes/index';
import { ScenePlayer } from '../../web/src/scenes/scene_player';
import { Simulation } from '../../web/src/sim/simulation';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));
let sim: Simulation;
beforeAll(async () => {
  sim = await Simulation.load(bytes);
});
afterAll(() => sim.free());

const distance = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

/** The reach scene as the app wires it: its preset, and the control re-applied after every restart. */
function reachScene() {
  const warnings: string[] = [];
  const reach = new ReachControl(sim, (message) => warnings.push(message));
  const info = SCENES.reach({ scene: new THREE.Scene(), sim });
  reach.preset(info.control!);
  const player = new ScenePlayer(sim, info.script ?? null, () => reach.apply());
  return { reach, player, warnings };
}

describe('clampTarget and checkTargetLimb', () => {
  it('keeps targets in the box around the human and names a bad limb', () => {
    expect(clampTarget([0, 1, 0.3])).toEqual([0, 1, 0.3]);
    expect(clampTarget([-9, -1, 9])).toEqual([TARGET_BOUNDS.min[0], TARGET_BOUNDS.min[1], TARGET_BOUNDS.max[2]]);
    expect(checkTargetLimb('none')).toBe('none');
    expect(() => checkTargetLimb('tail')).toThrow("'tail'");
  });
});

describe('ReachControl under the oracle', () => {
  it('the reach scene starts the oracle with the right hand on the target in front of the chest', () => {
    const { reach, player } = reachScene();
    expect(sim.controller).toBe('oracle');
    expect(reach.controller).toBe('oracle');
    expect(reach.markerVisible).toBe(true);
    expect(reach.target).toEqual(DEFAULT_TARGET);
    const before = distance(sim.endEffector('right_arm'), DEFAULT_TARGET);
    player.step(1000);
    const after = distance(sim.endEffector('right_arm'), DEFAULT_TARGET);
    expect(before).toBeGreaterThan(0.3);
    expect(after).toBeLessThan(0.02);
    const [theta, phi] = sim.headOrientation();
    expect(Math.abs(theta - reach.headTarget[0])).toBeLessThan(0.02);
    expect(Math.abs(phi - reach.headTarget[1])).toBeLessThan(0.02);
    expect(reach.headTarget[0]).toBeLessThan(0); // the target is to the human's right
    expect(sim.warnings).toBe(0);
  });

  it('a moved target is followed by the head and the chosen limb; the others let go', () => {
    const { reach, player } = reachScene();
    player.step(500);
    const target: [number, number, number] = [0.15, 1.05, 0.4]; // in front, to the left
    reach.setTarget(target, 'left_arm');
    expect(reach.headTarget[0]).toBeGreaterThan(0);
    const [theta0, phi0] = sim.headOrientation();
    const headError = (t: number, p: number) => Math.hypot(t - reach.headTarget[0], p - reach.headTarget[1]);
    const handBefore = distance(sim.endEffector('left_arm'), target);
    player.step(1000);
    const [theta1, phi1] = sim.headOrientation();
    expect(headError(theta1, phi1)).toBeLessThan(0.2 * headError(theta0, phi0));
    expect(distance(sim.endEffector('left_arm'), target)).toBeLessThan(0.3 * handBefore);
    expect(distance(sim.endEffector('right_arm'), DEFAULT_TARGET)).toBeGreaterThan(0.1); // back to its posture
  });

  it("refuses 'dnn' by name, tells the user and keeps the oracle", () => {
    const { reach, warnings } = reachScene();
    expect(() => reach.setController('dnn')).toThrow("'dnn'");
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toContain("keeping 'oracle'");
    expect(reach.controller).toBe('oracle');
    expect(sim.controller).toBe('oracle');
    reach.params.controller = 'dnn'; // as the GUI writes it before its onChange
    expect(reach.trySetController('dnn')).toBe(false);
    expect(reach.params.controller).toBe('oracle');
    reach.setController('none');
    expect(sim.controller).toBe('none');
    expect(reach.markerVisible).toBe(false);
    reach.setShowTarget(true);
    expect(reach.markerVisible).toBe(true);
  });

  it('bad targets are named and change nothing', () => {
    const { reach } = reachScene();
    const [before, head] = [reach.target, sim.headTarget()];
    expect(() => reach.setTarget([0, Number.NaN, 1])).toThrow('NaN');
    expect(() => reach.setTarget([0, 1, 0.5], 'tail')).toThrow("'tail'");
    expect(() => reach.setTarget([0, 1] as unknown as number[])).toThrow('[0, 1]');
    expect(reach.target).toEqual(before);
    expect(sim.headTarget()).toEqual(head);
    expect(reach.params.limb).toBe('right_arm');
  });

  it('a reset restarts the reach scene: the oracle again, the hand back at rest, reaching the same way', () => {
    const { player } = reachScene();
    const hold = sim.endEffector('right_arm');
    player.step(700);
    const reached = sim.endEffector('right_arm');
    sim.setController('none'); // what a user might do before resetting
    player.reset();
    expect(sim.time).toBe(0);
    expect(sim.controller).toBe('oracle');
    expect(distance(sim.endEffector('right_arm'), hold)).toBeLessThan(1e-9);
    player.step(700);
    // Not bit for bit: the core's reset keeps the last step's contact torques, which the
    // oracle's first tick reads (sim-wasm, not this layer); the motion agrees to < 1 mm.
    expect(distance(sim.endEffector('right_arm'), reached)).toBeLessThan(1e-3);
  });

  it("re-applying 'none' keeps a scene's holding reflex (muscle-deactivation still lifts the head)", () => {
    const reach = new ReachControl(sim);
    const info = SCENES['muscle-deactivation']({ scene: new THREE.Scene(), sim });
    sim.setController('none');
    const player = new ScenePlayer(sim, info.script ?? null, () => reach.apply());
    player.step(2000);
    const held = sim.headOrientation()[1];
    player.step(2000); // neck off at 2 s, back on at 4 s
    player.step(2000);
    expect(Math.abs(sim.headOrientation()[1] - held)).toBeLessThan(0.05);
  });
});
