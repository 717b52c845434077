import { describe, expect, it } from 'vitest';
import { keyAction, SHORTCUTS } from './controls';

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
    expect(keyAction('f')).toBe('frameHuman');
    expect(keyAction('F')).toBe('frameHuman');
    expect(keyAction('?')).toBe('toggleHelp');
  });

  it('lists every key it maps in the help overlay', () => {
    const listed = SHORTCUTS.map(([keys]) => keys).join(' ');
    for (const key of ['Space', 'R', 'F', 'M', 'Y', 'P', '?']) expect(listed).toContain(key);
  });

  it('ignores every other key', () => {
    for (const key of ['Enter', 'ArrowLeft', 'a', 'Tab', 'Escape']) expect(keyAction(key)).toBeNull();
  });
});
