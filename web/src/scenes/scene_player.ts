/**
 * Runs a scene's script (scenes/index.ts) off simulated time: a Steppable in front of the
 * Simulation that splits every step(n) at the script's event and tick times, so an event
 * at t = 2 s happens after exactly 2,000 steps of 1 ms whether the steps come one frame at a
 * time or in one step(5000). Reset restarts the script. Times are counted in whole steps
 * (round(t / dt)) so float round-off cannot skip or repeat an event.
 */
import type { Steppable } from '../app/loop';
import type { Simulation } from '../sim/simulation';
import type { ScenePhase, SceneScript } from './scene';

/** Largest n the simulation accepts in one step(n). */
const MAX_STEPS = 1_000_000;

export class ScenePlayer implements Steppable {
  /** Index of the next event not yet run. */
  private cursor = 0;

  /**
   * `afterRestart` runs after the script's restart, at t = 0 (the app re-applies the
   * controller and its targets there, so a reset replays the same control ticks).
   */
  constructor(
    private readonly sim: Simulation,
    private readonly script: SceneScript | null = null,
    private readonly afterRestart: ((sim: Simulation) => void) | null = null,
  ) {
    this.restart();
  }

  get dt(): number {
    return this.sim.dt;
  }

  /** The script's phase now, or null for a scene without one. */
  phase(): ScenePhase | null {
    return this.script?.phaseAt?.(this.sim.time) ?? null;
  }

  /** Advance exactly n physics steps, running every event and tick that falls due on the way. */
  step(n: number): void {
    const script = this.script;
    // No script, or a bad n: let the simulation step (or name the bad value) as it is.
    if (script === null || !Number.isInteger(n) || n < 1 || n > MAX_STEPS) {
      this.sim.step(n);
      return;
    }
    let left = n;
    while (left > 0) {
      const now = this.stepIndex();
      const chunk = Math.min(left, this.stepsToNext(now));
      this.sim.step(chunk);
      left -= chunk;
      this.runDue();
    }
  }

  /** Back to t = 0 and the script's starting set-up. */
  reset(): void {
    this.sim.reset();
    this.restart();
  }

  private restart(): void {
    this.cursor = 0;
    this.script?.restart(this.sim);
    this.afterRestart?.(this.sim);
    if (this.script !== null) this.runDue();
  }

  /** Run the events whose time has come and the ticks due at this exact step. */
  private runDue(): void {
    const script = this.script;
    if (script === null) return;
    const now = this.stepIndex();
    const events = script.events ?? [];
    while (this.cursor < events.length && this.toSteps(events[this.cursor].at) <= now) {
      events[this.cursor++].run(this.sim);
    }
    for (const tick of script.ticks ?? []) {
      if (now % this.periodSteps(tick.period) === 0) tick.run(this.sim, this.sim.time);
    }
  }

  /** Steps from `now` to the next event or tick (≥ 1; Infinity if none). */
  private stepsToNext(now: number): number {
    let next = Infinity;
    const event = this.script?.events?.[this.cursor];
    if (event) next = Math.max(1, this.toSteps(event.at) - now);
    for (const tick of this.script?.ticks ?? []) {
      const period = this.periodSteps(tick.period);
      next = Math.min(next, period - (now % period));
    }
    return next;
  }

  private stepIndex(): number {
    return Math.round(this.sim.time / this.sim.dt);
  }
  private toSteps(seconds: number): number {
    return Math.round(seconds / this.sim.dt);
  }
  private periodSteps(seconds: number): number {
    return Math.max(1, this.toSteps(seconds));
  }
}
