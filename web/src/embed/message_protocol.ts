/**
 * The page API over `postMessage` (docs/embedding.md), as embed_page.ts serves it: which
 * messages are answered, and how a call becomes its answer.
 *
 *   → { homunculus: 1, id, method, args }          call a page-API method (docs/api.md) with args
 *   ← { homunculus: 1, id, result } | { …, id, error }   its answer (awaited when a promise)
 *   → { homunculus: 1, id, method: 'ready' }      answers once the app is ready
 *   → { homunculus: 1, id, method: 'subscribe', args: [event] }   forward 'contact' | 'miss' |
 *                                                   'warning' | 'error' to the sender
 *   ← { homunculus: 1, event, detail }             a forwarded event
 *
 * Only messages from the embedding window (`parent`) with the tag are answered, and only when
 * their origin is the page's own or one `origins` lists (`*`: any); answers and events go to
 * the sender's origin, never to '*'. Anything else is ignored. A malformed call from an
 * allowed origin gets an `error` naming what is wrong; so does a result the structured clone
 * cannot carry. Nothing a message holds throws into the page.
 */
import { EVENT_NAMES, type EventName } from '../app/events';
import type { HomunculusApi } from '../app/page_api';
import { jsonOrString, safeString } from '../sim/show_value';

/** What the postMessage protocol carries to tell its messages from others on the same window. */
export const MESSAGE_TAG = 'homunculus';

/** Whether a message from `origin` may be answered (module header). */
export function originAllowed(origin: string, own: string, listed: readonly string[]): boolean {
  return origin === own || listed.includes('*') || listed.includes(origin);
}

/** A window messages come from and answers go to (a Window; a fake in tests). */
export interface MessagePeer {
  postMessage(message: unknown, targetOrigin: string): void;
}

/** What a message event carries (MessageEvent's fields the protocol reads). */
export interface IncomingMessage {
  data: unknown;
  origin: string;
  /** The sending window (answered only when it is `parent`), or null. */
  source: unknown;
}

/** What the listener answers with, and whom. */
export interface ProtocolOptions {
  /** The page API that answers. */
  api: HomunculusApi;
  /** The window that embeds the page: the only one answered. */
  parent: unknown;
  /** The page's own window (a page that is not embedded answers nobody). */
  self: unknown;
  /** The page's own origin. */
  ownOrigin: string;
  /** The other origins answered (the `origins` parameter; `*`: any). */
  allowedOrigins: readonly string[];
}

/**
 * The 'message' listener: answers what the header says and ignores the rest. Returns the
 * answer's promise (tests await it), or null for an ignored message; never throws.
 */
export function createMessageHandler(options: ProtocolOptions): (event: IncomingMessage) => Promise<void> | null {
  const { api, parent, self, ownOrigin, allowedOrigins } = options;
  const subscribed = new Set<string>();
  const methods = api as unknown as Record<string, unknown>;

  const answer = async (data: Record<string, unknown>, origin: string, source: MessagePeer): Promise<unknown> => {
    const { method, args = [] } = data;
    if (typeof method !== 'string') throw new Error(`a call needs a method name (a string), got ${jsonOrString(method)}`);
    if (!Array.isArray(args)) throw new Error(`args of '${method}' must be an array, got ${jsonOrString(args)}`);
    if (method === 'ready') return plain(await api.ready);
    if (method === 'subscribe') {
      const event = args[0];
      if (!(EVENT_NAMES as readonly unknown[]).includes(event)) {
        throw new Error(`subscribe: unknown event ${jsonOrString(event)} (expected one of: ${EVENT_NAMES.join(', ')})`);
      }
      const key = `${origin} ${String(event)}`;
      if (!subscribed.has(key)) {
        subscribed.add(key);
        api.on(event as EventName, (detail) => post(source, { [MESSAGE_TAG]: 1, event, detail: plain(detail) }, origin));
      }
      return true;
    }
    // Own properties only: the API object's inherited ones (valueOf, constructor, …) are not methods.
    if (method === 'on' || !Object.hasOwn(methods, method) || typeof methods[method] !== 'function') {
      throw new Error(`unknown method '${method}' (the page API's methods, docs/api.md, and ready, subscribe)`);
    }
    return plain(await (methods[method] as (...a: unknown[]) => unknown)(...args));
  };

  return (event) => {
    const data = event.data as Record<string, unknown> | null;
    if (event.source !== parent || parent === self) return null;
    if (data === null || typeof data !== 'object' || data[MESSAGE_TAG] !== 1) return null;
    if (!originAllowed(event.origin, ownOrigin, allowedOrigins)) return null;
    const source = event.source as MessagePeer;
    const reply = (message: Record<string, unknown>) => post(source, { [MESSAGE_TAG]: 1, id: data.id, ...message }, event.origin);
    return answer(data, event.origin, source).then(
      (result) => reply({ result }),
      (error: unknown) => reply({ error: error instanceof Error ? error.message : safeString(error) }),
    );
  };
}

/**
 * Posts `message` to `target`. One the structured clone cannot carry (a result holding a
 * function or a promise) goes as an `error` naming the failure instead; a window that is gone
 * is let go: nothing throws into the page.
 */
function post(target: MessagePeer, message: Record<string, unknown>, origin: string): void {
  try {
    target.postMessage(message, origin);
  } catch (error) {
    const { result: _result, detail: _detail, ...rest } = message;
    try {
      target.postMessage({ ...rest, error: `the answer could not be sent (${error instanceof Error ? error.message : safeString(error)})` }, origin);
    } catch {
      // The sender's window is gone: nobody is left to tell.
    }
  }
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
