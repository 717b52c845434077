/**
 * Shared e2e helpers: a `test` that fails on any console error or uncaught page
 * exception, app loading, and screenshot statistics (decoded with pngjs).
 */
import { test as base, expect, type Page, type TestInfo } from '@playwright/test';
import { PNG } from 'pngjs';
import type { HomunculusState } from '../../web/src/app/page_api';
import type { BallEvent } from '../../web/src/sim/simulation';

export { expect };

export const test = base.extend<{ pageErrors: string[] }>({
  pageErrors: [
    async ({ page }, use) => {
      const errors: string[] = [];
      page.on('console', (message) => {
        if (message.type() === 'error') errors.push(`console.error: ${message.text()}`);
      });
      page.on('pageerror', (error) => errors.push(`uncaught: ${error.message}`));
      page.on('response', (response) => {
        if (response.status() >= 400) errors.push(`HTTP ${response.status()}: ${response.url()}`);
      });
      await use(errors);
      expect(errors, 'console errors, uncaught exceptions or failed requests').toEqual([]);
    },
    { auto: true },
  ],
});

/** The backend a project must end up with: the project is named after it. */
export function expectedRenderer(testInfo: TestInfo): 'webgpu' | 'webgl2' {
  const name = testInfo.project.name;
  if (name !== 'webgpu' && name !== 'webgl2') throw new Error(`unexpected project ${name}`);
  return name;
}

/** Open the app at `url` and wait for `homunculus.ready`. */
export async function openApp(page: Page, url = './'): Promise<void> {
  await page.goto(url);
  await page.evaluate(() => window.homunculus.ready);
}

/**
 * Runs each call in the page, in order, and returns the message of the Error it throws
 * ('no error' when it returns): for checking that bad input is rejected by name.
 */
export async function thrownMessages(page: Page, calls: Array<() => unknown>): Promise<string[]> {
  const messages: string[] = [];
  for (const call of calls) {
    messages.push(await page.evaluate(call).then(() => 'no error', (error: Error) => error.message));
  }
  return messages;
}

declare global {
  interface Window {
    /** The 'contact' and 'miss' events since the last `recordBallEvents` or clear. */
    ballEvents: BallEvent[];
  }
}

/** Collect the page's 'contact' and 'miss' events into window.ballEvents (emptied here). */
export async function recordBallEvents(page: Page): Promise<void> {
  await page.evaluate(() => {
    window.ballEvents = [];
    for (const kind of ['contact', 'miss']) window.homunculus.on(kind, (e) => window.ballEvents.push(e as BallEvent));
  });
}

export function state(page: Page): Promise<HomunculusState> {
  return page.evaluate(() => window.homunculus.state());
}

/** Decoded screenshot of the 3D canvas. */
export async function canvasImage(page: Page): Promise<PNG> {
  return PNG.sync.read(await page.locator('#view').screenshot());
}

/** Standard deviation of luminance (0…255) over all pixels: ~0 for a blank canvas. */
export function luminanceSpread(image: PNG): number {
  let sum = 0;
  let sumSquares = 0;
  const pixels = image.width * image.height;
  for (let i = 0; i < image.data.length; i += 4) {
    const y = 0.2126 * image.data[i] + 0.7152 * image.data[i + 1] + 0.0722 * image.data[i + 2];
    sum += y;
    sumSquares += y * y;
  }
  const mean = sum / pixels;
  return Math.sqrt(Math.max(0, sumSquares / pixels - mean * mean));
}

/** Fraction of pixels whose colour differs by more than `tolerance` (0…255) in any channel. */
export function changedFraction(a: PNG, b: PNG, tolerance = 24): number {
  if (a.width !== b.width || a.height !== b.height) throw new Error('screenshots differ in size');
  let changed = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (
      Math.abs(a.data[i] - b.data[i]) > tolerance ||
      Math.abs(a.data[i + 1] - b.data[i + 1]) > tolerance ||
      Math.abs(a.data[i + 2] - b.data[i + 2]) > tolerance
    ) {
      changed++;
    }
  }
  return changed / (a.width * a.height);
}

/** A blank or single-colour canvas has a spread near 0; the floor, stool and body give far more. */
export const MIN_LUMINANCE_SPREAD = 8;
