/**
 * Turns the simulation's divergence-reset counter into user-visible warnings:
 * the Rust core resets a non-finite state by itself and counts it; this reports each new one.
 */
import type { Simulation } from './simulation';

export class DivergenceMonitor {
  private seen: number;

  constructor(
    private readonly sim: Simulation,
    private readonly warn: (message: string) => void,
  ) {
    this.seen = sim.warnings;
  }

  /** Call after stepping; warns once per new reset. */
  check(): void {
    const count = this.sim.warnings;
    if (count <= this.seen) return;
    this.seen = count;
    this.warn(
      `The simulation diverged and was reset to its initial pose (${count} reset${count === 1 ? '' : 's'} so far).`,
    );
  }
}
