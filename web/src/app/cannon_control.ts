/**
 * The ball cannon of thesis 5.3.2 on the page: one typed params object (the GUI's Cannon
 * folder binds it; angles in degrees there, the UI's unit), the page API's checks of
 * fireCannon / throwBall options, "aim at the human" (a random point on one of the body's
 * capsules, from a seeded generator so a reset replays the same shots) and auto-fire.
 *
 * Auto-fire is a Steppable in front of the scene player: with it on, a shot leaves every
 * `interval` s of SIMULATED time — step(n) is split at the shot's step exactly, so the shots
 * fall on the same steps whatever the frame rate or the size of step(n); never setInterval.
 * After a reset the first shot comes `interval` s after t = 0.
 *
 * Units: SI (m, m/s, s), radians in code; world frame +Y up, the human faces +Z, the cannon
 * stands 3.5 m in front of it (yaw = pitch = 0 fires level straight at the human).
 */
import type { Steppable } from './loop';
import { seededRandom } from '../math/random';
import type { Vec3 } from '../math/vec3';
import { simConstants, type CannonPose, type Simulation } from '../sim/simulation';
import { jsonOrString, safeString } from '../sim/show_value';


/** What the cannon control needs of the simulation (the Simulation; a fake in tests). */
export type CannonSim = Pick<
  Simulation,
  'dt' | 'time' | 'fireCannon' | 'aimCannonAt' | 'cannonPose' | 'setBall' | 'ball' | 'bodyPoses' | 'bodyShapes' | 'fixedShapes'
>;

/** The GUI's params object (lil-gui reads and writes these fields). */
export interface CannonParams {
  /** Barrel yaw, DEGREES (+ toward the human's left), for the next shot. */
  yawDeg: number;
  /** Barrel pitch, DEGREES (+ up), for the next shot. */
  pitchDeg: number;
  /** Muzzle speed, m/s. */
  speed: number;
  /** Fire every `interval` s of simulated time. */
  autoFire: boolean;
  /** Simulated seconds between auto-fired shots. */
  interval: number;
  /** Each auto-fired shot first aims at a random point of the body (else: the yaw and pitch above). */
  autoAim: boolean;
  /** Left-drags on the canvas throw a ball (ui/throw_drag.ts); Shift-drag throws either way. */
  throwMode: boolean;
}

/** Shot limits: the Rust cannon's speed, yaw and pitch limits (MAX_CANNON_SPEED, MAX_YAW, PITCH_RANGE), and the page's own. */
export interface CannonLimits {
  /** Muzzle speed (m/s): from a speed that still leaves the muzzle to the sim's maximum. */
  speed: readonly [number, number];
  yaw: readonly [number, number];
  pitch: readonly [number, number];
  /** Auto-fire interval (s of simulated time). */
  interval: readonly [number, number];
}

/** The shot limits (CannonLimits), read from the sim's constants once it is loaded. */
export function cannonLimits(): CannonLimits {
  const { MAX_CANNON_SPEED, MAX_YAW, PITCH_RANGE } = simConstants();
  return { speed: [0.5, MAX_CANNON_SPEED], yaw: [-MAX_YAW, MAX_YAW], pitch: PITCH_RANGE, interval: [0.2, 30] };
}
/** Default muzzle speed, m/s: from 3.5 m away the ball arrives in about half a second. */
export const DEFAULT_CANNON_SPEED = 8;
/** Default auto-fire interval, s: time to watch, punch and settle between shots. */
export const DEFAULT_INTERVAL = 2.5;
/** Largest accepted ball radius, m. */
export const MAX_BALL_RADIUS = 0.5;

const RAD = Math.PI / 180;

/** The options of the page API's fireCannon, each optional. */
export interface FireOptions {
  speed?: number;
  yaw?: number;
  pitch?: number;
}
/** The options of the page API's throwBall. */
export interface ThrowOptions {
  from: Vec3;
  velocity: Vec3;
  radius?: number;
}

