//! The muscle and vision meshes built in Node from the real wasm: one line segment per
//! consecutive pair of path points at musclePaths(), coloured by group and activation;
//! the picked muscle highlighted; photoreceptor rays from the pupils; gaze lines ending on
//! the ball when the eye looks at it; eye meshes turned by their angles.
import { readFileSync } from 'node:fs';
import * as THREE from 'three/webgpu';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { GROUP_COLORS, HIGHLIGHT_COLOR, IDLE_BRIGHTNESS } from '../../web/src/render/muscle_colors';
import { MuscleView } from '../../web/src/render/muscle_view';
import { SimView } from '../../web/src/render/sim_view';
import { GAZE_LENGTH, RAY_LENGTH, RAY_STRIDE, gazeEnd } from '../../web/src/render/vision_view';
import { Simulation } from '../../web/src/sim/simulation';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));
let sim: Simulation;
let view: SimView;
beforeAll(async () => {
  sim = await Simulation.load(bytes);
  view = new SimView(sim);
});
afterAll(() => {
  view.dispose();
  sim.free();
});

const positionsOf = (mesh: THREE.LineSegments) => mesh.geometry.getAttribute('position').array as Float32Array;

describe('MuscleView', () => {
  it('draws every muscle path as a polyline at musclePaths()', () => {
    sim.reset();
    sim.step(50);
    view.sync(sim);
    const muscles: MuscleView = view.muscles;
    const offsets = sim.musclePathOffsets();
    expect(muscles.segmentCount).toBe(offsets[352] - 352);
    const points = sim.musclePaths();
    const drawn = positionsOf(muscles.lines);
    // Segment 0 joins the first muscle's points 0 and 1.
    for (let c = 0; c < 6; c++) expect(drawn[c]).toBeCloseTo(points[c], 5);
    // The last segment ends at the last point.
    const last = drawn.length - 3;
    for (let c = 0; c < 3; c++) expect(drawn[last + c]).toBeCloseTo(points[points.length - 3 + c], 5);
  });

  it('colours by group hue, brighter when active, and highlights the pick', () => {
    sim.reset();
    sim.holdPose('neck');
    sim.step(5);
    const muscles = view.muscles;
    const activations = sim.effectiveActivations();
    const names = sim.muscleNames();
    // The most active neck muscle, and a leg muscle at rest.
    let strongest = 0;
    for (let k = 0; k < 216; k++) if (activations[k] > activations[strongest]) strongest = k;
    const leg = names.findIndex((n, k) => k >= 216 && n.includes('left') && sim.muscleGroupIds()[k] === 3 && activations[k] === 0);
    expect(leg).toBeGreaterThan(0);
    view.sync(sim);
    const segmentOf = (k: number) => sim.musclePathOffsets()[k] - k; // segments before muscle k
    const neckColor = muscles.segmentColor(segmentOf(strongest));
    const legColor = muscles.segmentColor(segmentOf(leg));
    const brightness = (c: number[], full: readonly number[]) => c[0] / full[0];
    expect(activations[strongest]).toBeGreaterThan(0.02);
    // Brightness is linear in the activation above the idle floor.
    expect(brightness(neckColor, GROUP_COLORS.neck)).toBeCloseTo(IDLE_BRIGHTNESS + (1 - IDLE_BRIGHTNESS) * activations[strongest], 5);
    expect(brightness(legColor, GROUP_COLORS.left_leg)).toBeCloseTo(IDLE_BRIGHTNESS, 5);

    muscles.select(leg);
    view.sync(sim);
    expect(muscles.segmentColor(segmentOf(leg))).toEqual(HIGHLIGHT_COLOR.map((v) => Math.fround(v)));
    const tubes = muscles.highlight.children.filter((tube) => tube.visible);
    expect(tubes).toHaveLength(sim.musclePathOffsets()[leg + 1] - sim.musclePathOffsets()[leg] - 1);
    muscles.select(null);
    view.sync(sim);
    expect(muscles.highlight.children.every((tube) => !tube.visible)).toBe(true);
  });
});

