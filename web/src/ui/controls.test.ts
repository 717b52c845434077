import { describe, expect, it } from 'vitest';
import { keyAction } from './controls';

describe('keyAction', () => {
  it('maps the documented shortcuts', () => {
    expect(keyAction(' ')).toBe('togglePause');
    expect(keyAction('.')).toBe('stepOnce');
    expect(keyAction('ArrowRight')).toBe('stepOnce');
    expect(keyAction('r')).toBe('reset');
    expect(keyAction('m')).toBe('toggleMuscles');
    expect(keyAction('M')).toBe('toggleMuscles');
    expect(keyAction('y')).toBe('toggleRays');
    expect(keyAction('p')).toBe('togglePlots');
  });

  it('ignores every other key', () => {
    for (const key of ['Enter', 'ArrowLeft', 'a', 'Tab', 'Escape']) expect(keyAction(key)).toBeNull();
  });
});
