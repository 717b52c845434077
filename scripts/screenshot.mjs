#!/usr/bin/env node
// Makes docs/images/screenshot.png, the README's picture, from the running app: builds the
// wasm package (scripts/lib.sh build_wasm), serves the app with the vite dev server on a free
// port, opens ?scene=cannon in headless Chromium (playwright-core, Debian's /usr/bin/chromium
// or $CHROMIUM), lets the trained networks play one cannon shot on simulated time, and writes a
// downscaled PNG small enough to commit. The page frames the human itself (render/camera_framer.ts).
//
//   node scripts/screenshot.mjs [--out FILE] [--width PX] [--webgpu] [--no-build]
//   node scripts/screenshot.mjs --layout [--webgpu] [--no-build]
//
// --layout instead writes docs/images/first-minute-<width>x<height>.png: the cannon scene as a
// new visitor sees it (panels as they start, the hint showing) at 1280×720, 1400×900,
// 1920×1080 and a 390×844 phone, each downscaled to at most LAYOUT_WIDTH px wide.
//
// The picture is deterministic up to the renderer: the scene's shots are seeded and the page
// is stepped through the page API (homunculus.step), never on wall-clock time.
import { spawnSync } from 'node:child_process';
import { mkdirSync, statSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { createServer as createViteServer } from 'vite';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
/** The page's CSS size; the PNG is downscaled from it. */
const VIEWPORT = { width: 1200, height: 750 };
/** The largest PNG worth committing (bytes); narrower widths are tried until one fits. */
const MAX_BYTES = 300_000;
/** Simulated seconds after the first shot leaves the muzzle: the ball in flight, a limb on its way. */
const AFTER_SHOT_S = 0.3;
/** The window sizes of --layout (CSS px): three desktops and an upright phone. */
const LAYOUT_SIZES = [
  [1280, 720],
  [1400, 900],
  [1920, 1080],
  [390, 844],
];
/** The widest --layout picture (px): enough to read the panels, small enough to commit four. */
const LAYOUT_WIDTH = 640;
/** Headless Chromium flags (as playwright.config.ts); WebGPU runs on SwiftShader's Vulkan. */
const BASE_FLAGS = ['--headless=new', '--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'];
const WEBGPU_FLAGS = ['--enable-unsafe-webgpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--enable-features=Vulkan', '--use-vulkan=swiftshader'];

function parseArgs(argv) {
  const args = { out: join(ROOT, 'docs/images/screenshot.png'), width: 960, webgpu: false, build: true, layout: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--out') args.out = resolve(argv[++i] ?? '');
    else if (a === '--width') args.width = Number(argv[++i]);
    else if (a === '--webgpu') args.webgpu = true;
    else if (a === '--no-build') args.build = false;
    else if (a === '--layout') args.layout = true;
    else throw new Error(`unknown argument '${a}' (expected --out FILE, --width PX, --webgpu, --layout or --no-build)`);
  }
  if (!(Number.isInteger(args.width) && args.width >= 200 && args.width <= VIEWPORT.width)) {
    throw new Error(`--width must be an integer from 200 to ${VIEWPORT.width}, got ${args.width}`);
  }
  return args;
}

/** A TCP port nobody listens on now, on 127.0.0.1. */
function freePort() {
  return new Promise((ok, fail) => {
    const server = createServer();
    server.once('error', fail);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => ok(port));
    });
  });
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  if (args.build) {
    const built = spawnSync('bash', ['-c', 'source scripts/lib.sh && ensure_npm && build_wasm'], { cwd: ROOT, stdio: 'inherit' });
    if (built.status !== 0) throw new Error('building the wasm package failed (source scripts/lib.sh; build_wasm)');
  }
  const port = await freePort();
  const url = `http://127.0.0.1:${port}/`;
  // The dev server of vite.config.ts, without file watching or hot reload: other edits to the
  // tree while the picture is taken must not reload the page.
  const vite = await createViteServer({
    configFile: join(ROOT, 'vite.config.ts'),
    server: { host: '127.0.0.1', port, strictPort: true, hmr: false, watch: null },
    logLevel: 'warn',
  });
  await vite.listen();
  let browser;
  try {
    browser = await chromium.launch({
      executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
      args: args.webgpu ? [...BASE_FLAGS, ...WEBGPU_FLAGS] : BASE_FLAGS,
    });
    if (args.layout) {
      await layoutShots(browser, url);
      return;
    }
    const page = await browser.newPage({ viewport: VIEWPORT, deviceScaleFactor: 1 });
    const errors = [];
    page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`${url}?scene=cannon`);
    await page.waitForFunction(() => window.homunculus !== undefined, null, { timeout: 60_000 });
    await page.evaluate(() => window.homunculus.ready);
    console.log('screenshot: the page is ready; playing one shot');
    // Shown as the README describes: the networks in control when they loaded, the retina panels on.
    const setup = await playOneShot(page, true);
    // The human, the ball in flight and the cannon, the retina panels beside them: the live
    // plots off (key p on the canvas), the GUI folded to its title bar and the hint dismissed;
    // the camera frames what is left of the view.
    await page.focus('canvas[tabindex="0"]');
    await page.keyboard.press('p');
    await page.click('.lil-gui.lil-root > .lil-title');
    await page.click('#hint .status-dismiss');
    await page.waitForTimeout(1500); // let the camera frame, the last frame and the panels draw
    // SwiftShader draws on the CPU: a frame of this size can take seconds on a loaded machine.
    const png = await page.screenshot({ type: 'png', timeout: 180_000 });
    // Narrower until the file is small enough.
    let width = args.width;
    let small;
    for (;;) {
      small = await downscale(page, png, width, Math.round((width * VIEWPORT.height) / VIEWPORT.width));
      if (small.length <= MAX_BYTES || width <= 480) break;
      width -= 80;
    }
    mkdirSync(dirname(args.out), { recursive: true });
    writeFileSync(args.out, small);
    console.log(
      `screenshot: ${args.out} (${width} px wide, ${Math.round(statSync(args.out).size / 1024)} KB); ` +
        `controller ${setup.controller}, renderer ${setup.renderer}, t = ${setup.time.toFixed(2)} s` +
        (setup.models.error ? `; networks: ${setup.models.error}` : ''),
    );
    if (errors.length > 0) console.warn(`console errors on the page:\n  ${errors.join('\n  ')}`);
  } finally {
    await browser?.close();
    await vite.close();
  }
}

