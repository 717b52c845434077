import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { Emitter, forwardBallEvents } from './events';
import { seededRandom } from '../math/random';
import { Simulation, simConstants, type BallEvent, type CannonPose } from '../sim/simulation';
import { CannonControl, checkFireOptions, checkThrowOptions, randomBodyPoint, type CannonSim } from './cannon_control';

// The shot limits and the default ball radius are the sim's constants: load the physics module.
beforeAll(async () => (await Simulation.load(readFileSync(new URL('../../../sim-wasm/pkg/homunculus_sim_bg.wasm', import.meta.url)))).free());

/** A fake sim: time in whole steps of 1 ms, a cannon that records shots, no body but one capsule. */
class FakeSim {
  dt = 0.001;
  steps = 0;
  shots: Array<[number, number, number, number]> = []; // time, speed, yaw, pitch
  aim = { yaw: 0, pitch: 0 };
  ballState = { pos: [0, 0, 0] as [number, number, number], vel: [0, 0, 0] as [number, number, number], radius: 0.1 };
  get time() {
    return this.steps * this.dt;
  }
  step(n: number) {
    if (!Number.isInteger(n) || n < 1) throw new RangeError(`step: n must be an integer ≥ 1, got ${n}`);
    this.steps += n;
  }
  reset() {
    this.steps = 0;
  }
  fireCannon(speed: number, yaw: number, pitch: number) {
    this.aim = { yaw, pitch };
    this.shots.push([this.time, speed, yaw, pitch]);
  }
  aimCannonAt(point: readonly number[], _speed: number): [number, number] {
    this.aim = { yaw: Math.atan2(point[0], 3.5 - point[2]), pitch: 0.05 };
    return [this.aim.yaw, this.aim.pitch];
  }
  cannonPose(): CannonPose {
    return { base: [0, 0, 3.5], yaw: this.aim.yaw, pitch: this.aim.pitch, muzzle: [0, 0.7, 3.05] };
  }
  setBall(pos: readonly number[], vel: readonly number[], radius: number) {
    this.ballState = { pos: [...pos] as [number, number, number], vel: [...vel] as [number, number, number], radius };
  }
  ball() {
    return this.ballState;
  }
  // One moving body at (0, 1, 0) turned 90° about +Y, its capsule along local +X (→ world −Z); the torso fixed.
  bodyPoses() {
    const h = Math.SQRT1_2;
    return Float64Array.from([0, 1, 0, 0, h, 0, h]);
  }
  bodyShapes() {
    return Float64Array.from([0, 0, 0, 0.2, 0, 0, 0.05]);
  }
  fixedShapes() {
    return Float64Array.from([0, 0.6, 0, 0, 1.2, 0, 0.15]);
  }
}

function makeControl() {
  const sim = new FakeSim();
  const warnings: string[] = [];
  const control = new CannonControl(sim as unknown as CannonSim, sim, (m) => warnings.push(m));
  return { sim, control, warnings };
}

describe('checkFireOptions', () => {
  const current = { speed: 8, yaw: 0.1, pitch: 0.2 };
  it('fills missing options from the current aim and speed', () => {
    expect(checkFireOptions(undefined, current)).toEqual(current);
    expect(checkFireOptions({ speed: 12 }, current)).toEqual({ speed: 12, yaw: 0.1, pitch: 0.2 });
  });
  it('names a bad value, key or options object', () => {
    expect(() => checkFireOptions({ speed: -3 }, current)).toThrow(/cannon speed.*got -3/);
    expect(() => checkFireOptions({ speed: 40 }, current)).toThrow(/got 40/);
    expect(() => checkFireOptions({ yaw: '0.1' }, current)).toThrow(/cannon yaw.*got "0.1"/);
    expect(() => checkFireOptions({ pitch: NaN }, current)).toThrow(/cannon pitch.*got NaN/);
    expect(() => checkFireOptions({ pitch: 2 }, current)).toThrow(/got 2/);
    expect(() => checkFireOptions({ sped: 3 }, current)).toThrow(/unknown option "sped"/);
    expect(() => checkFireOptions(5, current)).toThrow(/options must be an object.*got 5/);
  });
});

describe('checkThrowOptions', () => {
  it('accepts from, velocity and an optional radius (default the current ball or 0.1 m)', () => {
    expect(checkThrowOptions({ from: [0, 1, 2], velocity: [0, 0, -5] }, 0.07)).toEqual({ from: [0, 1, 2], velocity: [0, 0, -5], radius: 0.07 });
    expect(checkThrowOptions({ from: [0, 1, 2], velocity: [0, 0, -5] }, 0).radius).toBe(0.1);
    expect(checkThrowOptions({ from: [0, 1, 2], velocity: [0, 0, -5], radius: 0.2 }, 0.1).radius).toBe(0.2);
  });
  it('names a bad value', () => {
    expect(() => checkThrowOptions(undefined, 0.1)).toThrow(/required/);
    expect(() => checkThrowOptions({ from: [0, 1], velocity: [0, 0, 1] }, 0.1)).toThrow(/throwBall from.*got \[0, 1\]/);
    expect(() => checkThrowOptions({ from: [0, 1, 2], velocity: [0, Infinity, 1] }, 0.1)).toThrow(/throwBall velocity.*Infinity/);
    expect(() => checkThrowOptions({ from: [0, 1, 2], velocity: new Array(3) }, 0.1)).toThrow(/throwBall velocity/);
    expect(() => checkThrowOptions({ from: [0, 1, 2], velocity: [0, 0, 1], radius: 0 }, 0.1)).toThrow(/radius.*got 0/);
    expect(() => checkThrowOptions({ from: [0, 1, 2], velocity: [0, 0, 1], radius: 'big' }, 0.1)).toThrow(/got "big"/);
  });
});

