import { describe, expect, it } from 'vitest';
import { vec3 } from './page_api';

describe('vec3', () => {
  it('accepts a finite [x, y, z]', () => {
    expect(vec3('position', [1, 2.5, -3])).toEqual([1, 2.5, -3]);
  });

  it.each([[[1, 2]], [[1, Number.NaN, 3]], ['1,2,3'], [null], [[1, '2', 3]], [new Array(3)]])('rejects %j, naming it', (bad) => {
    expect(() => vec3('target', bad)).toThrow('target must be a finite [x, y, z]');
  });

  it('shows NaN and Infinity as such', () => {
    expect(() => vec3('ball position', [0, Number.NaN, Infinity])).toThrow('got [0, NaN, Infinity]');
  });
});
