/**
 * The ball's trail: a line through the ball's centre over the last TRAIL_SECONDS of SIMULATED
 * time, fading out toward its old end, so a shot's arc and a punch's deflection stay readable
 * after the ball has moved on. Pausing freezes it; the time scale does not change its length.
 *
 * TrailBuffer is the pure part (a ring buffer of timed samples, tested in Node): a sample at
 * most every SAMPLE_SPACING s, dropped once older than the window, everything cleared when the
 * time runs backwards (a reset) or the ball jumps farther than it can fly between two samples
 * (a teleport: a new shot, a throw, a scene placing it). BallTrail draws it as one THREE.Line
 * with preallocated position and RGBA colour buffers (no allocation per frame), the live ball
 * centre as its newest point. Units: metres, seconds; world frame.
 */
import * as THREE from 'three/webgpu';
import type { Simulation } from '../sim/simulation';

/** Length of the trail in simulated time (s): a whole cannon shot (about 0.5 s) and its rebound. */
export const TRAIL_SECONDS = 1;
/** Least simulated time between stored samples (s): a smooth arc at 8 m/s (7 cm apart), a bounded buffer. */
export const SAMPLE_SPACING = 1 / 120;
/** A jump this much farther (m) than the ball could fly between two samples is a teleport. */
export const TELEPORT_M = 0.5;
/** The fastest the ball flies (m/s): the cannon's largest muzzle speed. */
export const MAX_BALL_SPEED = 30;
/** Samples the buffer holds: the whole window at SAMPLE_SPACING, and a spare. */
export const TRAIL_CAPACITY = Math.ceil(TRAIL_SECONDS / SAMPLE_SPACING) + 2;
/** The trail's colour (linear RGB): a deep orange that stands out on the light-grey room and beside the red gaze lines. */
const TRAIL_COLOR: readonly [number, number, number] = [0.8, 0.2, 0.0];
/** Opacity at the ball's end of the trail: a 1-px line needs all of it. */
const HEAD_OPACITY = 1;

/** Opacity factor in [0, 1] of a trail point `age` s old: 1 at the ball, falling linearly to 0 at `duration`. */
export function trailFade(age: number, duration = TRAIL_SECONDS): number {
  if (!(age >= 0)) return 1; // a point at or ahead of "now" (also NaN) is the head
  return Math.max(0, 1 - age / duration);
}

/** The ball's centre at simulated times, oldest first, over the last `duration` s. */
export class TrailBuffer {
  private readonly times: Float64Array;
  private readonly points: Float64Array;
  /** Ring index of the oldest sample. */
  private first = 0;
  private count = 0;

  constructor(
    readonly capacity = TRAIL_CAPACITY,
    readonly duration = TRAIL_SECONDS,
    readonly spacing = SAMPLE_SPACING,
  ) {
    if (!Number.isInteger(capacity) || capacity < 2) throw new RangeError(`TrailBuffer: capacity must be an integer ≥ 2, got ${capacity}`);
    this.times = new Float64Array(capacity);
    this.points = new Float64Array(3 * capacity);
  }

  /** Number of samples held. */
  get length(): number {
    return this.count;
  }

  /** Time (s) of the i-th sample, oldest first. */
  time(i: number): number {
    return this.times[this.slot(i)];
  }

  /** Coordinate c (0 x, 1 y, 2 z; m) of the i-th sample, oldest first. */
  coordinate(i: number, c: number): number {
    return this.points[3 * this.slot(i) + c];
  }

  /** Forget every sample. */
  clear(): void {
    this.first = 0;
    this.count = 0;
  }

