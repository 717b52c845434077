/**
 * Fuzzed calls of the page API (docs/api.md): every method that takes arguments, with
 * arguments valid about half the time and otherwise odd (NaN, ±∞, strings for numbers,
 * symbols, BigInts, null-prototype objects, wrong lengths, unknown option keys), and the words
 * one of which a refusal's message must contain to name the argument.
 */
import fc from 'fast-check';
import { DISPLAY_KEYS } from '../../web/src/app/display';
import { mostlyIn, mostlyOneOf, mostlyPoint, oddValue } from './fuzz_support';

export interface ApiCall {
  method: string;
  args: unknown[];
}

const GROUPS = ['neck', 'left_arm', 'right_arm', 'left_leg', 'right_leg'];
const LIMBS = ['left_arm', 'right_arm', 'left_leg', 'right_leg'];
const MUSCLES = ['left_biceps_long_head', 'right_soleus', 'left_longus_colli_torso_c7', 'right_sternocleidomastoid_sternal_mastoid'];

/** An argument that is left out (undefined) now and then. */
const optional = (arbitrary: fc.Arbitrary<unknown>) => fc.oneof({ weight: 1, arbitrary: fc.constant(undefined) }, { weight: 3, arbitrary: arbitrary });

/** An options object with `shape`'s keys, some left out, now and then an unknown key, or an odd value. */
function options(shape: Record<string, fc.Arbitrary<unknown>>): fc.Arbitrary<unknown> {
  return fc.oneof(
    { weight: 4, arbitrary: fc.record(shape, { requiredKeys: [] }) },
    { weight: 1, arbitrary: fc.tuple(fc.record(shape, { requiredKeys: [] }), fc.string({ minLength: 1 }), oddValue).map(([o, k, v]) => (k === '__proto__' ? o : { ...o, [k]: v })) },
    { weight: 1, arbitrary: oddValue },
  );
}

/**
 * A step count: small whole numbers or odd values. Never a whole number from 21 to 2^53: up to
 * the sim's limit (10^6) a valid count takes minutes, and beyond it — known issue, reported with
 * the fuzz record (docs/evaluation.md, "The fuzz") — CannonControl.step with auto-fire on
 * splits the count into accepted chunks instead of letting the sim refuse it, and runs it for
 * hours. The fix needs the sim's MAX_STEPS_PER_CALL among its shared constants.
 */
const stepCount = fc.oneof(fc.integer({ min: 1, max: 20 }), oddValue).map((n) => (typeof n === 'number' && Number.isSafeInteger(n) && n > 20 ? 20 : n));

/** [method, arguments] for each fuzzed method. */
const CALLS: Record<string, fc.Arbitrary<unknown[]>> = {
  step: fc.tuple(optional(stepCount)),
  setBall: fc.tuple(mostlyPoint(-3, 3), optional(mostlyPoint(-10, 10)), optional(mostlyIn(0, 0.3))),
  throwBall: fc.tuple(options({ from: mostlyPoint(-3, 3), velocity: mostlyPoint(-10, 10), radius: mostlyIn(0.01, 0.6) })),
  fireCannon: fc.tuple(optional(options({ speed: mostlyIn(0.3, 31), yaw: mostlyIn(-1.7, 1.7), pitch: mostlyIn(-0.6, 1.4) }))),
  aimCannonAt: fc.tuple(mostlyPoint(-2, 2), optional(mostlyIn(0.3, 31))),
  setAutoFire: fc.tuple(fc.oneof(fc.boolean(), oddValue), optional(mostlyIn(0.1, 31))),
  setEyeAngles: fc.tuple(mostlyOneOf(['left', 'right']), mostlyIn(-1.6, 1.6), mostlyIn(-1.6, 1.6)),
  setEyeMotion: fc.tuple(mostlyOneOf(['thesis', 'main_sequence'])),
  setTarget: fc.tuple(mostlyPoint(-1.5, 2.2), optional(options({ limb: mostlyOneOf([...LIMBS, 'none']) }))),
  setController: fc.tuple(mostlyOneOf(['oracle', 'none', 'dnn'])),
  setOracleFollows: fc.tuple(mostlyOneOf(['target', 'ball'])),
  setView: fc.tuple(mostlyPoint(-5, 5), mostlyPoint(-5, 5)),
  setDisplay: fc.tuple(options(Object.fromEntries(DISPLAY_KEYS.map((k) => [k, fc.oneof({ weight: 3, arbitrary: fc.boolean() }, { weight: 1, arbitrary: oddValue })])))),
  setMuscleGroupActive: fc.tuple(mostlyOneOf(GROUPS), fc.oneof({ weight: 3, arbitrary: fc.boolean() }, { weight: 1, arbitrary: oddValue })),
  selectMuscle: fc.tuple(fc.oneof(mostlyOneOf(MUSCLES), fc.constant(null))),
  muscleInfo: fc.tuple(mostlyOneOf(MUSCLES)),
  musclePath: fc.tuple(mostlyOneOf(MUSCLES)),
  endEffector: fc.tuple(mostlyOneOf(LIMBS)),
  pickMuscleAt: fc.tuple(mostlyIn(0, 800), mostlyIn(0, 600)),
  projectToCanvas: fc.tuple(mostlyPoint(-3, 3)),
};

