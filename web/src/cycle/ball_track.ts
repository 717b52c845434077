/**
 * The perceived ball's flight, for the DNN's intercept (sensorimotor_cycle.ts, step 5): the
 * last `window` control ticks' perceived ball positions (world, m) fitted by least squares to
 * a ballistic path under the model's gravity g,
 *
 *   x(t) = x₀ + vₓ t,   y(t) = y₀ + v_y t − ½ g t²,   z(t) = z₀ + v_z t      (t ≤ 0, now = 0),
 *
 * two unknowns per axis, so the fitted (x₀, y₀, z₀) is the ball now with the perception's
 * tick-to-tick scatter averaged out, and (vₓ, v_y, v_z) its velocity. The perception nets
 * see the ball, not its speed; the fit turns their answers into the ball's flight, so the
 * reaching limb can aim where the ball will cross its plane (`interceptPoint`), as the oracle
 * does from the true state. Only perceived figures enter: no peeking at the ball.
 *
 * A tick may bring no position (the caller judged it unreliable): the fit goes on over the
 * positions kept, which stay for at most 2 × `window` ticks. The fit answers once it has
 * `minTicks`, so a ball is met early with a rougher fit that firms up as ticks come. A gap
 * between ticks (a reset, a mode change, a tick without stepping) starts a new fit, and so
 * does a position farther than `jump` from where the fit so far puts the ball at that tick:
 * a new ball, or one that bounced. The limb-perception nets cannot say "no ball", and
 * before a ball appears they answer a point of the empty scene: the restart keeps those
 * answers out of the fit, which would otherwise read a ball's first ticks as a fast approach.
 *
 * Units: SI (m, s); world frame +Y up, the human faces +Z.
 */
import { distance, type Vec3 } from '../math/vec3';

/** Fitted flight of the ball: where it is now (m) and its velocity (m/s). */
export interface BallFit {
  position: Vec3;
  velocity: Vec3;
  /** How many ticks the fit is over. */
  ticks: number;
}

export class BallTrack {
  private readonly times: number[] = [];
  private readonly positions: Vec3[] = [];
  private step = -1;

  /**
   * @param gravity g (m/s², −Y; the sim's GRAVITY) the ball falls under.
   * @param window most positions fitted, the newest kept (integer ≥ 3).
   * @param minTicks fewest positions that give a fit (integer, 3 ≤ minTicks ≤ window; default window):
   *   two unknowns per axis and one to spare.
   * @param jump a position farther than this (m, > 0) from the fit's prediction starts a new fit
   *   (default Infinity: never).
   */
  constructor(
    readonly gravity: number,
    readonly window: number,
    readonly minTicks = window,
    readonly jump = Infinity,
  ) {
    if (!Number.isFinite(gravity)) throw new Error(`BallTrack: gravity must be a finite number of m/s², got ${gravity}`);
    if (!Number.isInteger(window) || window < 3) throw new Error(`BallTrack: window must be an integer ≥ 3 ticks, got ${window}`);
    if (!Number.isInteger(minTicks) || minTicks < 3 || minTicks > window) {
      throw new Error(`BallTrack: minTicks must be an integer in 3…${window} (the window), got ${minTicks}`);
    }
    if (!(jump > 0)) throw new Error(`BallTrack: jump must be a distance > 0 m (or Infinity), got ${jump}`);
  }

  /**
   * Add the perceived position (m) of the tick at `step` (physics steps, ticks every `period`
   * of `dt` s), or null for none this tick; returns the fit over the positions kept, or null
   * while fewer than `minTicks` are kept.
   */
  update(position: readonly number[] | null, step: number, period: number, dt: number): BallFit | null {
    if (position !== null && !position.every(Number.isFinite)) {
      throw new Error(`BallTrack: perceived position must be finite, got [${position.join(', ')}]`);
    }
    if (this.step !== step - period) this.reset();
    if (position !== null && this.times.length >= this.minTicks && distance(this.fit(step * dt).position, position) > this.jump) this.reset();
    this.step = step;
    if (position !== null) {
      this.times.push(step * dt);
      this.positions.push([position[0], position[1], position[2]]);
    }
    const oldest = (step - 2 * this.window * period) * dt;
    while (this.times.length > this.window || (this.times.length > 0 && this.times[0] <= oldest)) {
      this.times.shift();
      this.positions.shift();
    }
    return this.times.length < this.minTicks ? null : this.fit(step * dt);
  }

  reset(): void {
    this.times.length = 0;
    this.positions.length = 0;
    this.step = -1;
  }

  /** Least squares per axis for p(t) + [0, ½ g t², 0] = p₀ + v t, t relative to `now` (s). */
  private fit(now: number): BallFit {
    const t = this.times.map((time) => time - now);
    const n = t.length;
    const mean = t.reduce((a, b) => a + b, 0) / n;
    const spread = t.reduce((a, b) => a + (b - mean) * (b - mean), 0);
    const position: Vec3 = [0, 0, 0];
    const velocity: Vec3 = [0, 0, 0];
    for (let c = 0; c < 3; c++) {
      const value = this.positions.map((p, k) => p[c] + (c === 1 ? 0.5 * this.gravity * t[k] * t[k] : 0));
      const valueMean = value.reduce((a, b) => a + b, 0) / n;
      const slope = value.reduce((a, v, k) => a + (t[k] - mean) * (v - valueMean), 0) / spread;
      velocity[c] = slope;
      position[c] = valueMean - slope * mean;
    }
    return { position, velocity, ticks: n };
  }
}
