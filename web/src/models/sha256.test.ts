import { webcrypto } from 'node:crypto';
import { describe, expect, it } from 'vitest';
import { sha256Fallback, sha256Hex } from './sha256';

const hex = (bytes: Uint8Array) => Buffer.from(bytes).toString('hex');

describe('sha256', () => {
  it('the fallback gives the FIPS 180-4 test vectors', () => {
    expect(hex(sha256Fallback(new Uint8Array()))).toBe('e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855');
    expect(hex(sha256Fallback(new TextEncoder().encode('abc')))).toBe(
      'ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad',
    );
    expect(hex(sha256Fallback(new TextEncoder().encode('abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq')))).toBe(
      '248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1',
    );
  });

  it('the fallback agrees with WebCrypto across block boundaries', async () => {
    for (const length of [55, 56, 63, 64, 65, 1000, 100_003]) {
      const bytes = new Uint8Array(length).map((_, i) => (i * 31 + length) & 0xff);
      const expected = hex(new Uint8Array(await webcrypto.subtle.digest('SHA-256', bytes)));
      expect(hex(sha256Fallback(bytes)), `length ${length}`).toBe(expected);
      expect(await sha256Hex(bytes)).toBe(expected);
    }
  });
});
