/**
 * One route for everything the user must be told: the message goes to the status
 * line, to `homunculus.state().warnings` (warnings) and to `on('warning'|'error')`
 * subscribers.
 */
import type { Emitter } from './events';
import type { StatusLine } from '../ui/status_line';

export class Reporter {
  /** Every warning since the page loaded, oldest first. */
  readonly warnings: string[] = [];

  constructor(
    private readonly emitter: Emitter,
    private readonly status: StatusLine,
  ) {}

  /** Transient progress text; null clears it. */
  progress(text: string | null): void {
    this.status.setInfo(text);
  }

  /** The running scene's caption (what to watch for); null clears it. */
  caption(text: string | null): void {
    this.status.setCaption(text);
  }

  /** Something is off but the app goes on (bad URL parameter, divergence reset). */
  warn(message: string): void {
    this.warnings.push(message);
    this.status.add('warning', message);
    this.emitter.emit('warning', { message });
  }

  /** Something failed (wasm load, an exception in a frame). */
  error(error: unknown): void {
    const message = error instanceof Error ? error.message : String(error);
    console.error(error); // the stack, for developers
    this.status.add('error', message);
    this.emitter.emit('error', { message, error });
  }
}