describe('CannonControl', () => {
  it('fires with the current aim by default and keeps everything on a bad value', () => {
    const { sim, control } = makeControl();
    control.aimAt([0.5, 1, 0]);
    control.fire();
    expect(sim.shots).toHaveLength(1);
    expect(sim.shots[0][2]).toBeCloseTo(Math.atan2(0.5, 3.5), 12);
    expect(control.params.yawDeg).toBeCloseTo((Math.atan2(0.5, 3.5) * 180) / Math.PI, 9);
    expect(() => control.fire({ speed: 0 })).toThrow(/cannon speed/);
    expect(sim.shots).toHaveLength(1);
  });

  it('auto-fires every interval of simulated time, on the exact step, however the steps come', () => {
    const run = (chunks: number[]) => {
      const { sim, control } = makeControl();
      control.params.autoAim = false;
      control.setAutoFire(true, 0.5);
      for (const n of chunks) control.step(n);
      return sim.shots.map((s) => Math.round(s[0] / sim.dt));
    };
    expect(run([1600])).toEqual([500, 1000, 1500]);
    expect(run(Array.from({ length: 100 }, () => 16))).toEqual([500, 1000, 1500]);
    expect(run([499, 1, 1, 1099])).toEqual([500, 1000, 1500]);
  });

  it('passes a count beyond 2^53 to the sim whole, to refuse: split into chunks it would never be used up', () => {
    const { sim, control } = makeControl();
    control.setAutoFire(true, 1);
    control.step(Number.MAX_VALUE); // the fake takes any whole count; the real sim names it
    expect(sim.steps).toBe(Number.MAX_VALUE);
    expect(sim.shots).toHaveLength(0);
  });

  it("passes a count above the sim's per-call limit whole, to refuse: chunks would each pass", () => {
    const { sim, control } = makeControl();
    control.setAutoFire(true, 1);
    const n = simConstants().MAX_STEPS_PER_CALL + 1;
    control.step(n); // the fake takes any whole count in one call; the real sim names it
    expect(sim.steps).toBe(n);
    expect(sim.shots).toHaveLength(0);
  });

  it('stops when switched off, restarts the schedule and the aims on reset', () => {
    const { sim, control } = makeControl();
    control.setAutoFire(true, 0.25);
    control.step(600);
    const aims = sim.shots.map((s) => s[2]);
    expect(aims).toHaveLength(2);
    control.reset();
    control.step(600);
    expect(sim.shots.slice(2).map((s) => s[2])).toEqual(aims); // the same random aims
    control.setAutoFire(false);
    control.step(2000);
    expect(sim.shots).toHaveLength(4);
    expect(control.nextShotTime).toBeNull();
    expect(() => control.setAutoFire(true, 0)).toThrow(/auto-fire interval.*got 0/);
  });

  it('tells onFire of every shot that leaves (the button, auto-fire), not of a refused one or a throw', () => {
    const { control } = makeControl();
    const told: number[] = [];
    control.onFire = (shot) => told.push(shot.speed);
    control.fire({ speed: 9 });
    expect(() => control.fire({ speed: 0 })).toThrow(/cannon speed/);
    control.throwBall({ from: [0, 1, 1.5], velocity: [0, 1, -6] });
    control.params.autoAim = false;
    control.setAutoFire(true, 0.5);
    control.step(1100);
    expect(told).toEqual([9, 9, 9]);
  });

  it('throws the ball by setting it with a velocity', () => {
    const { sim, control } = makeControl();
    control.throwBall({ from: [0, 1, 1.5], velocity: [0, 1, -6] });
    expect(sim.ballState).toEqual({ pos: [0, 1, 1.5], vel: [0, 1, -6], radius: 0.1 });
    expect(() => control.throwBall({ from: [0, 1, 1.5], velocity: [0, 1] })).toThrow(/velocity/);
  });
});

describe('randomBodyPoint', () => {
  it('lies on a capsule axis: the moving body placed by its pose, or the fixed torso', () => {
    const sim = new FakeSim();
    const random = seededRandom(7);
    for (let i = 0; i < 50; i++) {
      const [x, y, z] = randomBodyPoint(sim, random);
      const onArm = Math.abs(x) < 1e-12 && Math.abs(y - 1) < 1e-12 && z <= 1e-12 && z >= -0.2 - 1e-12;
      const onTorso = x === 0 && z === 0 && y >= 0.6 && y <= 1.2;
      expect(onArm || onTorso, `[${x}, ${y}, ${z}]`).toBe(true);
    }
  });
});

describe('forwardBallEvents', () => {
  it("emits each queued event once, as 'contact' or 'miss', oldest first", () => {
    const event = (kind: 'contact' | 'miss', shot: number): BallEvent => ({
      kind, time: shot, segment: kind === 'contact' ? 'right_hand' : '', part: kind === 'contact' ? 'right_arm' : '',
      reason: kind === 'miss' ? 'timeout' : '', point: [0, 1, 0], speed: 5, impulse: [0, 0, 1], shot,
    });
    let queue = [event('contact', 1), event('miss', 1), event('contact', 2)];
    const source = { takeBallEvents: () => { const q = queue; queue = []; return q; } };
    const emitter = new Emitter();
    const heard: string[] = [];
    emitter.on('contact', (e) => heard.push(`contact ${(e as BallEvent).shot}`));
    emitter.on('miss', (e) => heard.push(`miss ${(e as BallEvent).reason}`));
    expect(forwardBallEvents(source, emitter)).toBe(3);
    expect(forwardBallEvents(source, emitter)).toBe(0);
    expect(heard).toEqual(['contact 1', 'miss timeout', 'contact 2']);
  });
});
