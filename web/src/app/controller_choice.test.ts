import { describe, expect, it } from 'vitest';
import { CONTROLLER_CHOICES, checkControllerChoice } from './controller_choice';

describe('checkControllerChoice', () => {
  it('accepts the controllers', () => {
    expect(checkControllerChoice('oracle', 'none')).toBe('oracle');
    expect(checkControllerChoice('none', 'oracle')).toBe('none');
    expect(checkControllerChoice('dnn', 'oracle', null)).toBe('dnn');
    expect(CONTROLLER_CHOICES).toEqual(['dnn', 'oracle', 'none']);
  });

  it("refuses 'dnn' while the networks are unavailable, saying why and naming the controller kept", () => {
    const refuse = () => checkControllerChoice('dnn', 'oracle', 'motor_neck.onnx: HTTP 404 Not Found');
    expect(refuse).toThrow("Controller 'dnn' is not available: motor_neck.onnx: HTTP 404 Not Found");
    expect(refuse).toThrow("keeping 'oracle'");
  });

  it('names an unknown or mistyped value', () => {
    expect(() => checkControllerChoice('Oracle', 'none')).toThrow("Unknown controller 'Oracle'");
    expect(() => checkControllerChoice('external', 'none')).toThrow("'external'"); // the core's name, not the page's
    expect(() => checkControllerChoice(3, 'none')).toThrow('3 (number)');
    expect(() => checkControllerChoice(undefined, 'none')).toThrow('undefined (undefined)');
  });
});