describe('SkinView', () => {
  it('wraps every collision capsule, each moving one placed at its body pose, only while shown', () => {
    sim.reset();
    const positive = (shapes: Float64Array) => Array.from({ length: shapes.length / 7 }, (_, i) => shapes[7 * i + 6]).filter((r) => r > 0).length;
    expect(view.skin.capsuleCount).toBe(positive(sim.bodyShapes()) + positive(sim.fixedShapes()));
    view.apply({ muscles: true, skin: true, photoreceptorRays: false, gazeLines: true, retinaPanels: false });
    sim.step(200);
    view.sync(sim);
    view.skin.root.updateMatrixWorld(true);
    const poses = sim.bodyPoses();
    const shapes = sim.bodyShapes();
    const i = sim.bodyNames().indexOf('right_forearm');
    const body = view.skin.root.getObjectByName('skin_right_forearm')!;
    const capsule = body.children[0];
    const local = new THREE.Vector3(
      0.5 * (shapes[7 * i] + shapes[7 * i + 3]),
      0.5 * (shapes[7 * i + 1] + shapes[7 * i + 4]),
      0.5 * (shapes[7 * i + 2] + shapes[7 * i + 5]),
    );
    const pose = new THREE.Matrix4().compose(
      new THREE.Vector3(poses[7 * i], poses[7 * i + 1], poses[7 * i + 2]),
      new THREE.Quaternion(poses[7 * i + 3], poses[7 * i + 4], poses[7 * i + 5], poses[7 * i + 6]),
      new THREE.Vector3(1, 1, 1),
    );
    expect(new THREE.Vector3().setFromMatrixPosition(capsule.matrixWorld).distanceTo(local.applyMatrix4(pose))).toBeLessThan(1e-6);
    view.apply({ muscles: true, skin: false, photoreceptorRays: false, gazeLines: true, retinaPanels: false });
    expect(view.skin.root.visible).toBe(false);
  });
});

describe('VisionView', () => {
  it('draws every 20th photoreceptor ray from each pupil, 0.5 m long', () => {
    sim.reset();
    view.apply({ muscles: true, skin: false, photoreceptorRays: true, gazeLines: true, retinaPanels: false });
    view.sync(sim);
    const rays = positionsOf(view.vision.rays);
    const perEye = 3600 / RAY_STRIDE;
    expect(rays).toHaveLength(2 * perEye * 6);
    const leftPupil = sim.pupil('left');
    const rightPupil = sim.pupil('right');
    const start = (i: number) => [rays[6 * i], rays[6 * i + 1], rays[6 * i + 2]];
    const length = (i: number) => Math.hypot(rays[6 * i + 3] - rays[6 * i], rays[6 * i + 4] - rays[6 * i + 1], rays[6 * i + 5] - rays[6 * i + 2]);
    start(0).forEach((v, c) => expect(v).toBeCloseTo(leftPupil[c], 5));
    start(perEye).forEach((v, c) => expect(v).toBeCloseTo(rightPupil[c], 5));
    expect(length(7)).toBeCloseTo(RAY_LENGTH, 5);
  });

  it('ends the gaze line on the ball when the eye looks at it, else 3 m out', () => {
    const pupil: [number, number, number] = [0, 1, 0];
    const ahead: [number, number, number] = [0, 0, 1];
    expect(gazeEnd(pupil, ahead, { pos: [0, 1, 2], vel: [0, 0, 0], radius: 0.1 })[2]).toBeCloseTo(1.9, 12);
    expect(gazeEnd(pupil, ahead, { pos: [0.5, 1, 2], vel: [0, 0, 0], radius: 0.1 })).toEqual([0, 1, GAZE_LENGTH]);
    expect(gazeEnd(pupil, ahead, { pos: [0, 1, -2], vel: [0, 0, 0], radius: 0.1 })).toEqual([0, 1, GAZE_LENGTH]);
    expect(gazeEnd(pupil, ahead, { pos: [0, 1, 2], vel: [0, 0, 0], radius: 0 })).toEqual([0, 1, GAZE_LENGTH]);

    sim.reset();
    sim.setBall([0.032, 1.255, 1.5], [0, 0, 0], 0.03); // straight ahead of the left eye
    view.sync(sim);
    const gaze = positionsOf(view.vision.gaze);
    expect(gaze[5]).toBeCloseTo(1.47, 3); // left line stops on the ball's near side
    expect(gaze[11]).toBeCloseTo(sim.pupil('right')[2] + GAZE_LENGTH, 3); // the right eye's misses it
    expect(view.vision.ball.position.z).toBe(1.5);
    expect(view.vision.ball.scale.x).toBe(0.03);
  });

  it('turns the eye meshes by their angles, the pupil (+Z) along the gaze', () => {
    sim.reset();
    sim.setEyeAngles('left', 0.3, 0.2);
    view.sync(sim);
    const eye = view.body.root.getObjectByName('left_eye')!;
    const forward = new THREE.Vector3(0, 0, 1).applyQuaternion(eye.quaternion);
    const gaze = sim.gaze('left');
    expect(forward.distanceTo(new THREE.Vector3(...gaze))).toBeLessThan(1e-9);
  });
});
