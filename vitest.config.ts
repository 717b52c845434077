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
  },
});
