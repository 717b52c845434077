/**
 * The visual latency of the DNN's cycle (CycleParams visualLatencyS): a delay line of what the
 * retinas saw at each control tick, with the eye and body angles they saw it with, so the
 * foveation and limb-perception nets answer on the sight of `delay` ticks ago, as a person's
 * visual system answers on light that reached the retina 60–100 ms earlier. With delay 0 the
 * line hands back what was pushed.
 */

export class DelayLine<T> {
  private readonly held: T[] = [];

  /** `delay`: ticks between what is pushed and what is handed back (integer ≥ 0). */
  constructor(readonly delay: number) {
    if (!(Number.isInteger(delay) && delay >= 0)) throw new RangeError(`DelayLine: delay must be an integer ≥ 0 ticks, got ${String(delay)}`);
  }

  /** Push this tick's value; returns the one pushed `delay` ticks ago, or the oldest held while fewer have been pushed. */
  push(value: T): T {
    this.held.push(value);
    if (this.held.length > this.delay + 1) this.held.shift();
    return this.held[0];
  }

  /** Forget everything held (a reset, a new mode). */
  reset(): void {
    this.held.length = 0;
  }
}