/** Run the cannon scene paused up to AFTER_SHOT_S after its first shot (the networks in control when `dnn` and they loaded). */
async function playOneShot(page, dnn) {
  return page.evaluate(
    async ({ afterShot, dnn }) => {
      const h = window.homunculus;
      h.pause();
      const ready = h.state().models.state === 'ready';
      h.setController(dnn && ready ? 'dnn' : 'oracle');
      if (dnn) h.setDisplay({ retinaPanels: true, gazeLines: true, muscles: true });
      const s = h.state();
      const shotAt = s.cannon.nextShotTime ?? s.time;
      const steps = Math.max(1, Math.round((shotAt + afterShot - s.time) / s.dt));
      for (let left = steps; left > 0; left -= 250) await h.step(Math.min(250, left));
      const t = h.state();
      return { controller: t.controller, renderer: t.renderer, time: t.time, models: t.models };
    },
    { afterShot: AFTER_SHOT_S, dnn },
  );
}

/** The PNG `png` drawn at `width` × `height` by the browser's own filter. */
async function downscale(page, png, width, height) {
  const data = await page.evaluate(
    async ({ b64, width, height }) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const canvas = document.createElement('canvas');
      canvas.width = width;
      canvas.height = height;
      const ctx = canvas.getContext('2d');
      ctx.imageSmoothingEnabled = true;
      ctx.imageSmoothingQuality = 'high';
      ctx.drawImage(img, 0, 0, width, height);
      return canvas.toDataURL('image/png').split(',')[1];
    },
    { b64: png.toString('base64'), width, height },
  );
  return Buffer.from(data, 'base64');
}

/** --layout: the cannon scene at each of LAYOUT_SIZES as it first opens, one shot in. */
async function layoutShots(browser, url) {
  for (const [w, h] of LAYOUT_SIZES) {
    const page = await browser.newPage({ viewport: { width: w, height: h }, deviceScaleFactor: 1 });
    await page.goto(`${url}?scene=cannon`);
    await page.waitForFunction(() => window.homunculus !== undefined, null, { timeout: 60_000 });
    await page.evaluate(() => window.homunculus.ready);
    await playOneShot(page, false);
    await page.waitForTimeout(1500);
    const png = await page.screenshot({ type: 'png', timeout: 180_000 });
    const width = Math.min(w, LAYOUT_WIDTH);
    const small = await downscale(page, png, width, Math.round((width * h) / w));
    const out = join(ROOT, `docs/images/first-minute-${w}x${h}.png`);
    writeFileSync(out, small);
    console.log(`screenshot: ${out} (${width} px wide, ${Math.round(small.length / 1024)} KB)`);
    await page.close();
  }
}

main().catch((e) => {
  console.error(`screenshot: ${e.message ?? e}`);
  process.exit(1);
});
