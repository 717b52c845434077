import { describe, expect, it } from 'vitest';
import { CONTROLLER_CHOICES, checkControllerChoice } from './controller_choice';

describe('checkControllerChoice', () => {
  it('accepts the available controllers', () => {
    expect(checkControllerChoice('oracle', 'none')).toBe('oracle');
    expect(checkControllerChoice('none', 'oracle')).toBe('none');
    expect(CONTROLLER_CHOICES).toEqual(['oracle', 'none', 'dnn']);
  });

  it("refuses 'dnn' for now, saying so and naming the controller kept", () => {
    expect(() => checkControllerChoice('dnn', 'oracle')).toThrow("Controller 'dnn' is not available yet");
    expect(() => checkControllerChoice('dnn', 'oracle')).toThrow("keeping 'oracle'");
  });

  it('names an unknown or mistyped value', () => {
    expect(() => checkControllerChoice('Oracle', 'none')).toThrow("Unknown controller 'Oracle'");
    expect(() => checkControllerChoice('external', 'none')).toThrow("'external'"); // the core's name, not the page's
    expect(() => checkControllerChoice(3, 'none')).toThrow('3 (number)');
    expect(() => checkControllerChoice(undefined, 'none')).toThrow('undefined (undefined)');
  });
});
