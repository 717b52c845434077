import * as THREE from 'three/webgpu';
import { describe, expect, it } from 'vitest';
import { createRoom, createStool, parseSupports } from './environment';

describe('parseSupports', () => {
  it('splits the floor (infinite radius) from the seats', () => {
    const supports = parseSupports([0, 0, 0, Infinity, 0.43, 0, 0.15, 0.22]);
    expect(supports.floorHeight).toBe(0);
    expect(supports.seats).toEqual([{ height: 0.43, x: 0, z: 0.15, radius: 0.22 }]);
  });

  it('rejects a ragged array or a bad value, naming it', () => {
    expect(() => parseSupports([0, 0, 0])).toThrow('3 floats');
    expect(() => parseSupports([0.4, Number.NaN, 0, 0.2])).toThrow('NaN');
    expect(() => parseSupports([0.4, 0, 0, -1])).toThrow('radius -1');
  });
});

describe('createStool', () => {
  it('puts the seat top at the seat height, centred on the seat, as wide as the seat', () => {
    const seat = { height: 0.43, x: 0.02, z: 0.15, radius: 0.22 };
    const stool = createStool(seat);
    stool.updateMatrixWorld(true);
    const box = new THREE.Box3().setFromObject(stool);
    expect(box.max.y).toBeCloseTo(0.43, 6);
    expect(box.min.y).toBeCloseTo(0, 2); // legs reach the floor
    expect((box.min.x + box.max.x) / 2).toBeCloseTo(0.02, 3);
    expect((box.min.z + box.max.z) / 2).toBeCloseTo(0.15, 3);
    expect(box.max.x - box.min.x).toBeCloseTo(0.44, 3);
  });

  it('createRoom builds a floor and one stool per seat', () => {
    const room = createRoom(parseSupports([0, 0, 0, Infinity, 0.43, 0, 0.15, 0.22]));
    expect(room.children.map((child) => child.name)).toEqual(['floor', 'stool']);
  });
});