/** A value in a message: strings quoted, arrays item by item (NaN stays NaN), objects as JSON. */
function shown(value: unknown): string {
  if (typeof value === 'string') return JSON.stringify(value);
  if (Array.isArray(value)) return `[${value.map(shown).join(', ')}]`;
  if (typeof value === 'object' && value !== null) return jsonOrString(value);
  return safeString(value);
}

function checkObject(what: string, options: unknown, keys: readonly string[]): Record<string, unknown> {
  if (options === undefined) return {};
  if (typeof options !== 'object' || options === null || Array.isArray(options)) {
    throw new TypeError(`${what}: options must be an object like {${keys.join(', ')}}, got ${shown(options)}`);
  }
  for (const key of Object.keys(options)) {
    if (!keys.includes(key)) throw new TypeError(`${what}: unknown option ${JSON.stringify(key)} (expected ${keys.join(', ')})`);
  }
  return options as Record<string, unknown>;
}

function checkNumber(name: string, value: unknown, [min, max]: readonly [number, number], unit: string): number {
  if (typeof value !== 'number' || !Number.isFinite(value) || value < min || value > max) {
    throw new RangeError(`${name} must be a finite number of ${unit} in [${min}, ${max}], got ${shown(value)}`);
  }
  return value;
}

/** A finite [x, y, z] or a TypeError naming the bad value. */
export function checkVec3(name: string, value: unknown, unit = 'metres'): Vec3 {
  // Each index is read: every() would skip the holes of a sparse array ([, , ,]).
  if (!Array.isArray(value) || value.length !== 3 || ![0, 1, 2].every((i) => typeof value[i] === 'number' && Number.isFinite(value[i]))) {
    throw new TypeError(`${name} must be a finite [x, y, z] in ${unit}, got ${shown(value)}`);
  }
  return [value[0], value[1], value[2]];
}

/**
 * fireCannon's options, completed from `current` (the cannon's aim and the GUI's speed) and
 * checked: speed m/s, yaw and pitch rad, within cannonLimits(). Throws naming the bad value.
 */
export function checkFireOptions(options: unknown, current: { speed: number; yaw: number; pitch: number }): Required<FireOptions> {
  const o = checkObject('fireCannon', options, ['speed', 'yaw', 'pitch']);
  const limits = cannonLimits();
  return {
    speed: checkNumber('cannon speed', o.speed ?? current.speed, limits.speed, 'm/s'),
    yaw: checkNumber('cannon yaw', o.yaw ?? current.yaw, limits.yaw, 'rad'),
    pitch: checkNumber('cannon pitch', o.pitch ?? current.pitch, limits.pitch, 'rad'),
  };
}

/** throwBall's options, checked: from (m) and velocity (m/s) finite, radius (m) in (0, 0.5]. Throws naming the bad value. */
export function checkThrowOptions(options: unknown, currentRadius: number): Required<ThrowOptions> {
  if (options === undefined) throw new TypeError('throwBall: options {from: [x, y, z], velocity: [vx, vy, vz], radius} are required');
  const o = checkObject('throwBall', options, ['from', 'velocity', 'radius']);
  const from = checkVec3('throwBall from', o.from);
  const velocity = checkVec3('throwBall velocity', o.velocity, 'm/s');
  const fallback = currentRadius > 0 ? currentRadius : simConstants().DEFAULT_BALL_RADIUS; // the sim's default ball
  const radius = o.radius ?? fallback;
  if (typeof radius !== 'number' || !Number.isFinite(radius) || radius <= 0 || radius > MAX_BALL_RADIUS) {
    throw new RangeError(`throwBall radius must be a finite number of metres in (0, ${MAX_BALL_RADIUS}], got ${shown(radius)}`);
  }
  return { from, velocity, radius };
}

/** v rotated by the unit quaternion (x, y, z, w). */
function rotate(q: ArrayLike<number>, o: number, v: Vec3): Vec3 {
  const [x, y, z, w] = [q[o], q[o + 1], q[o + 2], q[o + 3]];
  // t = 2 q×v; v' = v + w t + q×t
  const t = [2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])];
  return [
    v[0] + w * t[0] + (y * t[2] - z * t[1]),
    v[1] + w * t[1] + (z * t[0] - x * t[2]),
    v[2] + w * t[2] + (x * t[1] - y * t[0]),
  ];
}

