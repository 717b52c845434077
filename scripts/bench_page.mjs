// Part of `npm run bench` (scripts/bench.sh): the built site in headless Chromium, as a
// visitor meets it. It serves dist/ with ordinary caching headers (tests/e2e/serve_dist.mjs
// --cache) and opens the example course page (two <homunculus-sim> elements) twice in one
// browser profile: cold (an empty cache) and warm (a reload; what the HTTP cache keeps).
// For each: the time from navigation to the first simulated step of both elements, and to
// their networks being ready, and the bytes the network transferred (resource timing;
// a resource answered from the cache transfers 0). Prints one JSON object.
// Needs dist/ (npm run build) and Chromium (CHROMIUM_PATH, default /usr/bin/chromium).
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';

const root = fileURLToPath(new URL('..', import.meta.url));
const PORT = Number(process.env.BENCH_PAGE_PORT ?? 4176);
const PREFIX = '/bench/';
const PAGE = `http://127.0.0.1:${PORT}${PREFIX}examples/course-page.html`;
const IDS = ['neck', 'cannon'];

const server = spawn('node', ['tests/e2e/serve_dist.mjs', '--port', String(PORT), '--prefix', PREFIX, '--cache'], { cwd: root, stdio: ['ignore', 'pipe', 'inherit'] });
await new Promise((ready, fail) => {
  server.stdout.once('data', ready);
  server.once('exit', (code) => fail(new Error(`serve_dist exited (${code})`)));
});
const profile = mkdtempSync(join(tmpdir(), 'homunculus-bench-'));
let result;
try {
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: ['--headless=new', '--no-sandbox', '--disable-background-networking', '--no-first-run'],
    viewport: { width: 1280, height: 1600 },
  });
  const page = context.pages()[0] ?? (await context.newPage());
  /** Milliseconds from navigation to both elements' first step and to their networks, and the bytes transferred. */
  const measure = async (load) => {
    await load();
    return page.evaluate(async (ids) => {
      const sims = ids.map((id) => document.getElementById(id));
      const when = async (test) => {
        while (!sims.every((s) => { try { return test(s.state()); } catch { return false; } })) await new Promise((r) => setTimeout(r, 10));
        return performance.now();
      };
      await customElements.whenDefined('homunculus-sim');
      const firstStep = await when((s) => s.time > 0);
      const networks = await when((s) => s.models.state !== 'loading');
      const resources = performance.getEntriesByType('resource');
      const bytes = (match) => resources.filter((r) => match.test(r.name)).reduce((sum, r) => sum + r.transferSize, 0);
      return {
        first_step_ms: Math.round(firstStep),
        networks_ready_ms: Math.round(networks),
        models: sims[1].state().models.state,
        transferred_mb: Number((bytes(/./) / 1e6).toFixed(2)),
        models_transferred_mb: Number((bytes(/\.onnx$|manifest\.json$/) / 1e6).toFixed(2)),
      };
    }, IDS);
  };
  const cold = await measure(() => page.goto(PAGE));
  const warm = await measure(() => page.reload());
  await context.close();
  result = { page_load: { page: 'examples/course-page.html (two elements)', cold, warm } };
} finally {
  server.kill();
  rmSync(profile, { recursive: true, force: true });
}
process.stdout.write(`${JSON.stringify(result)}\n`);
