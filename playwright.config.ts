/**
 * End-to-end tests in headless Chromium (the Debian package at /usr/bin/chromium;
 * `npx playwright install` cannot download browsers here).
 *
 * Two projects, one per graphics backend; every spec runs in both:
 *   webgpu  WebGPU on SwiftShader's Vulkan (CPU)   → state().renderer === 'webgpu'
 *   webgl2  no WebGPU flag: three falls back to WebGL2 → state().renderer === 'webgl2'
 *
 * Servers: the vite dev server (what `npm start` serves) and the BUILT dist/ under a
 * sub-path (tests/e2e/serve_dist.mjs). dist/ must be built first (`npm run build`).
 * Ports: E2E_DEV_PORT (default 4173), E2E_DIST_PORT (default 4174).
 */
import { defineConfig } from '@playwright/test';
import { CSP_PORT, DEV_PORT, DEV_URL, DIST_PORT, DIST_PREFIX, STRICT_CSP } from './tests/e2e/servers';

const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const BASE_FLAGS = [
  '--headless=new',
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];
// WebGPU needs SwiftShader's Vulkan (a CPU implementation) where there is no GPU. The
// compositor must run on Vulkan too (--enable-features=Vulkan --use-vulkan=swiftshader):
// with a GL compositor, Chromium 156 destroys the WebGPU device within a few frames
// ("A valid external Instance reference no longer exists" / "Device was destroyed").
const WEBGPU_FLAGS = [
  '--enable-unsafe-webgpu',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--enable-features=Vulkan',
  '--use-vulkan=swiftshader',
];
// WebGL2 needs no flag: headless Chromium 156 picks ANGLE on SwiftShader by itself
// (checked on the CI image: ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device ...))).
// Without --enable-unsafe-webgpu, navigator.gpu offers no adapter, so three falls back.

export default defineConfig({
  testDir: 'tests/e2e',
  testMatch: '*.spec.ts',
  // Generous: SwiftShader renders on the CPU, and hosts differ in speed: on a slow one (a
  // physics step twice as long) the WebGL2 specs take 20–50 s each. The specs assert
  // behaviour, not time.
  timeout: 120_000,
  expect: { timeout: 30_000 },
  fullyParallel: false,
  workers: 2, // two CPU cores; each spec opens its own page
  retries: 0,
  reporter: process.env.CI ? 'line' : 'list',
  use: {
    baseURL: DEV_URL,
    // Small: SwiftShader renders on the CPU, a few frames per second at this size.
    viewport: { width: 800, height: 500 },
    trace: 'off',
  },
  projects: [
    {
      name: 'webgpu',
      use: {
        launchOptions: {
          executablePath: CHROMIUM,
          args: [...BASE_FLAGS, ...WEBGPU_FLAGS],
        },
      },
    },
    {
      name: 'webgl2',
      use: {
        launchOptions: { executablePath: CHROMIUM, args: BASE_FLAGS },
      },
    },
  ],
  webServer: [
    {
      // --bypass-lock: vite 8 refuses a second dev server for the same project (e.g. an
      // `npm start` already running on 5173); the tests use their own port, so allow it.
      command: `npx vite --port ${DEV_PORT} --strictPort --bypass-lock`,
      url: DEV_URL,
      reuseExistingServer: !process.env.CI,
      timeout: 60_000,
    },
    {
      command: `node tests/e2e/serve_dist.mjs --port ${DIST_PORT} --prefix ${DIST_PREFIX}`,
      url: `http://127.0.0.1:${DIST_PORT}/healthz`,
      reuseExistingServer: !process.env.CI,
      timeout: 10_000,
    },
    {
      command: `node tests/e2e/serve_dist.mjs --port ${CSP_PORT} --prefix ${DIST_PREFIX} --csp "${STRICT_CSP}"`,
      url: `http://127.0.0.1:${CSP_PORT}/healthz`,
      reuseExistingServer: !process.env.CI,
      timeout: 10_000,
    },
  ],
});
