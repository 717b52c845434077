import * as THREE from 'three/webgpu';
import { describe, expect, it } from 'vitest';
import { PlaneDrag, cameraFacingPlane, grabsSphere, intersectPlane, pointerRay } from './drag_plane';

const close = (a: readonly number[] | null, b: readonly number[], digits = 9) => {
  expect(a).not.toBeNull();
  a!.forEach((v, i) => expect(v).toBeCloseTo(b[i], digits));
};

describe('cameraFacingPlane and intersectPlane', () => {
  it('builds the plane through the point with the normalised viewing direction', () => {
    const plane = cameraFacingPlane([0, 0, -2], [1, 2, 3]);
    expect(plane.normal).toEqual([0, 0, -1]);
    expect(plane.offset).toBe(-3);
    expect(() => cameraFacingPlane([0, 0, 0], [1, 2, 3])).toThrow('[0, 0, 0]');
  });

  it('meets a ray in front, not behind or parallel', () => {
    const plane = cameraFacingPlane([0, 0, -1], [0, 0, 1]); // z = 1, seen from +z
    close(intersectPlane({ origin: [0.5, 0.2, 5], direction: [0, 0, -1] }, plane), [0.5, 0.2, 1]);
    const slanted: [number, number, number] = [0.6, 0, -0.8];
    close(intersectPlane({ origin: [0, 0, 5], direction: slanted }, plane), [3, 0, 1]);
    expect(intersectPlane({ origin: [0, 0, 5], direction: [0, 0, 1] }, plane)).toBeNull(); // behind
    expect(intersectPlane({ origin: [0, 0, 5], direction: [1, 0, 0] }, plane)).toBeNull(); // parallel
  });
});

describe('pointerRay', () => {
  const camera = new THREE.PerspectiveCamera(40, 800 / 500, 0.05, 100);
  camera.position.set(0.9, 1.35, 1.9);
  camera.lookAt(-0.05, 0.95, 0.25);

  it('goes through the point drawn at that pixel', () => {
    const point = new THREE.Vector3(-0.2, 0.95, 0.35);
    camera.updateMatrixWorld();
    const ndc = point.clone().project(camera);
    const [x, y] = [((ndc.x + 1) / 2) * 800, ((1 - ndc.y) / 2) * 500];
    const ray = pointerRay(camera, x, y, 800, 500);
    close(ray.origin, camera.position.toArray(), 6);
    const along = point.clone().sub(camera.position).normalize();
    close(ray.direction, along.toArray(), 6);
  });
});

describe('PlaneDrag', () => {
  const camera = new THREE.PerspectiveCamera(40, 800 / 500, 0.05, 100);
  camera.position.set(0, 1, 3);
  camera.lookAt(0, 1, 0);
  camera.updateMatrixWorld();
  const forward = camera.getWorldDirection(new THREE.Vector3()).toArray();

  it('keeps the depth and the grab offset: the point moves with the pointer, no jump', () => {
    const start: [number, number, number] = [0.1, 1.05, 0.5];
    const plane = cameraFacingPlane(forward, start);
    const grabRay = pointerRay(camera, 410, 240, 800, 500); // a few px off the centre of the point
    const drag = new PlaneDrag(plane, start, grabRay);
    close(drag.moveTo(grabRay), start); // not moved yet: no jump to the pointer
    const moved = drag.moveTo(pointerRay(camera, 510, 190, 800, 500))!;
    expect(moved[2]).toBeCloseTo(start[2], 9); // same depth (the plane faces the camera)
    expect(moved[0]).toBeGreaterThan(start[0]); // right on screen = +x here
    expect(moved[1]).toBeGreaterThan(start[1]); // up on screen = +y
    // 100 px at 2.5 m depth with a 40° vertical field of view over 500 px: ≈ 0.36 m.
    const metresPerPx = (2 * 2.5 * Math.tan((20 * Math.PI) / 180)) / 500;
    expect(moved[0] - start[0]).toBeCloseTo(100 * metresPerPx, 2);
    expect(moved[1] - start[1]).toBeCloseTo(50 * metresPerPx, 2);
  });
});

describe('grabsSphere', () => {
  it('grabs within the drawn radius, or a minimum for small spheres; never behind the camera', () => {
    expect(grabsSphere(100, 100, [110, 100], 20)).toBe(true);
    expect(grabsSphere(100, 100, [125, 100], 20)).toBe(false);
    expect(grabsSphere(100, 100, [110, 100], 2)).toBe(true); // the 12 px minimum
    expect(grabsSphere(100, 100, [113, 100], 2)).toBe(false);
    expect(grabsSphere(100, 100, null, 50)).toBe(false);
  });
});
