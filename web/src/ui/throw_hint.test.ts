import { describe, expect, it } from 'vitest';
import { throwHintText } from './throw_hint';

describe('throwHintText', () => {
  it('names the gesture that throws in the scene, for a mouse and for touch', () => {
    expect(throwHintText(true, false)).toMatch(/^Drag from anywhere toward the human/);
    expect(throwHintText(true, false)).toContain('Right-drag turns the view');
    expect(throwHintText(true, true)).toMatch(/^Drag with one finger/);
    expect(throwHintText(true, true)).toContain('Two fingers');
    expect(throwHintText(false, false)).toMatch(/^Shift-drag/);
    for (const text of [throwHintText(true, false), throwHintText(false, true)]) expect(text).toContain('faster you move at release');
  });
});
