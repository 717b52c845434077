import { describe, expect, it } from 'vitest';
import { DEFAULT_DISPLAY, DISPLAY_KEYS, checkDisplay } from './display';

describe('checkDisplay', () => {
  it('accepts known boolean settings', () => {
    expect(checkDisplay({ muscles: false, retinaPanels: true })).toEqual({ muscles: false, retinaPanels: true });
    expect(checkDisplay({ skin: true })).toEqual({ skin: true });
    expect(DEFAULT_DISPLAY.skin).toBe(false);
    expect(Object.keys(DEFAULT_DISPLAY).sort()).toEqual([...DISPLAY_KEYS].sort());
  });

  it('names an unknown key or a non-boolean value', () => {
    expect(() => checkDisplay({ fur: true })).toThrow('"fur"');
    expect(() => checkDisplay({ muscles: 'yes' })).toThrow('muscles must be true or false, got "yes"');
    expect(() => checkDisplay(null)).toThrow('got null');
    expect(() => checkDisplay([true])).toThrow('[true]');
  });
});
