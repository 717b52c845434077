/** A minimal typed event emitter for the page API's `on(event, callback)`. */

/** Events a page can subscribe to (API.md). 'contact' and 'miss' fire once balls exist. */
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
