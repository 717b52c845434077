/**
 * The neck's smooth pursuit under the DNN (sensorimotor_cycle.ts, step 3;
 * docs/controllers.md): the neck net's error is where the eyes will look, led by
 * `neckLeadS` × the gaze target's rate (GazeRate, from the body's own head and eye angles)
 * and times `neckGain` (CycleParams).
 *
 * Units: rad, s (a name ending in DegS is degrees per second).
 */

/**
 * The gaze target's rate (rad/s, θ and φ) between consecutive DNN ticks, capped at
 * `capDegS` and smoothed by `smoothing` (CycleParams neckRateCapDegS, neckRateSmoothing);
 * zero on a first tick and after a gap (a reset, a mode change, a tick run without stepping).
 */
export class GazeRate {
  private previous: [number, number] | null = null;
  private step = -1;
  private rate: [number, number] = [0, 0];

  /**
   * @param smoothing weight of the new difference per tick (exponential smoothing, 0…1).
   * @param capDegS largest rate counted (deg/s): a saccade to a new ball is a jump, not a pursuit.
   */
  constructor(
    readonly smoothing: number,
    readonly capDegS: number,
  ) {}

  /** Take the gaze target (θ, φ, rad) of the tick at `step` (physics steps, ticks every `period`); returns the smoothed rate. */
  update(target: [number, number], step: number, period: number, dt: number): readonly [number, number] {
    if (this.previous !== null && this.step === step - period) {
      const cap = this.capDegS * (Math.PI / 180);
      for (const c of [0, 1] as const) {
        const rate = Math.max(-cap, Math.min(cap, (target[c] - this.previous[c]) / (period * dt)));
        this.rate[c] += this.smoothing * (rate - this.rate[c]);
      }
    } else {
      this.rate = [0, 0];
    }
    this.previous = target;
    this.step = step;
    return this.rate;
  }

  reset(): void {
    this.previous = null;
    this.step = -1;
  }
}