/**
 * A random point (m, world) on the axis of one of the body's capsules — the moving bodies'
 * (bodyShapes in their frames, placed by bodyPoses) and the fixed torso's (fixedShapes) —
 * each capsule equally likely, uniform along it. `random` gives numbers in [0, 1).
 */
export function randomBodyPoint(sim: Pick<CannonSim, 'bodyPoses' | 'bodyShapes' | 'fixedShapes'>, random: () => number): Vec3 {
  const poses = sim.bodyPoses();
  const local = sim.bodyShapes();
  const fixed = sim.fixedShapes();
  const segments: Array<[Vec3, Vec3]> = [];
  for (let i = 0; 7 * i < local.length; i++) {
    const s = 7 * i;
    if (!(local[s + 6] > 0)) continue;
    const p: Vec3 = [poses[s], poses[s + 1], poses[s + 2]];
    const place = (v: Vec3): Vec3 => {
      const r = rotate(poses, s + 3, v);
      return [p[0] + r[0], p[1] + r[1], p[2] + r[2]];
    };
    segments.push([place([local[s], local[s + 1], local[s + 2]]), place([local[s + 3], local[s + 4], local[s + 5]])]);
  }
  for (let s = 0; s + 7 <= fixed.length; s += 7) {
    if (fixed[s + 6] > 0) segments.push([[fixed[s], fixed[s + 1], fixed[s + 2]], [fixed[s + 3], fixed[s + 4], fixed[s + 5]]]);
  }
  if (segments.length === 0) throw new Error('aim at the human: the body has no capsules');
  const [a, b] = segments[Math.min(segments.length - 1, Math.floor(random() * segments.length))];
  const u = random();
  return [a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2])];
}

export class CannonControl implements Steppable {
  readonly params: CannonParams = {
    yawDeg: 0,
    pitchDeg: 0,
    speed: DEFAULT_CANNON_SPEED,
    autoFire: false,
    interval: DEFAULT_INTERVAL,
    autoAim: true,
    throwMode: false,
  };
  /** Told of every shot that leaves (the Fire button, auto-fire, the page API), after it left: the view's flash and recoil. */
  onFire: ((shot: Required<FireOptions>) => void) | null = null;
  /** Step index (round(time / dt)) of the next auto-fired shot, or null when off. */
  private nextShotStep: number | null = null;
  private random: () => number;

  /**
   * `inner` advances the physics (the scene player); `warn` tells the user why an
   * auto-fired shot could not leave (the app goes on).
   */
  constructor(
    private readonly sim: CannonSim,
    private readonly inner: Steppable,
    private readonly warn: (message: string) => void = () => {},
    private readonly seed = 1,
  ) {
    this.random = seededRandom(seed);
    this.syncAim();
  }

  get dt(): number {
    return this.inner.dt;
  }

  /** The cannon's pose now (base, yaw, pitch, muzzle). */
  pose(): CannonPose {
    return this.sim.cannonPose();
  }

  /** Simulated time (s) of the next auto-fired shot, or null when auto-fire is off. */
  get nextShotTime(): number | null {
    return this.nextShotStep === null ? null : this.nextShotStep * this.sim.dt;
  }

  /**
   * Fire now: options {speed (m/s), yaw, pitch (rad)} each default to the GUI's speed and
   * the cannon's current aim. Throws naming a bad value; nothing changes then. Returns the shot.
   */
  fire(options?: unknown): Required<FireOptions> {
    const pose = this.sim.cannonPose();
    const shot = checkFireOptions(options, { speed: this.params.speed, yaw: pose.yaw, pitch: pose.pitch });
    this.sim.fireCannon(shot.speed, shot.yaw, shot.pitch);
    this.params.speed = shot.speed;
    this.syncAim();
    this.onFire?.(shot);
    return shot;
  }

