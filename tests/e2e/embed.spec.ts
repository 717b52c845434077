//! Embedding (docs/embedding.md): the example course page of the built site, served under a
//! strict Content-Security-Policy (`script-src 'self' 'wasm-unsafe-eval'`), runs its two
//! <homunculus-sim> elements, each its own simulation: both step and render, one element's
//! methods and events leave the other untouched, and a bad attribute is named. The element
//! also runs from a page on another origin than its assets, and the iframe page answers
//! postMessage calls and forwards events to its parent's origin when `origins` lists it, and
//! only then; a shortcut acts on the focused element only, and an element out of view stops. Any
//! console error (a CSP violation is one) fails the spec (fixtures.ts).
import { createServer, type Server } from 'node:http';
import type { Page } from '@playwright/test';
import { expect, luminanceSpread, test } from './fixtures';
import { CSP_URL, DIST_URL } from './servers';
import { PNG } from 'pngjs';

/** Wait for an element's `ready`, by id. */
async function elementReady(page: Page, id: string): Promise<void> {
  await page.waitForFunction((id) => customElements.get('homunculus-sim') !== undefined && document.getElementById(id) !== null, id);
  await page.evaluate((id) => (document.getElementById(id) as unknown as { ready: Promise<void> }).ready, id);
}

type Sim = HTMLElement & { ready: Promise<void>; pause(): void; step(n: number): Promise<void>; state(): { time: number; warnings: string[]; paused: boolean; dt: number } };

/** A page on its own origin (a port of its own) with `body` as its markup, for the cross-origin cases. */
async function pageServer(body: string): Promise<{ url: string; server: Server }> {
  const server = createServer((_request, response) => {
    response.writeHead(200, { 'content-type': 'text/html; charset=utf-8' });
    response.end(`<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"></head><body>${body}</body></html>`);
  });
  await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
  const address = server.address();
  if (address === null || typeof address === 'string') throw new Error('no port');
  return { url: `http://127.0.0.1:${address.port}/`, server };
}

test('the course page runs two independent elements under a strict CSP', async ({ page }) => {
  await page.goto(`${CSP_URL}examples/course-page.html`);
  await elementReady(page, 'neck');
  await elementReady(page, 'cannon');
  // Each steps on its own: stepping one leaves the other's clock where it was.
  const times = await page.evaluate(async () => {
    const [neck, cannon] = ['neck', 'cannon'].map((id) => document.getElementById(id) as unknown as Sim);
    neck.pause();
    cannon.pause();
    const before = [neck.state().time, cannon.state().time];
    await neck.step(25);
    return { before, after: [neck.state().time, cannon.state().time], dt: neck.state().dt };
  });
  expect(times.after[0] - times.before[0]).toBeCloseTo(25 * times.dt, 9);
  expect(times.after[1]).toBe(times.before[1]);
  // Both render a scene (not a blank canvas).
  for (const id of ['neck', 'cannon']) {
    const image = PNG.sync.read(await page.locator(`#${id} #view`).screenshot());
    expect(luminanceSpread(image), id).toBeGreaterThan(5);
  }
  // The cannon's ball events reach its own listeners as DOM events, and not the neck's.
  const heard = await page.evaluate(async () => {
    const [neck, cannon] = ['neck', 'cannon'].map((id) => document.getElementById(id) as unknown as Sim & { fireCannon(o?: object): void });
    const got: Record<string, string[]> = { neck: [], cannon: [] };
    for (const kind of ['contact', 'miss']) {
      neck.addEventListener(kind, () => got.neck.push(kind));
      cannon.addEventListener(kind, () => got.cannon.push(kind));
    }
    cannon.fireCannon();
    for (let i = 0; i < 40 && got.cannon.length === 0; i++) await cannon.step(50);
    return got;
  });
  expect(heard.cannon.length).toBeGreaterThan(0);
  expect(heard.neck).toEqual([]);
  // The retina panel is shown where `panels="retina"` asks for it, not where `panels="none"` does.
  await expect(page.locator('#cannon #retina-panels')).toBeVisible();
  await expect(page.locator('#neck #retina-panels')).toBeHidden();
  // A shortcut acts on the focused element only: Space resumes the neck's, not the cannon's.
  await page.locator('#neck #view').focus();
  await page.keyboard.press('Space');
  const paused = await page.evaluate(() => ['neck', 'cannon'].map((id) => (document.getElementById(id) as unknown as Sim).state().paused));
  expect(paused).toEqual([false, true]);
});

