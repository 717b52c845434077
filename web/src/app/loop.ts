/**
 * Fixed-step simulation loop: the physics always advances in whole steps of the
 * simulation's own dt (s); wall-clock time only decides *how many* steps a frame runs.
 * Catch-up is capped per frame and lag is clamped, so a slow frame or a background tab
 * never makes the simulation spiral or jump (after mujoco_wasm's main loop).
 */

/** Anything that advances in fixed steps (the wasm Simulation, or a fake in tests). */
export interface Steppable {
  /** Physics step, s. */
  readonly dt: number;
  /** Advance exactly n steps. */
  step(n: number): void;
  /** Back to the initial state. */
  reset(): void;
}

/** Tuning of the catch-up behaviour. */
export interface ClockOptions {
  /** Most physics steps run in one frame (bounds the frame's CPU cost). */
  maxStepsPerFrame: number;
  /** Longest wall-clock gap (s) counted per frame; longer gaps are dropped (tab was hidden). */
  maxLagSeconds: number;
  /** Simulated seconds per wall-clock second (1 = real time). */
  timeScale: number;
}

export const DEFAULT_CLOCK: ClockOptions = { maxStepsPerFrame: 200, maxLagSeconds: 0.1, timeScale: 1 };

/** Allowed time scales (simulated s per wall s): the GUI slider's range and ?speed='s. */
export const TIME_SCALE_LIMITS = [0.1, 2] as const;

/** Tolerance (in steps) for float round-off, so 16 ms / 1 ms gives 16 steps, not 15. */
const STEP_EPSILON = 1e-6;

/** Accumulator that turns wall-clock frame gaps into whole physics step counts. */
export class FixedStepClock {
  /** Simulated time owed but not yet stepped, s (always < one dt after a frame, or 0). */
  accumulator = 0;
  readonly options: ClockOptions;

  constructor(options: Partial<ClockOptions> = {}) {
    this.options = { ...DEFAULT_CLOCK, ...options };
  }

  /**
   * Account for `wallSeconds` of real time and return the number of steps of size `dt`
   * (s) to run now. Negative or non-finite gaps count as 0.
   */
  advance(wallSeconds: number, dt: number): number {
    const { maxStepsPerFrame, maxLagSeconds, timeScale } = this.options;
    const gap = Number.isFinite(wallSeconds) ? Math.min(Math.max(wallSeconds, 0), maxLagSeconds) : 0;
    this.accumulator += gap * timeScale;
    let steps = Math.floor(this.accumulator / dt + STEP_EPSILON);
    if (steps >= maxStepsPerFrame) {
      // Too far behind: run the cap and forget the rest, rather than owing it forever.
      steps = maxStepsPerFrame;
      this.accumulator = 0;
    } else {
      this.accumulator = Math.max(0, this.accumulator - steps * dt);
    }
    return steps;
  }

  /** Forget owed time (after a pause, reset or manual step). */
  clear(): void {
    this.accumulator = 0;
  }
}

/** Owns the paused state and drives a Steppable from animation-frame timestamps. */
export class SimulationLoop {
  private paused = false;
  private lastFrameMs: number | null = null;

  constructor(
    private readonly sim: Steppable,
    readonly clock: FixedStepClock = new FixedStepClock(),
  ) {}

  get isPaused(): boolean {
    return this.paused;
  }

  /** Simulated seconds per wall-clock second: scales how many fixed steps a frame runs. */
  get timeScale(): number {
    return this.clock.options.timeScale;
  }

  /** Throws naming a scale outside TIME_SCALE_LIMITS (or not a number); the scale is kept then. */
  set timeScale(scale: number) {
    const [min, max] = TIME_SCALE_LIMITS;
    if (!(typeof scale === 'number' && scale >= min && scale <= max)) {
      throw new RangeError(`time scale must be a number in [${min}, ${max}], got ${String(scale)}`);
    }
    this.clock.options.timeScale = scale;
  }

  /**
   * Called once per animation frame with its timestamp (ms, as given by
   * requestAnimationFrame). Runs the owed physics steps; returns how many ran.
   */
  tick(nowMs: number): number {
    const last = this.lastFrameMs;
    this.lastFrameMs = nowMs;
    if (this.paused || last === null) return 0;
    const steps = this.clock.advance((nowMs - last) / 1000, this.sim.dt);
    if (steps > 0) this.sim.step(steps);
    return steps;
  }

  pause(): void {
    this.paused = true;
    this.clock.clear();
  }

  resume(): void {
    if (!this.paused) return;
    this.paused = false;
    // Restart timing at the next frame so the pause is not counted as lag.
    this.lastFrameMs = null;
  }

  /** Toggle and return the new paused state. */
  togglePause(): boolean {
    if (this.paused) this.resume();
    else this.pause();
    return this.paused;
  }

  /** Advance exactly n steps now (any validation error comes from the sim, state kept). */
  step(n: number): void {
    this.sim.step(n);
  }

  reset(): void {
    this.sim.reset();
    this.clock.clear();
  }
}
