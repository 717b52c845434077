/**
 * A minimal typed event emitter for the page API's `on(event, callback)`, and the drain that
 * turns the simulation's queued ball events (sim.takeBallEvents()) into 'contact' / 'miss'.
 */
import type { BallEvent } from '../sim/simulation';

/** Events a page can subscribe to (docs/api.md). 'contact' and 'miss' carry a BallEvent. */
export const EVENT_NAMES = ['contact', 'miss', 'warning', 'error'] as const;
export type EventName = (typeof EVENT_NAMES)[number];
export type Listener = (detail: unknown) => void;

export class Emitter {
  private readonly listeners = new Map<EventName, Set<Listener>>();

  /** Subscribe; returns a function that unsubscribes. Throws naming an unknown event. */
  on(event: string, callback: Listener): () => void {
    if (!(EVENT_NAMES as readonly string[]).includes(event)) {
      throw new Error(`Unknown event ${JSON.stringify(event)} (expected one of: ${EVENT_NAMES.join(', ')})`);
    }
    if (typeof callback !== 'function') {
      throw new TypeError(`on(${JSON.stringify(event)}, callback): callback must be a function, got ${typeof callback}`);
    }
    const name = event as EventName;
    let set = this.listeners.get(name);
    if (!set) this.listeners.set(name, (set = new Set()));
    set.add(callback);
    return () => set.delete(callback);
  }

  /** Call every listener of `event`; a throwing listener does not stop the others. */
  emit(event: EventName, detail: unknown): void {
    for (const callback of this.listeners.get(event) ?? []) {
      try {
        callback(detail);
      } catch (error) {
        queueMicrotask(() => {
          throw error; // surface it as an uncaught error without breaking the emitter
        });
      }
    }
  }
}

/** Where ball events come from (the Simulation; a fake in tests). */
export interface BallEventSource {
  takeBallEvents(): BallEvent[];
}

/**
 * Take every queued ball event from `source` and emit it, oldest first, as 'contact' or
 * 'miss' (the BallEvent object itself is the detail). Returns how many were emitted. Called
 * after every frame's steps and after the page API's step(n), so subscribers hear of a hit
 * in the frame it happened (the Rust queue holds EVENT_CAPACITY of them; nothing is lost between frames).
 */
export function forwardBallEvents(source: BallEventSource, emitter: Emitter): number {
  const events = source.takeBallEvents();
  for (const event of events) emitter.emit(event.kind === 'miss' ? 'miss' : 'contact', event);
  return events.length;
}
