import { describe, expect, it } from 'vitest';
import { muscleInfoRows } from './muscle_info_panel';

describe('muscleInfoRows', () => {
  const info = { name: 'left_splenius_capitis', group: 'neck', length: 0.12345, force: 12.345, activation: 0.5, voluntary: 0.25, groupActive: true };

  it('formats length in m, force in N and both activations', () => {
    expect(muscleInfoRows(info)).toEqual([
      ['group', 'neck'],
      ['length', '0.123 m'],
      ['force', '12.3 N'],
      ['activation', '0.500 (voluntary 0.250)'],
    ]);
  });

  it('says when the group is switched off', () => {
    expect(muscleInfoRows({ ...info, groupActive: false })[0]).toEqual(['group', 'neck (switched off)']);
  });
});