test('an element scrolled out of view stops stepping and goes on when back', async ({ page }) => {
  await page.setViewportSize({ width: 1000, height: 700 });
  await page.goto(`${CSP_URL}examples/course-page.html`);
  await elementReady(page, 'neck');
  const clock = () => page.evaluate(() => (document.getElementById('neck') as unknown as Sim).state().time);
  await page.locator('#neck').scrollIntoViewIfNeeded();
  const t0 = await clock();
  await expect.poll(clock, { timeout: 20_000 }).toBeGreaterThan(t0);
  await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
  // The observer's callback comes after a frame, and a frame of the other element (software
  // WebGPU, under load) can take long — longer than a short window: wait until the clock holds
  // still for a whole second, then that it stays.
  const still = async () => {
    const before = await clock();
    await page.waitForTimeout(1_000);
    return (await clock()) - before;
  };
  await expect.poll(still, { timeout: 15_000, intervals: [0] }).toBe(0);
  const away = await clock();
  await page.waitForTimeout(1_500);
  expect(await clock()).toBe(away);
  await page.locator('#neck').scrollIntoViewIfNeeded();
  await expect.poll(clock, { timeout: 20_000 }).toBeGreaterThan(away);
});

test('a bad attribute is named and the default used; reduced motion means no autoplay', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await page.goto(`${CSP_URL}examples/course-page.html`);
  await elementReady(page, 'neck');
  const state = await page.evaluate(async () => {
    const sim = document.createElement('homunculus-sim') as unknown as Sim;
    sim.id = 'bad';
    sim.setAttribute('scene', 'nowhere');
    sim.setAttribute('speed', 'fast');
    sim.setAttribute('autoplay', '');
    document.querySelector('main')!.append(sim);
    await sim.ready;
    return sim.state();
  });
  expect(state.warnings).toContain(
    'Unknown scene "nowhere" in the <homunculus-sim> attributes (expected one of: default, arm-without-muscles, muscle-deactivation, ball-tracking, reach, cannon); using "default".',
  );
  expect(state.warnings.some((w) => w.startsWith('Bad speed "fast" in the <homunculus-sim> attributes'))).toBe(true);
  await expect(page.locator('#bad #status')).toContainText('Unknown scene "nowhere"');
  expect(state.paused).toBe(true); // autoplay asked for, but the reader prefers reduced motion
  const neck = await page.evaluate(() => (document.getElementById('neck') as unknown as Sim).state().paused);
  expect(neck).toBe(true);
  // A changed attribute restarts the element with it.
  const restarted = await page.evaluate(async () => {
    const sim = document.getElementById('bad') as unknown as Omit<Sim, 'state'> & { state(): { scene: string; warnings: string[] } };
    sim.setAttribute('scene', 'reach');
    sim.removeAttribute('speed');
    await sim.ready;
    return { scene: sim.state().scene, warnings: sim.state().warnings };
  });
  expect(restarted).toEqual({ scene: 'reach', warnings: [] });
});

test('the element runs from a page on another origin than its assets', async ({ page }) => {
  const { url, server } = await pageServer(
    `<script type="module" src="${DIST_URL}homunculus-sim.js"></script><homunculus-sim id="far" scene="reach" controller="oracle" style="height:300px"></homunculus-sim>`,
  );
  const origins = new Set<string>();
  page.on('request', (request) => origins.add(new URL(request.url()).origin));
  try {
    await page.goto(url);
    await elementReady(page, 'far');
    const moved = await page.evaluate(async () => {
      const sim = document.getElementById('far') as unknown as Omit<Sim, 'state'> & { state(): { models: { state: string }; time: number } };
      sim.pause();
      const t = sim.state().time;
      await sim.step(10);
      return { dt: sim.state().time - t, models: sim.state().models.state };
    });
    expect(moved.dt).toBeGreaterThan(0);
    expect(moved.models).toBe('ready'); // the networks came from the module's origin
    // Every request went to the page's origin or the element's asset origin.
    expect([...origins].sort()).toEqual([new URL(url).origin, new URL(DIST_URL).origin].sort());
  } finally {
    server.close();
  }
});