  /** Fire at the GUI's yaw, pitch and speed (the Fire button). */
  fireFromParams(): void {
    this.fire({ speed: this.params.speed, yaw: this.params.yawDeg * RAD, pitch: this.params.pitchDeg * RAD });
  }

  /**
   * Turn the barrel (without firing) so a ball at `speed` m/s (default the GUI's) passes
   * through `point` (m, world). Returns [yaw, pitch] (rad); throws naming an unreachable point.
   */
  aimAt(point: readonly number[], speed = this.params.speed): [number, number] {
    const aim = this.sim.aimCannonAt(checkVec3('aim point', point), checkNumber('cannon speed', speed, cannonLimits().speed, 'm/s'));
    this.params.speed = speed;
    this.syncAim();
    return aim;
  }

  /** Aim at a random point of the body at the GUI's speed ("aim at the human"); returns the point. */
  aimAtHuman(): Vec3 {
    const point = randomBodyPoint(this.sim, this.random);
    this.aimAt(point);
    return point;
  }

  /**
   * Throw the ball by hand: from (m), velocity (m/s), radius (m, default the current ball's).
   * Placing it with a velocity opens a shot, as a cannon shot does. Throws naming a bad value.
   */
  throwBall(options: unknown): void {
    const t = checkThrowOptions(options, this.sim.ball().radius);
    this.sim.setBall(t.from, t.velocity, t.radius);
  }

  /** Switch auto-fire on or off and/or change its interval (s); the next shot is `interval` s from now. Throws naming a bad interval. */
  setAutoFire(enabled: boolean, interval = this.params.interval): void {
    if (typeof enabled !== 'boolean') throw new TypeError(`auto-fire must be true or false, got ${shown(enabled)}`);
    this.params.interval = checkNumber('auto-fire interval', interval, cannonLimits().interval, 's');
    this.params.autoFire = enabled;
    this.schedule(this.stepIndex());
  }

  /** Advance exactly n steps, firing every shot that falls due on the way (see the header). */
  step(n: number): void {
    // Only a count the sim itself takes is split: beyond 2^53, `left -= chunk` leaves `left`
    // as it was and the loop below would never end, and above the sim's limit the chunks would
    // each pass where the whole is refused. The sim refuses such an n by name.
    if (this.nextShotStep === null || !Number.isSafeInteger(n) || n < 1 || n > simConstants().MAX_STEPS_PER_CALL) {
      this.inner.step(n); // names a bad n
      return;
    }
    let left = n;
    while (left > 0) {
      const now = this.stepIndex();
      const chunk = Math.min(left, Math.max(1, this.nextShotStep - now));
      this.inner.step(chunk);
      left -= chunk;
      if (this.stepIndex() >= this.nextShotStep) {
        this.autoShot();
        this.nextShotStep += this.periodSteps();
      }
    }
  }

  /** Back to t = 0: the scene restarts, the aims replay from the seed, the first shot is `interval` s away. */
  reset(): void {
    this.inner.reset();
    this.random = seededRandom(this.seed);
    this.schedule(0);
    this.syncAim();
  }

  private autoShot(): void {
    try {
      if (this.params.autoAim) this.aimAtHuman();
      this.fire({ speed: this.params.speed });
    } catch (error) {
      this.warn(`auto-fire: ${(error as Error).message}`);
    }
  }

  private schedule(now: number): void {
    this.nextShotStep = this.params.autoFire ? now + this.periodSteps() : null;
  }

  /** The GUI's yaw and pitch follow the barrel. */
  private syncAim(): void {
    const pose = this.sim.cannonPose();
    this.params.yawDeg = pose.yaw / RAD;
    this.params.pitchDeg = pose.pitch / RAD;
  }

  private stepIndex(): number {
    return Math.round(this.sim.time / this.sim.dt);
  }
  private periodSteps(): number {
    return Math.max(1, Math.round(this.params.interval / this.sim.dt));
  }
}
