//! The iframe page's postMessage protocol (web/src/embed/message_protocol.ts) under fuzzed
//! messages, answered by the page API over the real wasm simulation: a message not from the
//! embedding window, without the tag or from an origin not allowed gets no answer; any other
//! gets exactly one, to the sender's origin, that the structured clone can carry — the result,
//! or an error naming what is wrong (a method that is not a string, args that are not an
//! array, an unknown or inherited method name, a malformed argument) with the page's state as
//! it was. Nothing a message holds throws into the page.
import fc from 'fast-check';
import { describe, it } from 'vitest';
import { createMessageHandler, MESSAGE_TAG } from '../../web/src/embed/message_protocol';
import { apiCall, ARGUMENT_NAMES } from './page_api_calls';
import { createTestApp } from './page_app_support';
import { checkProperty, describeValue, oddValue } from './fuzz_support';

const OWN = 'https://course.example';
const LISTED = 'https://lms.example';

/** A window that records what is posted to it, through the structured clone as a browser would. */
class FakeWindow {
  readonly received: Array<{ message: Record<string, unknown>; origin: string }> = [];
  postMessage(message: unknown, origin: string): void {
    this.received.push({ message: structuredClone(message) as Record<string, unknown>, origin });
  }
}

/** Values the structured clone carries (what another window can send). */
const cloneable = (arbitrary: fc.Arbitrary<unknown>) =>
  arbitrary.filter((v) => {
    try {
      structuredClone(v);
      return true;
    } catch {
      return false;
    }
  });

/** Names that are no page-API method: inherited ones, the excluded `on`, near misses. */
const NOT_METHODS = ['valueOf', 'constructor', 'toString', 'toLocaleString', 'hasOwnProperty', 'isPrototypeOf', 'propertyIsEnumerable', '__proto__', '__defineGetter__', '__lookupGetter__', 'on', 'State', 'state ', ''];

/** A message's data: tagged calls (good, malformed, unknown) and anything else. */
const messageData = fc.oneof(
  { weight: 3, arbitrary: apiCall.map((c) => ({ [MESSAGE_TAG]: 1, id: 7, method: c.method, args: c.args })) },
  { weight: 2, arbitrary: fc.record({ [MESSAGE_TAG]: fc.constant(1), id: oddValue, method: fc.oneof(fc.constantFrom(...NOT_METHODS, 'ready', 'subscribe', 'state'), oddValue), args: fc.oneof(fc.array(oddValue, { maxLength: 3 }), oddValue) }, { requiredKeys: [MESSAGE_TAG, 'method'] }) },
  { weight: 1, arbitrary: fc.record({ [MESSAGE_TAG]: fc.constant(1), id: fc.nat(), method: fc.constant('subscribe'), args: fc.tuple(fc.oneof(fc.constantFrom('contact', 'miss', 'warning', 'error'), oddValue)) }) },
  { weight: 1, arbitrary: fc.record({ [MESSAGE_TAG]: fc.oneof(fc.constant(1), oddValue), method: fc.constant('state') }) },
  { weight: 1, arbitrary: oddValue },
);

describe('the postMessage protocol under fuzzed messages', () => {
  it('answers exactly the messages it should, once, to their origin, and never throws', async () => {
    await checkProperty(
      'embed: who is answered, and how',
      fc.asyncProperty(
        cloneable(messageData),
        fc.constantFrom('parent', 'other', 'none'),
        fc.constantFrom(OWN, LISTED, 'https://evil.example', 'null', ''),
        fc.constantFrom<string[]>([], [LISTED], ['*']),
        async (data, from, origin, listed) => {
          const app = await createTestApp();
          const parent = new FakeWindow();
          const other = new FakeWindow();
          const self = {};
          try {
            const handle = createMessageHandler({ api: app.api, parent, self, ownOrigin: OWN, allowedOrigins: listed });
            const source = from === 'parent' ? parent : from === 'other' ? other : null;
            const before = app.snapshot();
            const answered = handle({ data: structuredClone(data), origin, source });
            const tagged = typeof data === 'object' && data !== null && (data as Record<string, unknown>)[MESSAGE_TAG] === 1;
            const allowed = origin === OWN || listed.includes('*') || listed.includes(origin);
            const due = from === 'parent' && tagged && allowed;
            if ((answered !== null) !== due) throw new Error(`${due ? 'ignored' : 'answered'} a message it should have ${due ? 'answered' : 'ignored'}`);
            if (answered !== null) await answered;
            if (other.received.length > 0) throw new Error('answered a window that is not the embedding one');
            if (!due) {
              if (parent.received.length > 0) throw new Error('answered an ignored message');
              return;
            }
            const replies = parent.received.filter((r) => 'id' in r.message);
            if (replies.length !== 1) throw new Error(`${replies.length} answers`);
            const [{ message, origin: to }] = replies;
            if (to !== origin) throw new Error(`answered to ${to}, not the sender's ${origin}`);
            if (message[MESSAGE_TAG] !== 1 || ('result' in message) === ('error' in message)) throw new Error(`answer ${describeValue(message)}`);
            const call = data as Record<string, unknown>;
            if ('error' in message) {
              const error = message.error;
              if (typeof error !== 'string' || error === '') throw new Error(`error ${describeValue(error)}`);
              const method = call.method;
              if (typeof method !== 'string') {
                if (!error.includes('method name')) throw new Error(`${JSON.stringify(error)} for the method ${describeValue(method)}`);
              } else if (!Array.isArray(call.args === undefined ? [] : call.args)) {
                if (!error.includes('args of')) throw new Error(`${JSON.stringify(error)} for args ${describeValue(call.args)}`);
              } else if (NOT_METHODS.includes(method) || !(method in ARGUMENT_NAMES || ['ready', 'subscribe', 'state'].includes(method))) {
                if (!error.includes('unknown method')) throw new Error(`${JSON.stringify(error)} for the method ${JSON.stringify(method)}`);
              } else if (method === 'subscribe') {
                if (!error.includes('subscribe')) throw new Error(`${JSON.stringify(error)} for subscribe`);
              } else if (method in ARGUMENT_NAMES) {
                if (!ARGUMENT_NAMES[method].some((n) => error.includes(n))) {
                  throw new Error(`${JSON.stringify(error)} for ${method} names none of ${ARGUMENT_NAMES[method].join(', ')}`);
                }
              }
              const after = app.snapshot();
              if (method !== 'setController' && JSON.stringify(after) !== JSON.stringify(before)) throw new Error(`refused ${describeValue(method)} (${error}) but the state changed`);
            } else if (typeof call.method === 'string' && NOT_METHODS.includes(call.method)) {
              throw new Error(`answered the non-method ${JSON.stringify(call.method)} with ${describeValue(message.result)}`);
            }
          } finally {
            app.free();
          }
        },
      ),
      80,
    );
  });
});
