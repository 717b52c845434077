/**
 * The iframe page, `embed.html?scene=…&controller=…&panels=…&speed=…&origins=…`
 * (docs/embedding.md): the app with minimal chrome (no control panel), its parameters
 * validated as the app page's are (a bad value is named in the status line and the default
 * used), and the page API over `postMessage`:
 *
 *   → { homunculus: 1, id, method, args }          call a page-API method (docs/api.md) with args
 *   ← { homunculus: 1, id, result } | { …, id, error }   its answer (awaited when a promise)
 *   → { homunculus: 1, id, method: 'ready' }      answers once the app is ready
 *   → { homunculus: 1, id, method: 'subscribe', args: [event] }   forward 'contact' | 'miss' |
 *                                                   'warning' | 'error' to the sender
 *   ← { homunculus: 1, event, detail }             a forwarded event
 *
 * Origin rules: only messages from the window that embeds this page (`window.parent`) are
 * answered, and only when their origin is this page's own or one `origins` lists
 * (comma-separated; `*`: any). Answers and events go to the sender's origin, never to '*'.
 * Anything else is ignored, and a malformed call from an allowed origin gets an `error`
 * naming what is wrong.
 */
import '../ui/style.css';
import { EVENT_NAMES, type EventName } from '../app/events';
import { mountPage, prefersReducedMotion } from '../app/page';

/** What the postMessage protocol carries to tell its messages from others on the same window. */
export const MESSAGE_TAG = 'homunculus';

const query = new URLSearchParams(location.search);
const origins = (query.get('origins') ?? '').split(',').map((o) => o.trim()).filter((o) => o !== '');
query.delete('origins');
const app = mountPage(query, !prefersReducedMotion());

/** Whether a message from `origin` may be answered (module header). */
export function originAllowed(origin: string, own: string, listed: readonly string[]): boolean {
  return origin === own || listed.includes('*') || listed.includes(origin);
}

const subscribed = new Set<string>();

window.addEventListener('message', (event: MessageEvent) => {
  const data = event.data as Record<string, unknown> | null;
  if (event.source !== window.parent || window.parent === window) return;
  if (data === null || typeof data !== 'object' || data[MESSAGE_TAG] !== 1) return;
  if (!originAllowed(event.origin, location.origin, origins)) return;
  const reply = (message: Record<string, unknown>) => (event.source as Window).postMessage({ [MESSAGE_TAG]: 1, id: data.id, ...message }, event.origin);
  void answer(data, event.origin, event.source as Window).then(
    (result) => reply({ result }),
    (error: unknown) => reply({ error: error instanceof Error ? error.message : String(error) }),
  );
});

async function answer(data: Record<string, unknown>, origin: string, source: Window): Promise<unknown> {
  const { method, args = [] } = data;
  if (typeof method !== 'string') throw new Error(`a call needs a method name (a string), got ${JSON.stringify(method)}`);
  if (!Array.isArray(args)) throw new Error(`args of '${method}' must be an array, got ${JSON.stringify(args)}`);
  const api = app.pageApi.api as unknown as Record<string, unknown>;
  if (method === 'ready') return plain(await app.pageApi.api.ready);
  if (method === 'subscribe') {
    const event = args[0];
    if (!(EVENT_NAMES as readonly unknown[]).includes(event)) {
      throw new Error(`subscribe: unknown event ${JSON.stringify(event)} (expected one of: ${EVENT_NAMES.join(', ')})`);
    }
    const key = `${origin} ${String(event)}`;
    if (!subscribed.has(key)) {
      subscribed.add(key);
      app.pageApi.api.on(event as EventName, (detail) => source.postMessage({ [MESSAGE_TAG]: 1, event, detail: plain(detail) }, origin));
    }
    return true;
  }
  if (method === 'on' || !(method in api) || typeof api[method] !== 'function') {
    throw new Error(`unknown method '${method}' (the page API's methods, docs/api.md, and ready, subscribe)`);
  }
  return plain(await (api[method] as (...a: unknown[]) => unknown)(...args));
}

/** A value the structured clone can carry: events' Error objects become their message, undefined null. */
function plain(value: unknown): unknown {
  if (value === undefined) return null;
  if (value instanceof Error) return value.message;
  if (value !== null && typeof value === 'object' && 'error' in value && (value as { error: unknown }).error instanceof Error) {
    return { ...(value as object), error: ((value as { error: Error }).error).message };
  }
  return value;
}
