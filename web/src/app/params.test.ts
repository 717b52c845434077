import { describe, expect, it } from 'vitest';
import { parseParams } from './params';

const scenes = ['default', 'cannon'];

describe('parseParams', () => {
  it('reads the eye motion, and names a bad one, keeping the thesis eye', () => {
    expect(parseParams('?eye=main_sequence', scenes)).toMatchObject({ params: { eye: 'main_sequence' }, problems: [] });
    const { params, problems } = parseParams('?eye=fast', scenes);
    expect(params.eye).toBe('thesis');
    expect(problems[0]).toContain('eye "fast"');
  });

  it('reads skin as a switch: 1 / true / on shows it, 0 / false / off or nothing hides it, anything else is named', () => {
    for (const raw of ['1', 'true', 'ON']) expect(parseParams(`?skin=${raw}`, scenes).params.skin).toBe(true);
    for (const raw of ['0', 'false', 'off']) expect(parseParams(`?skin=${raw}`, scenes)).toMatchObject({ params: { skin: false }, problems: [] });
    const { params, problems } = parseParams('?skin=yes', scenes);
    expect(params.skin).toBe(false);
    expect(problems[0]).toContain('skin "yes"');
  });

  it('gives the defaults for an empty query', () => {
    expect(parseParams('', scenes)).toEqual({
      params: { renderer: 'auto', scene: 'default', speed: 1, controller: null, panels: null, skin: false, eye: 'thesis' },
      problems: [],
    });
  });

  it('accepts every valid renderer, with or without "?" and in any case', () => {
    expect(parseParams('?renderer=webgpu', scenes).params.renderer).toBe('webgpu');
    expect(parseParams('renderer=webgl2', scenes).params.renderer).toBe('webgl2');
    expect(parseParams('?renderer=WebGL2', scenes).params.renderer).toBe('webgl2');
    expect(parseParams('?renderer=auto', scenes).problems).toEqual([]);
  });

  it('selects a registered scene', () => {
    expect(parseParams('?scene=cannon', scenes).params.scene).toBe('cannon');
  });

  it('falls back and names the bad renderer value', () => {
    const { params, problems } = parseParams('?renderer=nope', scenes);
    expect(params.renderer).toBe('auto');
    expect(problems).toHaveLength(1);
    expect(problems[0]).toContain('"nope"');
    expect(problems[0]).toContain('webgpu');
  });

  it('falls back and names the bad scene value, keeping other params', () => {
    const { params, problems } = parseParams('?scene=moon&renderer=webgl2', scenes);
    expect(params).toEqual({ renderer: 'webgl2', scene: 'default', speed: 1, controller: null, panels: null, skin: false, eye: 'thesis' });
    expect(problems[0]).toContain('"moon"');
  });

  it('reports an empty value rather than ignoring it', () => {
    const { problems } = parseParams('?renderer=', scenes);
    expect(problems[0]).toContain('""');
  });

  it('reports every bad parameter', () => {
    expect(parseParams('?renderer=x&scene=y', scenes).problems).toHaveLength(2);
  });

  it('accepts a speed within [0.1, 2]', () => {
    expect(parseParams('?speed=0.5', scenes)).toMatchObject({ params: { speed: 0.5 }, problems: [] });
    expect(parseParams('?speed=0.1', scenes).params.speed).toBe(0.1);
    expect(parseParams('?speed=2', scenes).params.speed).toBe(2);
  });

  it.each(['abc', '9', '0.05', '', 'NaN', 'Infinity', '-1'])('falls back to 1× and names the bad speed %j', (raw) => {
    const { params, problems } = parseParams(`?speed=${raw}`, scenes);
    expect(params.speed).toBe(1);
    expect(problems).toHaveLength(1);
    expect(problems[0]).toContain(JSON.stringify(raw));
    expect(problems[0]).toContain('0.1');
  });

  it('takes the controller to start with, or names a bad one and keeps the scene\'s own', () => {
    expect(parseParams('?controller=oracle', scenes).params.controller).toBe('oracle');
    expect(parseParams('?controller=DNN', scenes).params.controller).toBe('dnn');
    const { params, problems } = parseParams('?controller=brain', scenes);
    expect(params.controller).toBeNull();
    expect(problems).toEqual(['Unknown controller "brain" in the URL (expected one of: dnn, oracle, none); using the default.']);
  });

  it('takes the panels as a list or none, and names a bad list', () => {
    expect(parseParams('?panels=retina,plots', scenes).params.panels).toEqual({ retina: true, plots: true });
    expect(parseParams('?panels=map', scenes).params.panels).toEqual({ retina: true, plots: false });
    expect(parseParams('?panels=plots', scenes).params.panels).toEqual({ retina: false, plots: true });
    expect(parseParams('?panels=none', scenes).params.panels).toEqual({ retina: false, plots: false });
    for (const raw of ['retina,cortex', '', 'none,plots']) {
      const { params, problems } = parseParams(`?panels=${raw}`, scenes);
      expect(params.panels, raw).toBeNull();
      expect(problems[0]).toContain(`Bad panels ${JSON.stringify(raw)} in the URL`);
    }
  });

  it('names where the values came from', () => {
    const { problems } = parseParams(new URLSearchParams({ scene: 'moon' }), scenes, 'the <homunculus-sim> attributes');
    expect(problems[0]).toBe('Unknown scene "moon" in the <homunculus-sim> attributes (expected one of: default, cannon); using "default".');
  });

  it('ignores unrelated parameters of an embedding page', () => {
    expect(parseParams('?utm_source=course', scenes).problems).toEqual([]);
  });
});
