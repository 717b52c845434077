/**
 * Vitest: TS unit tests beside the code (web/src/**\/*.test.ts) and tests of the real
 * wasm module in Node (tests/unit/*.test.ts). Playwright specs (tests/e2e) are excluded.
 */
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    root: '.',
    include: ['web/src/**/*.test.ts', 'tests/unit/**/*.test.ts'],
    exclude: ['tests/e2e/**', 'node_modules/**', 'dist/**'],
    environment: 'node',
    // Generous per-test limit (vitest's default is 5 s): the wasm physics tests step the body
    // for seconds of simulated time, and hosts differ in speed (twice as slow on some, where a
    // 1,000-step test runs past 5 s under the full run's load). The tests assert behaviour,
    // not time; speed is `npm run bench`'s.
    testTimeout: 30_000,
  },
});
