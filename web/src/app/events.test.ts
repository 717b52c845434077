import { describe, expect, it } from 'vitest';
import { Emitter } from './events';

describe('Emitter', () => {
  it('delivers to subscribers and unsubscribes', () => {
    const emitter = new Emitter();
    const seen: unknown[] = [];
    const off = emitter.on('warning', (d) => seen.push(d));
    emitter.emit('warning', 'a');
    off();
    emitter.emit('warning', 'b');
    expect(seen).toEqual(['a']);
  });

  it('rejects an unknown event, naming it', () => {
    expect(() => new Emitter().on('explode', () => {})).toThrow('"explode"');
  });

  it('rejects a non-function callback', () => {
    expect(() => new Emitter().on('error', 42 as never)).toThrow('number');
  });
});
