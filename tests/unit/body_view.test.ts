//! The body's meshes, built in Node from the real wasm's shapes: every shaped body gets
//! bone geometry sized by its capsule (the anthropometry), bodies without a shape get
//! none, the fixed capsules become trunk, shoulder girdle and pelvis, and sync() puts the
//! bodies at body_poses() and the two eyes at eyes().
import { readFileSync } from 'node:fs';
import * as THREE from 'three/webgpu';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { classifyFixed } from '../../web/src/render/axial_geometry';
import { boneKindOf } from '../../web/src/render/bone_geometry';
import { BodyView } from '../../web/src/render/body_view';
import { EYE_STRIDE, POSE_STRIDE, SHAPE_STRIDE, Simulation } from '../../web/src/sim/simulation';

const bytes = readFileSync(new URL('../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url));
let sim: Simulation;
let view: BodyView;

beforeAll(async () => {
  sim = await Simulation.load(bytes);
  view = new BodyView(sim);
});
afterAll(() => {
  view.dispose();
  sim.free();
});

/** Bounding box of every mesh under `object`, in its own frame (m). */
function localBox(object: THREE.Object3D): THREE.Box3 {
  const box = new THREE.Box3();
  for (const child of object.children) {
    if (!(child instanceof THREE.Mesh)) continue;
    child.geometry.computeBoundingBox();
    box.union(child.geometry.boundingBox!);
  }
  return box;
}

const vec = (values: Float64Array, offset: number) =>
  new THREE.Vector3(values[offset], values[offset + 1], values[offset + 2]);

describe('BodyView', () => {
  it('gives every shaped body a bone model sized by its capsule, and shapeless links none', () => {
    const names = sim.bodyNames();
    const shapes = sim.bodyShapes();
    let modelled = 0;
    names.forEach((name, i) => {
      const group = view.root.getObjectByName(name)!;
      expect(group, name).toBeDefined();
      const radius = shapes[i * SHAPE_STRIDE + 6];
      if (!(radius > 0)) {
        expect(group.children, `${name} has no shape`).toHaveLength(0);
        return;
      }
      const a = vec(shapes, i * SHAPE_STRIDE);
      const b = vec(shapes, i * SHAPE_STRIDE + 3);
      const box = localBox(group);
      expect(box.isEmpty(), name).toBe(false);
      // Inside the capsule's box, grown by a fraction of the radius (processes, condyles)…
      const { kind } = boneKindOf(name);
      const grow = kind === 'vertebra' ? 3.5 * radius : 0.6 * radius;
      const capsuleBox = new THREE.Box3().setFromPoints([a, b]).expandByScalar(radius + grow);
      expect(capsuleBox.containsBox(box), `${name} stays near its capsule`).toBe(true);
      // …and spanning most of it along the bone: the proportions are the simulator's.
      const axis = b.clone().sub(a);
      const span = new THREE.Vector3();
      box.getSize(span);
      if (axis.length() > 4 * radius) {
        expect(Math.abs(span.dot(axis.normalize())), name).toBeGreaterThan(0.8 * a.distanceTo(b));
      }
      modelled++;
    });
    expect(modelled).toBe(7 + 1 + 6 + 6); // C7…C1, skull, two arms, two legs
  });

  it('picks bones by name, mirrored left to right', () => {
    expect(boneKindOf('left_upper_arm')).toEqual({ kind: 'humerus', side: 1 });
    expect(boneKindOf('right_shank')).toEqual({ kind: 'tibia', side: -1 });
    expect(boneKindOf('c4').kind).toBe('vertebra');
    expect(boneKindOf('skull').kind).toBe('skull');
    expect(boneKindOf('tail').kind).toBe('capsule');
    const left = localBox(view.root.getObjectByName('left_thigh')!);
    const right = localBox(view.root.getObjectByName('right_thigh')!);
    expect(left.max.x).toBeCloseTo(-right.min.x, 6);
    expect(left.min.x).toBeCloseTo(-right.max.x, 6);
  });

  it('recognises trunk, shoulder girdle and pelvis among the fixed capsules', () => {
    const fixed = sim.fixedShapes();
    const capsules = [];
    for (let o = 0; o < fixed.length; o += SHAPE_STRIDE) {
      capsules.push({ a: vec(fixed, o), b: vec(fixed, o + 3), radius: fixed[o + 6] });
    }
    const axial = classifyFixed(capsules);
    expect(axial.trunk && axial.shoulders && axial.pelvis).toBeTruthy();
    expect(axial.other).toEqual([]);
    expect(axial.shoulders!.a.y).toBeGreaterThan(axial.pelvis!.a.y);
    const skeleton = view.root.getObjectByName('axial_skeleton')!;
    expect(skeleton.children.length).toBeGreaterThanOrEqual(3);
  });

  it('sync places bodies at body_poses() and the eyes at eyes(), turned with the skull', () => {
    sim.reset();
    sim.step(700);
    view.sync(sim);
    const poses = sim.bodyPoses();
    const names = sim.bodyNames();
    for (const name of ['left_hand', 'skull', 'right_foot']) {
      const i = names.indexOf(name);
      const group = view.root.getObjectByName(name)!;
      expect(group.position.distanceTo(vec(poses, i * POSE_STRIDE))).toBeLessThan(1e-9);
      expect(group.quaternion.w).toBeCloseTo(poses[i * POSE_STRIDE + 6], 9);
    }
    const eyes = sim.eyes();
    const skull = view.root.getObjectByName('skull')!;
    ['left_eye', 'right_eye'].forEach((name, k) => {
      const eye = view.root.getObjectByName(name)!;
      expect(eye.position.distanceTo(vec(eyes, k * EYE_STRIDE))).toBeLessThan(1e-9);
      expect(eye.quaternion.angleTo(skull.quaternion)).toBeLessThan(1e-6); // acos round-off
    });
  });
});
