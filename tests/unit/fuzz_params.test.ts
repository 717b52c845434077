//! The URL parameter parser (web/src/app/params.ts) under arbitrary query strings: it never
//! throws, every parameter it returns is one the page can use, and each bad value is one
//! problem message naming the parameter and the value as given (the page then uses the
//! default); a good value, in any case and with spaces around it, is taken as it is.
import fc from 'fast-check';
import { describe, it } from 'vitest';
import { TIME_SCALE_LIMITS } from '../../web/src/app/loop';
import { PANEL_NAMES, RENDERER_PREFERENCES, START_CONTROLLERS, SWITCH_OFF, SWITCH_ON, parseParams } from '../../web/src/app/params';
import { checkProperty } from './fuzz_support';

const SCENES = ['default', 'cannon', 'reach'];

/** The values each parameter accepts (speed: a few in range). */
const VALID: Record<string, readonly string[]> = {
  renderer: RENDERER_PREFERENCES,
  scene: SCENES,
  speed: ['0.1', '1', '2', '0.75', '1e0', ' 1.5 '],
  controller: START_CONTROLLERS,
  panels: ['none', ...PANEL_NAMES, 'retina,plots', 'map, plots', 'plots,retina,'],
  skin: [...SWITCH_ON, ...SWITCH_OFF],
};
const KEYS = Object.keys(VALID);

/** Any UTF-16 string, lone surrogates and control characters included. */
const anyText = fc.oneof(fc.string(), fc.string({ unit: 'binary' }), fc.string({ unit: fc.integer({ min: 0, max: 0xffff }).map((c) => String.fromCharCode(c)) }));

/** A value for `key`: valid (in any case, padded), a near miss, a number, or any text. */
const valueFor = (key: string): fc.Arbitrary<string> => {
  const valid = fc.constantFrom(...VALID[key]);
  return fc.oneof(
    { weight: 3, arbitrary: valid },
    { weight: 1, arbitrary: valid.map((v) => ` ${v.toUpperCase()}\t`) },
    { weight: 1, arbitrary: valid.map((v) => v.slice(1)) },
    { weight: 1, arbitrary: fc.tuple(valid, anyText).map(([v, t]) => v + t) },
    { weight: 1, arbitrary: fc.double().map(String) },
    { weight: 2, arbitrary: anyText },
  );
};

/** Query parameters as [key, value] pairs: known keys with any values, and unknown keys. */
const pairs = fc.array(
  fc.oneof(
    { weight: 4, arbitrary: fc.constantFrom(...KEYS).chain((key) => fc.tuple(fc.constant(key), valueFor(key))) },
    { weight: 1, arbitrary: fc.tuple(anyText, anyText) },
  ),
  { maxLength: 8 },
);

/** Whether `raw` is a value the parser must accept for `key`. */
function accepts(key: string, raw: string): boolean {
  const wanted = raw.trim().toLowerCase();
  switch (key) {
    case 'speed': {
      const x = raw.trim() === '' ? Number.NaN : Number(raw);
      return x >= TIME_SCALE_LIMITS[0] && x <= TIME_SCALE_LIMITS[1];
    }
    case 'panels': {
      const names = raw.split(',').map((n) => n.trim().toLowerCase()).filter((n) => n !== '');
      if (names.length === 1 && names[0] === 'none') return true;
      return names.length > 0 && names.every((n) => (PANEL_NAMES as readonly string[]).includes(n));
    }
    default:
      return VALID[key].some((v) => v.toLowerCase() === wanted);
  }
}

describe('parseParams under fuzzed queries', () => {
  it('never throws and returns only usable parameters', () => {
    checkProperty(
      'params: usable parameters from any query',
      fc.property(fc.oneof(anyText, pairs.map((p) => new URLSearchParams(p).toString())), (search) => {
        const { params, problems } = parseParams(search, SCENES);
        if (!(RENDERER_PREFERENCES as readonly string[]).includes(params.renderer)) throw new Error(`renderer ${params.renderer}`);
        if (!SCENES.includes(params.scene)) throw new Error(`scene ${params.scene}`);
        if (!(Number.isFinite(params.speed) && params.speed >= TIME_SCALE_LIMITS[0] && params.speed <= TIME_SCALE_LIMITS[1])) throw new Error(`speed ${params.speed}`);
        if (params.controller !== null && !(START_CONTROLLERS as readonly string[]).includes(params.controller)) throw new Error(`controller ${params.controller}`);
        if (params.panels !== null && !(typeof params.panels.retina === 'boolean' && typeof params.panels.plots === 'boolean')) throw new Error('panels');
        if (typeof params.skin !== 'boolean') throw new Error('skin');
        if (!problems.every((p) => typeof p === 'string' && p.length > 0)) throw new Error('an empty problem');
      }),
      300,
    );
  });

  it('names each bad value once, with its parameter, and takes each good one', () => {
    checkProperty(
      'params: one problem per bad value, naming it',
      fc.property(pairs, (list) => {
        const query = new URLSearchParams(list);
        const { params, problems } = parseParams(query, SCENES);
        const bad: string[] = [];
        for (const key of KEYS) {
          const raw = query.get(key);
          if (raw === null) continue;
          if (!accepts(key, raw)) {
            bad.push(key);
            const named = problems.filter((p) => p.includes(`${key} ${JSON.stringify(raw)}`));
            if (named.length !== 1) throw new Error(`bad ${key}=${JSON.stringify(raw)}: ${named.length} problems name it (${JSON.stringify(problems)})`);
          } else if (key !== 'panels' && key !== 'skin' && key !== 'speed') {
            const got = (params as unknown as Record<string, unknown>)[key];
            if (typeof got !== 'string' || got.toLowerCase() !== raw.trim().toLowerCase()) throw new Error(`good ${key}=${JSON.stringify(raw)} became ${String(got)}`);
          } else if (key === 'speed' && params.speed !== Number(raw)) {
            throw new Error(`good speed ${JSON.stringify(raw)} became ${params.speed}`);
          }
        }
        if (problems.length !== bad.length) throw new Error(`${problems.length} problems for ${bad.length} bad values: ${JSON.stringify(problems)}`);
      }),
      300,
    );
  });
});
