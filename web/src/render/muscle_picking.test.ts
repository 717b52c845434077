import * as THREE from 'three/webgpu';
import { describe, expect, it } from 'vitest';
import { distanceToSegment, nearestPolyline, projectToScreen } from './muscle_picking';

describe('distanceToSegment', () => {
  it('measures to the interior, the ends, and a degenerate segment', () => {
    expect(distanceToSegment(5, 3, 0, 0, 10, 0)).toBe(3);
    expect(distanceToSegment(-4, 3, 0, 0, 10, 0)).toBe(5); // nearest the start
    expect(distanceToSegment(13, 4, 0, 0, 10, 0)).toBe(5); // nearest the end
    expect(distanceToSegment(3, 4, 0, 0, 0, 0)).toBe(5);
  });
});

describe('nearestPolyline', () => {
  // Two polylines: k = 0 along y = 0 (3 points), k = 1 along y = 10 (2 points).
  const screen = [0, 0, 10, 0, 20, 0, 0, 10, 20, 10];
  const offsets = [0, 3, 5];

  it('picks the nearest within the threshold', () => {
    expect(nearestPolyline(screen, offsets, 15, 2)).toEqual({ index: 0, distance: 2 });
    expect(nearestPolyline(screen, offsets, 15, 7)?.index).toBe(1);
  });

  it('returns null beyond the threshold, and honours eligible()', () => {
    expect(nearestPolyline(screen, offsets, 15, 5, 4)).toBeNull();
    expect(nearestPolyline(screen, offsets, 15, 2, 7, (k) => k !== 0)).toBeNull();
    expect(nearestPolyline(screen, offsets, 15, 2, 8, (k) => k !== 0)?.index).toBe(1);
  });

  it('does not join consecutive polylines, and skips points behind the camera', () => {
    // (10, 5) lies half-way between polyline 0's end (20, 0) and polyline 1's start (0, 10).
    expect(nearestPolyline(screen, offsets, 10, 5, 4)).toBeNull();
    const hidden = [...screen];
    hidden[0] = Number.NaN;
    expect(nearestPolyline(hidden, offsets, 5, 0, 1)).toBeNull(); // segment 0–1 skipped
    expect(nearestPolyline(hidden, offsets, 15, 0, 1)?.index).toBe(0);
  });
});

describe('projectToScreen', () => {
  it('maps the look-at point to the canvas centre, +Y up to smaller y, behind to NaN', () => {
    const camera = new THREE.PerspectiveCamera(40, 2, 0.05, 100);
    camera.position.set(0, 1, 5);
    camera.lookAt(0, 1, 0);
    camera.updateMatrixWorld();
    const out = projectToScreen([0, 1, 0, 0, 1.5, 0, 0, 1, 6], camera, 800, 400);
    expect(out[0]).toBeCloseTo(400, 3);
    expect(out[1]).toBeCloseTo(200, 3);
    expect(out[3]).toBeLessThan(200);
    expect(out[4]).toBeNaN();
    expect(out[5]).toBeNaN();
  });
});
