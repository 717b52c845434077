//! The first minute in the page: at 1280×720, 1400×900, 1920×1080 (and, for each kind of view, a 390×844 phone) the
//! human is framed inside the canvas and no panel covers it (the panels' rectangles against
//! its projected box; a failure leaves a screenshot in the test's output folder); a mouse drag and a touch
//! drag each throw a ball toward the human (a flick harder than a slow drag) and the throwing
//! hint goes for good; the ? overlay lists the keys and Escape closes it; every control has
//! a name and text passes WCAG AA contrast; a lost graphics device leaves a canvas that draws
//! again while the simulation goes on.
import type { Page, TestInfo } from '@playwright/test';
import { canvasImage, changedFraction, expect, expectedRenderer, luminanceSpread, MIN_LUMINANCE_SPREAD, openApp, state, test } from './fixtures';

const DESKTOP_SIZES = [
  [1280, 720],
  [1400, 900],
  [1920, 1080],
] as const;
const PHONE = [390, 844] as const;
/** The scenes each backend checks: all of them on WebGL2, two on WebGPU (the layout does not depend on the backend). */
const SCENES = { webgl2: ['default', 'arm-without-muscles', 'muscle-deactivation', 'ball-tracking', 'reach', 'cannon'], webgpu: ['cannon', 'reach'] };
/**
 * The scenes also loaded on a phone: one of each kind of view (the plain one, the reach with
 * its target, the cannon's over-the-shoulder one for an upright canvas); a page load on a
 * software rasteriser costs about ten seconds.
 */
const PHONE_SCENES = ['default', 'reach', 'cannon'];
/** The human's drawn box must fill at least this share of the canvas height: framed as the subject, not a speck. */
const MIN_HEIGHT_SHARE = 0.2;
const CHEST = [0, 0.95, 0.15] as const;

type Rect = { left: number; top: number; right: number; bottom: number };

/** The human's box on the page (CSS px) and the rectangles of every visible panel. */
async function layout(page: Page): Promise<{ human: Rect | null; canvas: Rect; panels: { name: string; rect: Rect }[] }> {
  return page.evaluate(() => {
    const rect = (e: Element) => {
      const r = e.getBoundingClientRect();
      return { left: r.left, top: r.top, right: r.right, bottom: r.bottom };
    };
    const canvas = rect(document.getElementById('view')!);
    const box = window.homunculus.humanOnCanvas();
    const human = box && { left: box.left + canvas.left, right: box.right + canvas.left, top: box.top + canvas.top, bottom: box.bottom + canvas.top };
    const selectors = '#dock-left > *, #dock-right > *, #bottom-band > *, #help';
    const panels = [...document.querySelectorAll(selectors)]
      .filter((e) => e.checkVisibility() && e.getBoundingClientRect().width > 0 && e.getBoundingClientRect().height > 0)
      .map((e) => {
        // What shows of a docked panel: its box clipped to its dock's (a dock scrolls when full).
        const own = rect(e);
        const dock = e.parentElement?.classList.contains('dock') ? rect(e.parentElement) : null;
        const shown = dock ? { left: Math.max(own.left, dock.left), top: Math.max(own.top, dock.top), right: Math.min(own.right, dock.right), bottom: Math.min(own.bottom, dock.bottom) } : own;
        return { name: e.id || (e as HTMLElement).dataset.panel || e.className, rect: shown };
      })
      .filter((p) => p.rect.right > p.rect.left && p.rect.bottom > p.rect.top);
    return { human, canvas, panels };
  });
}

/** What is wrong with the layout now, or '' (polled: the camera frames on the next animation frame). */
async function layoutProblems(page: Page): Promise<string> {
  const { human, canvas, panels } = await layout(page);
  if (human === null) return 'the human is partly behind the camera';
  const problems: string[] = [];
  if (human.left < canvas.left || human.right > canvas.right || human.top < canvas.top || human.bottom > canvas.bottom) problems.push(`the human ${JSON.stringify(human)} leaves the canvas ${JSON.stringify(canvas)}`);
  if (human.bottom - human.top < MIN_HEIGHT_SHARE * (canvas.bottom - canvas.top)) problems.push(`the human is only ${Math.round(human.bottom - human.top)} px tall`);
  const overlaps = (a: Rect, b: Rect) => a.left < b.right - 0.5 && b.left < a.right - 0.5 && a.top < b.bottom - 0.5 && b.top < a.bottom - 0.5;
  for (const panel of panels) if (overlaps(panel.rect, human)) problems.push(`${panel.name} covers the human`);
  for (let i = 0; i < panels.length; i++) for (let j = i + 1; j < panels.length; j++) if (overlaps(panels[i].rect, panels[j].rect)) problems.push(`${panels[i].name} overlaps ${panels[j].name}`);
  return problems.join('; ');
}