  /**
   * The ball is at (x, y, z) m at simulated time t s. Clears first on a reset (t before the
   * newest sample) or a teleport; stores a sample when SAMPLE_SPACING has passed since the
   * newest (else keeps it, the live point standing in); drops samples older than the window.
   */
  add(t: number, x: number, y: number, z: number): void {
    if (!Number.isFinite(t) || !Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) return;
    let store = true;
    if (this.count > 0) {
      const newest = this.slot(this.count - 1);
      const dt = t - this.times[newest];
      const o = 3 * newest;
      const jump = Math.hypot(x - this.points[o], y - this.points[o + 1], z - this.points[o + 2]);
      if (dt < 0 || jump > TELEPORT_M + MAX_BALL_SPEED * dt) this.clear();
      else store = dt >= this.spacing;
    }
    if (store) {
      if (this.count === this.capacity) {
        this.first = (this.first + 1) % this.capacity; // the oldest makes room
        this.count--;
      }
      const slot = this.slot(this.count);
      this.times[slot] = t;
      this.points[3 * slot] = x;
      this.points[3 * slot + 1] = y;
      this.points[3 * slot + 2] = z;
      this.count++;
    }
    while (this.count > 0 && this.times[this.first] < t - this.duration) {
      this.first = (this.first + 1) % this.capacity;
      this.count--;
    }
  }

  private slot(i: number): number {
    return (this.first + i) % this.capacity;
  }
}

/** What the trail reads of the simulation. */
export type TrailSim = Pick<Simulation, 'time' | 'ball'>;

export class BallTrail {
  /** The line; add it to the scene once. */
  readonly line: THREE.Line;
  readonly samples = new TrailBuffer();
  private readonly positions: THREE.BufferAttribute;
  private readonly colors: THREE.BufferAttribute;

  constructor(sim?: TrailSim) {
    const vertices = this.samples.capacity + 1; // the stored samples and the live ball centre
    const geometry = new THREE.BufferGeometry();
    this.positions = new THREE.BufferAttribute(new Float32Array(3 * vertices), 3).setUsage(THREE.DynamicDrawUsage);
    this.colors = new THREE.BufferAttribute(new Float32Array(4 * vertices), 4).setUsage(THREE.DynamicDrawUsage);
    geometry.setAttribute('position', this.positions);
    geometry.setAttribute('color', this.colors);
    geometry.setDrawRange(0, 0);
    this.line = new THREE.Line(
      geometry,
      new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, depthWrite: false }),
    );
    this.line.name = 'ball-trail';
    this.line.frustumCulled = false; // the buffer's bounds change every frame
    this.line.visible = false;
    if (sim) this.sync(sim);
  }

  /** Sample the ball at sim.time and redraw the line; no ball (radius 0): no trail. */
  sync(sim: TrailSim): void {
    const ball = sim.ball();
    if (!(ball.radius > 0)) {
      this.samples.clear();
      this.line.visible = false;
      return;
    }
    const now = sim.time;
    const [x, y, z] = ball.pos;
    this.samples.add(now, x, y, z);
    const p = this.positions.array as Float32Array;
    const c = this.colors.array as Float32Array;
    const n = this.samples.length;
    let v = 0;
    for (let i = 0; i < n; i++, v++) {
      for (let k = 0; k < 3; k++) p[3 * v + k] = this.samples.coordinate(i, k);
      this.color(c, v, trailFade(now - this.samples.time(i), this.samples.duration));
    }
    const newest = n - 1;
    const atNewest =
      n > 0 && this.samples.coordinate(newest, 0) === x && this.samples.coordinate(newest, 1) === y && this.samples.coordinate(newest, 2) === z;
    if (!atNewest) {
      p[3 * v] = x;
      p[3 * v + 1] = y;
      p[3 * v + 2] = z;
      this.color(c, v, 1);
      v++;
    }
    this.line.geometry.setDrawRange(0, v);
    this.line.visible = v >= 2;
    this.positions.needsUpdate = true;
    this.colors.needsUpdate = true;
  }

  dispose(): void {
    this.line.geometry.dispose();
    (this.line.material as THREE.Material).dispose();
  }

  private color(out: Float32Array, vertex: number, fade: number): void {
    out.set(TRAIL_COLOR, 4 * vertex);
    out[4 * vertex + 3] = HEAD_OPACITY * fade;
  }
}
