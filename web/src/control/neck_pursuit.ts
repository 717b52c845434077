/**
 * The neck's smooth pursuit under the DNN (sensorimotor_cycle.ts, step 3): the neck net's
 * error is where the eyes will look, led by NECK_LEAD_S × the gaze target's rate (GazeRate,
 * from the body's own head and eye angles) and times NECK_GAIN.
 *
 * Units: rad, s (the constants' names say where they are degrees).
 */

/**
 * The neck's pursuit lead under the DNN (s): the head error is ahead of where the eyes will
 * look by this times the gaze target's rate. The neck net was trained on targets that hold
 * still for 0.4 s; on the eval's moving ball the head lagged by 140–190 ms (a least-squares
 * fit of the yaw error to the path's rate, five seed-1 trials) and the RMS error was 3.56°;
 * with a 0.1 s lead, 2.10° (0.15 s: 2.14°, one trial worse). With the shipped nets, over five
 * seeds of the neck scenario (`npm run eval -- --scenario neck --seed N`, 2026-12-20): a 0.1 s
 * lead 2.02, 2.56, 2.74, 3.63, 3.41° (seeds 1–5), 0.15 s 1.80, 2.39, 2.90, 3.14, 3.31°,
 * 0.2 s 2.01, –, –, 3.08, 3.26°.
 */
export const NECK_LEAD_S = 0.15;
/**
 * The neck net's error is this times the led error (header, step 3): a loop gain. With the
 * lead alone the head trailed the neck scenario's ball by an RMS 1.80, 2.39, 2.90, 3.14,
 * 3.31° on seeds 1–5 (2026-12-20, `npm run eval -- --scenario neck --seed N`); with gain 1.5
 * 1.70, 1.92, 1.60, 1.87, 1.72° (1.25: 2.55, 2.47° on seeds 4, 5; 2: 1.45, 2.00° on seeds 1,
 * 4). Foveation is unchanged (96, 94 % on seeds 1, 2). The cannon, 100 shots on seeds 1–5,
 * deflected 80, 76, 76, 74, 76 (382 of 500) against 82, 78, 79, 73, 78 (390) with gain 1:
 * a cost of the size of the seeds' scatter (README "Where the full set falls short").
 */
export const NECK_GAIN = 1.5;
/** Smoothing of the gaze target's rate per tick (exponential, weight of the new difference). */
export const NECK_RATE_SMOOTHING = 0.3;
/** The gaze target's rate is capped at this (deg/s): a saccade to a new ball is a jump, not a pursuit. */
export const NECK_RATE_CAP_DEG_S = 60;

/**
 * The gaze target's rate (rad/s, θ and φ) between consecutive DNN ticks, capped at
 * NECK_RATE_CAP_DEG_S and smoothed by NECK_RATE_SMOOTHING; zero on a first tick and after a
 * gap (a reset, a mode change, a tick run without stepping).
 */
export class GazeRate {
  private previous: [number, number] | null = null;
  private step = -1;
  private rate: [number, number] = [0, 0];

  /** Take the gaze target (θ, φ, rad) of the tick at `step` (physics steps, ticks every `period`); returns the smoothed rate. */
  update(target: [number, number], step: number, period: number, dt: number): readonly [number, number] {
    if (this.previous !== null && this.step === step - period) {
      const cap = NECK_RATE_CAP_DEG_S * (Math.PI / 180);
      for (const c of [0, 1] as const) {
        const rate = Math.max(-cap, Math.min(cap, (target[c] - this.previous[c]) / (period * dt)));
        this.rate[c] += NECK_RATE_SMOOTHING * (rate - this.rate[c]);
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