/** Polls until the layout is right; on a failure the page's screenshot goes to the test's output folder. */
async function expectFramed(page: Page, testInfo: TestInfo, label: string): Promise<void> {
  try {
    await expect.poll(() => layoutProblems(page), { message: label, timeout: 20_000 }).toBe('');
  } catch (error) {
    await page.screenshot({ path: testInfo.outputPath(`${label}.png`) });
    throw error;
  }
}

for (const project of ['webgl2', 'webgpu'] as const) {
  test(`every scene frames the human, uncovered, at three desktop sizes, and on a phone (${project})`, async ({ page }, testInfo) => {
    test.skip(expectedRenderer(testInfo) !== project, `the ${project} project checks its own list`);
    test.setTimeout(SCENES[project].length * 90_000); // up to two page loads and four layouts a scene, on a software rasteriser
    for (const scene of SCENES[project]) {
      await page.setViewportSize({ width: DESKTOP_SIZES[0][0], height: DESKTOP_SIZES[0][1] });
      await openApp(page, `./?scene=${scene}`);
      for (const [width, height] of DESKTOP_SIZES) {
        await page.setViewportSize({ width, height }); // the view adapts: the camera frames again
        await expectFramed(page, testInfo, `${scene}-${width}x${height}`);
      }
      // A phone loads narrow: the panels start collapsed and the docks stack above the view.
      if (!PHONE_SCENES.includes(scene)) continue;
      await page.setViewportSize({ width: PHONE[0], height: PHONE[1] });
      await openApp(page, `./?scene=${scene}`);
      await expectFramed(page, testInfo, `${scene}-${PHONE[0]}x${PHONE[1]}`);
    }
  });
}

test('panels collapse, the state survives a reload, and a turned view comes back with Frame', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await openApp(page, './?scene=ball-tracking');
  const retina = page.locator('section.panel[data-panel="retina"]');
  const header = retina.locator('.panel-header');
  await expect(header).toHaveAttribute('aria-expanded', 'true');
  await header.click();
  await expect(header).toHaveAttribute('aria-expanded', 'false');
  await expect(page.locator('#retina-panels')).toBeHidden();
  await page.reload();
  await page.evaluate(() => window.homunculus.ready);
  await expect(page.locator('section.panel[data-panel="retina"] .panel-header')).toHaveAttribute('aria-expanded', 'false');
  expect(await layoutProblems(page)).toBe('');

  // Turning the view by hand (here: the page API) stops the framing; F brings the human back.
  await page.evaluate(() => window.homunculus.setView([4, 0.5, 4], [3, 0.5, 6]));
  expect(await layoutProblems(page)).not.toBe('');
  await page.locator('#view').focus();
  await page.keyboard.press('f');
  await expect.poll(() => layoutProblems(page), { timeout: 20_000 }).toBe('');
});

/**
 * Drag with the mouse on the canvas from `from` to `to` (canvas px) in `steps` moves `gapMs`
 * apart on the event clock, released 1 ms after the last move. The events go through CDP with
 * their timestamps, so the release speed the page measures is the one asked for however slowly
 * a loaded machine delivers them.
 */
async function mouseDrag(page: Page, from: readonly number[], to: readonly number[], steps: number, gapMs: number): Promise<void> {
  const box = (await page.locator('#view').boundingBox())!;
  const cdp = await page.context().newCDPSession(page);
  const t0 = Date.now() / 1000;
  const at = (k: number) => ({ x: box.x + from[0] + ((to[0] - from[0]) * k) / steps, y: box.y + from[1] + ((to[1] - from[1]) * k) / steps });
  const send = (type: 'mouseMoved' | 'mousePressed' | 'mouseReleased', k: number, time: number, buttons: number) =>
    cdp.send('Input.dispatchMouseEvent', { type, ...at(k), button: 'left', buttons, clickCount: 1, timestamp: t0 + time / 1000 });
  await send('mouseMoved', 0, 0, 0);
  await send('mousePressed', 0, 1, 1);
  for (let k = 1; k <= steps; k++) await send('mouseMoved', k, 1 + gapMs * k, 1);
  await send('mouseReleased', steps, 2 + gapMs * steps, 0);
  await cdp.detach();
}

