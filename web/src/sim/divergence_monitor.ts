/**
 * Turns the simulation's divergence resets into user-visible warnings: the Rust core
 * resets a non-finite state by itself, counts it and keeps a message; this reports each
 * new one once.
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

  /** Call after stepping; warns once per new reset (cheap when there is none). */
  check(): void {
    const count = this.sim.warnings;
    if (count <= this.seen) return;
    const messages = this.sim.warningMessages();
    for (let i = this.seen; i < count; i++) {
      this.warn(messages[i] ?? `The simulation diverged and was reset to its initial pose (reset ${i + 1}).`);
    }
    this.seen = count;
  }
}