test('the iframe page answers postMessage from a listed origin, names bad parameters, ignores others', async ({ page }) => {
  const { url, server } = await pageServer('<p>parent</p>');
  const parent = url.replace(/\/$/, '');
  try {
    await page.goto(url);
    const call = (frame: string, message: object, timeoutMs = 60_000) =>
      page.evaluate(
        ({ frame, message, timeoutMs }) =>
          new Promise((resolve) => {
            const target = (document.getElementById(frame) as HTMLIFrameElement).contentWindow!;
            const id = Math.random();
            const timer = setTimeout(() => resolve('no answer'), timeoutMs);
            window.addEventListener('message', (event) => {
              if (event.source === target && event.data?.homunculus === 1 && event.data.id === id) {
                clearTimeout(timer);
                resolve(event.data);
              }
            });
            target.postMessage({ homunculus: 1, id, ...message }, '*');
          }),
        { frame, message, timeoutMs },
      );
    // The frames' module scripts run before their load events, so a message after them is heard.
    await page.evaluate(
      ({ listed, unlisted }) =>
        Promise.all(
          [['listed', listed], ['unlisted', unlisted]].map(
            ([id, src]) =>
              new Promise((loaded) => {
                const frame = document.createElement('iframe');
                frame.id = id;
                frame.src = src;
                frame.style.cssText = 'width:640px;height:360px';
                frame.addEventListener('load', loaded, { once: true });
                document.body.append(frame);
              }),
          ),
        ),
      {
        listed: `${CSP_URL}embed.html?scene=cannon&controller=oracle&panels=nonsense&origins=${encodeURIComponent(parent)}`,
        unlisted: `${DIST_URL}embed.html?scene=reach`,
      },
    );
    expect(await call('listed', { method: 'ready' })).toMatchObject({ result: null });
    const state = (await call('listed', { method: 'state' })) as { result: { scene: string; controller: string; warnings: string[] } };
    expect(state.result.scene).toBe('cannon');
    expect(state.result.warnings.some((w) => w.startsWith('Bad panels "nonsense" in the URL'))).toBe(true);
    expect(await call('listed', { method: 'step', args: [5] })).toMatchObject({ result: null });
    expect(await call('listed', { method: 'setController', args: ['bogus'] })).toMatchObject({ error: expect.stringContaining("'bogus'") });
    expect(await call('listed', { method: 'teleport' })).toMatchObject({ error: "unknown method 'teleport' (the page API's methods, docs/api.md, and ready, subscribe)" });
    expect(await call('unlisted', { method: 'state' }, 3_000)).toBe('no answer');
    // Events: subscribed to, they come as messages.
    expect(await call('listed', { method: 'subscribe', args: ['miss'] })).toMatchObject({ result: true });
    expect(await call('listed', { method: 'subscribe', args: ['hit'] })).toMatchObject({ error: expect.stringContaining('unknown event "hit"') });
    const event = await page.evaluate(
      () =>
        new Promise((resolve) => {
          const target = (document.getElementById('listed') as HTMLIFrameElement).contentWindow!;
          window.addEventListener('message', (e) => e.data?.event !== undefined && resolve(e.data));
          target.postMessage({ homunculus: 1, id: 'fire', method: 'throwBall', args: [{ from: [0, 1.2, 3], velocity: [0, 0, 20], radius: 0.1 }] }, '*');
          target.postMessage({ homunculus: 1, id: 'run', method: 'step', args: [3500] }, '*'); // past MAX_SHOT_TIME (3 s): a miss by then at the latest
        }),
    );
    expect(event).toMatchObject({ homunculus: 1, event: 'miss', detail: { reason: expect.any(String) } });
  } finally {
    server.close();
  }
});