/** How close (m) the ball's free flight from its state now comes to the chest (gravity 9.81 m/s², sampled finely). */
function missDistance(ball: { pos: number[]; vel: number[] }): number {
  let best = Infinity;
  for (let t = 0; t < 3; t += 1e-3) {
    const p = [ball.pos[0] + ball.vel[0] * t, ball.pos[1] + ball.vel[1] * t - 0.5 * 9.81 * t * t, ball.pos[2] + ball.vel[2] * t];
    best = Math.min(best, Math.hypot(p[0] - CHEST[0], p[1] - CHEST[1], p[2] - CHEST[2]));
  }
  return best;
}
/** A release over the chest's pixel throws through the chest, up to the pointer's last few px. */
const MAX_MISS_M = 0.12;

test('in the cannon scene a plain drag throws toward the human; a flick throws harder; the hint goes', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await openApp(page, './?scene=cannon');
  await page.evaluate(() => {
    window.homunculus.pause();
    window.homunculus.setAutoFire(false);
  });
  const hint = page.locator('#hint');
  await expect(hint).toBeVisible();
  await expect(hint).toContainText('Drag from anywhere toward the human');
  // A fixed camera: the hint going away re-frames the view, which would move the chest's pixel.
  await page.evaluate(() => window.homunculus.setView([-2.2, 1.5, 1.2], [0, 0.9, 0.4]));
  const chest = (await page.evaluate((p) => window.homunculus.projectToCanvas(p), [...CHEST] as [number, number, number]))!;
  const start = [chest[0] + 220, chest[1] - 60];

  await mouseDrag(page, start, chest, 10, 30); // about 760 px/s at release: about 7.5 m/s
  const slow = (await state(page)).ball;
  expect(missDistance(slow), 'thrown at the human').toBeLessThan(MAX_MISS_M);
  await expect(hint, 'the first throw dismisses the hint').toBeHidden();

  await mouseDrag(page, start, chest, 4, 5); // a flick: about 11,000 px/s, the fastest throw
  const fast = (await state(page)).ball;
  expect(missDistance(fast)).toBeLessThan(MAX_MISS_M);
  expect(Math.hypot(...fast.vel), 'a flick throws harder than a slow drag').toBeGreaterThan(Math.hypot(...slow.vel) + 2);

  await page.reload();
  await page.evaluate(() => window.homunculus.ready);
  await expect(page.locator('#hint'), 'dismissed for good').toBeHidden();
});

test('a one-finger touch drag throws the ball toward the human', async ({ browser }, testInfo) => {
  const context = await browser.newContext({ hasTouch: true, viewport: { width: 390, height: 844 }, baseURL: testInfo.project.use.baseURL });
  const page = await context.newPage();
  try {
    await openApp(page, './?scene=cannon');
    await page.evaluate(() => {
      window.homunculus.pause();
      window.homunculus.setAutoFire(false);
    });
    await expect(page.locator('#hint')).toContainText('Drag with one finger');
    const before = (await state(page)).ball;
    const chest = (await page.evaluate((p) => window.homunculus.projectToCanvas(p), [...CHEST] as [number, number, number]))!;
    const box = (await page.locator('#view').boundingBox())!;
    const client = await page.context().newCDPSession(page);
    const at = (x: number, y: number) => [{ x: box.x + x, y: box.y + y, id: 1 }];
    await client.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(chest[0] + 120, chest[1] + 150) });
    for (let k = 1; k <= 6; k++) {
      await page.waitForTimeout(20);
      await client.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(chest[0] + 120 - 20 * k, chest[1] + 150 - 25 * k) });
    }
    await client.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    const ball = (await state(page)).ball;
    expect(ball.pos, 'the ball was thrown').not.toEqual(before.pos);
    expect(missDistance(ball)).toBeLessThan(MAX_MISS_M);
  } finally {
    await context.close();
  }
});