/** The words one of which a refusal of `method` must contain (the argument as the message names it). */
export const ARGUMENT_NAMES: Record<string, readonly string[]> = {
  step: ['step'],
  setBall: ['ball position', 'ball velocity', 'ball radius'],
  throwBall: ['throwBall'],
  fireCannon: ['fireCannon', 'cannon speed', 'cannon yaw', 'cannon pitch'],
  aimCannonAt: ['aim point', 'cannon speed'],
  setAutoFire: ['auto-fire'],
  setEyeAngles: ['eye'],
  setEyeMotion: ['eye motion'],
  setTarget: ['target', 'setTarget', 'look-at point'],
  setController: ['ontroller'],
  setOracleFollows: ['oracle can follow'],
  setView: ['position', 'target'],
  setDisplay: ['display'],
  setMuscleGroupActive: ['group', 'active'],
  selectMuscle: ['muscle', 'selectMuscle'],
  muscleInfo: ['muscle'],
  musclePath: ['muscle'],
  endEffector: ['limb'],
  pickMuscleAt: ['pickAt'],
  projectToCanvas: ['point'],
};

const isNumber = (v: unknown) => typeof v === 'number';
const isPoint = (v: unknown) => Array.isArray(v) && v.length === 3 && v.every(isNumber);
/** An options object of `keys`; an option that is null counts as left out (the API reads them with `??`). */
const isOptions = (v: unknown, keys: Record<string, (x: unknown) => boolean>) =>
  typeof v === 'object' && v !== null && !Array.isArray(v) && Object.entries(v).every(([k, x]) => k in keys && (x === undefined || x === null || keys[k](x)));
const isString = (v: unknown) => typeof v === 'string';
const isBoolean = (v: unknown) => typeof v === 'boolean';
const optionalOf = (check: (v: unknown) => boolean) => (v: unknown) => v === undefined || check(v);

/**
 * Whether a method's arguments have the documented types (docs/api.md), values aside: an
 * accepted call must have had them — the API must not coerce '0.1' or null to a number.
 */
export const WELL_TYPED: Record<string, (args: unknown[]) => boolean> = {
  step: ([n]) => optionalOf(isNumber)(n),
  setBall: ([p, v, r]) => isPoint(p) && optionalOf(isPoint)(v) && optionalOf(isNumber)(r),
  throwBall: ([o]) => isOptions(o, { from: isPoint, velocity: isPoint, radius: isNumber }),
  fireCannon: ([o]) => o === undefined || isOptions(o, { speed: isNumber, yaw: isNumber, pitch: isNumber }),
  aimCannonAt: ([p, s]) => isPoint(p) && optionalOf(isNumber)(s),
  setAutoFire: ([e, i]) => isBoolean(e) && optionalOf(isNumber)(i),
  setEyeAngles: ([e, t, p]) => isString(e) && isNumber(t) && isNumber(p),
  setEyeMotion: ([m]) => isString(m),
  // setTarget reads only options.limb.
  setTarget: ([p, o]) => isPoint(p) && (o === undefined || (typeof o === 'object' && o !== null && optionalOf(isString)((o as { limb?: unknown }).limb))),
  setController: ([n]) => isString(n),
  setOracleFollows: ([f]) => isString(f),
  setView: ([p, t]) => isPoint(p) && isPoint(t),
  setDisplay: ([d]) => typeof d === 'object' && d !== null && !Array.isArray(d) && Object.values(d).every(isBoolean),
  setMuscleGroupActive: ([g, a]) => isString(g) && isBoolean(a),
  selectMuscle: ([n]) => n === null || isString(n),
  muscleInfo: ([n]) => isString(n),
  musclePath: ([n]) => isString(n),
  endEffector: ([l]) => isString(l),
  pickMuscleAt: ([x, y]) => isNumber(x) && isNumber(y),
  projectToCanvas: ([p]) => isPoint(p),
};

/** Any one fuzzed call. */
export const apiCall: fc.Arbitrary<ApiCall> = fc.oneof(...Object.entries(CALLS).map(([method, args]) => args.map((a) => ({ method, args: trimUndefined(a) }))));

/** Arguments without trailing undefineds (a call leaves them out). */
function trimUndefined(args: unknown[]): unknown[] {
  const out = [...args];
  while (out.length > 0 && out[out.length - 1] === undefined) out.pop();
  return out;
}