test('the ? overlay lists the keys; every control is named and reachable; text passes AA contrast', async ({ page }) => {
  test.setTimeout(240_000); // forty Tab presses, each read back, on a software rasteriser under load
  await page.setViewportSize({ width: 1400, height: 900 });
  await openApp(page, './?scene=cannon');
  await page.locator('#view').focus();
  await page.keyboard.press('?');
  const help = page.locator('#help');
  await expect(help).toBeVisible();
  await expect(help).toContainText('frame the human');
  await expect(page.locator('#help-close')).toBeFocused();
  await page.keyboard.press('Escape');
  await expect(help).toBeHidden();
  await expect(page.locator('#view')).toBeFocused();

  // Every button, input and select has an accessible name (a button's text, an aria-label or a label).
  const unnamed = await page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('button, input, select')]
      .filter((e) => !(e.getAttribute('aria-label') || (e.tagName === 'BUTTON' && e.textContent?.trim()) || (e as HTMLInputElement).labels?.length))
      .map((e) => e.outerHTML.slice(0, 80)),
  );
  expect(unnamed).toEqual([]);

  // Tab reaches the toolbar, a panel header and the control panel's fields.
  const reached = new Set<string>();
  for (let k = 0; k < 40; k++) {
    await page.keyboard.press('Tab');
    reached.add(await page.evaluate(() => (document.activeElement?.id || document.activeElement?.getAttribute('aria-label') || document.activeElement?.className) ?? ''));
  }
  for (const id of ['pause', 'frame', 'help-button']) expect([...reached]).toContain(id);
  expect([...reached]).toContain('panel-header');
  expect([...reached]).toContain('controller');

  // WCAG AA: 4.5:1 for the text of every visible element of the panels and the help, against
  // its nearest opaque-ish background (a translucent one is laid over the page's background).
  const failures = await page.evaluate(() => {
    const parse = (c: string) => (c.match(/[\d.]+/g) ?? []).map(Number);
    const lum = ([r, g, b]: number[]) => {
      const f = (v: number) => ((v /= 255) <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
      return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
    };
    const background = (e: Element | null): number[] => {
      const layers: number[][] = [];
      for (let n = e; n; n = n.parentElement) {
        const c = parse(getComputedStyle(n).backgroundColor);
        const alpha = c.length > 3 ? c[3] : 1;
        if (alpha > 0) layers.push([c[0], c[1], c[2], alpha]);
        if (alpha >= 1) break;
      }
      let rgb = [223, 230, 238]; // the page and the 3-D view's sky
      for (const [r, g, b, a] of layers.reverse()) rgb = [r * a + rgb[0] * (1 - a), g * a + rgb[1] * (1 - a), b * a + rgb[2] * (1 - a)];
      return rgb;
    };
    const bad: string[] = [];
    for (const e of document.querySelectorAll('#overlay *, #help *')) {
      const own = [...e.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && n.textContent!.trim() !== '');
      if (!own || !(e as HTMLElement).checkVisibility()) continue;
      const fg = lum(parse(getComputedStyle(e).color));
      const bg = lum(background(e));
      const ratio = (Math.max(fg, bg) + 0.05) / (Math.min(fg, bg) + 0.05);
      if (ratio < 4.5) bad.push(`${e.tagName}.${e.className} "${e.textContent!.trim().slice(0, 30)}": ${ratio.toFixed(2)}`);
    }
    return bad;
  });
  expect(failures).toEqual([]);
});

test('a lost graphics device leaves a canvas that draws again, and the simulation goes on', async ({ page }, testInfo) => {
  await openApp(page, './?scene=cannon');
  const before = await state(page);
  expect(before.renderer).toBe(expectedRenderer(testInfo));
  await page.evaluate(() => window.homunculus.simulateDeviceLoss());
  const status = page.locator('#status');
  await expect(status).toContainText('The 3-D view stopped');
  await expect.poll(async () => (await state(page)).time, { timeout: 30_000 }).toBeGreaterThan(before.time + 0.5);
  // Drawn again: the canvas is not blank and changes from frame to frame as the shots fly.
  await expect
    .poll(
      async () => {
        const first = await canvasImage(page);
        await page.waitForTimeout(1000);
        const second = await canvasImage(page);
        return luminanceSpread(second) > MIN_LUMINANCE_SPREAD ? changedFraction(first, second) : 0;
      },
      { timeout: 45_000 },
    )
    .toBeGreaterThan(0.001);
  const after = await state(page);
  expect(after.renderer).toBe(before.renderer);
  expect(after.warnings.filter((w) => w.includes('The 3-D view stopped')), 'said once').toHaveLength(1);
  await expect(page.locator('#status .status-error')).toHaveCount(0);
});
