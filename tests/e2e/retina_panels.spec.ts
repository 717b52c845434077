//! The retina panels (thesis Figs. 4.8–4.10, 5.22): one 2-D canvas per eye with the retina
//! (photoreceptor dots coloured by the ONV) and the 40 × 90 retino-cortical map, drawn on
//! both WebGPU and WebGL2. Moving the ball — by the scene's timeline or by setBall() — changes
//! the map; a bad ball position is named and the simulation keeps running.
import type { Page } from '@playwright/test';
import { expect, openApp, state, test, thrownMessages } from './fixtures';

interface PanelPixels {
  /** Luminance standard deviation (0…255) over the retina disc and over the map. */
  retinaSpread: number;
  mapSpread: number;
  /** The map's RGBA bytes. */
  map: number[];
}

/** Read both eyes' panel canvases: [left, right]. Layout constants from ui/retina_panels.ts. */
function panelPixels(page: Page): Promise<PanelPixels[]> {
  return page.evaluate(() => {
    const spread = (data: Uint8ClampedArray) => {
      let sum = 0;
      let squares = 0;
      const n = data.length / 4;
      for (let i = 0; i < data.length; i += 4) {
        const y = 0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2];
        sum += y;
        squares += y * y;
      }
      return Math.sqrt(Math.max(0, squares / n - (sum / n) ** 2));
    };
    return ['left', 'right'].map((eye) => {
      const canvas = document.getElementById(`retina-${eye}`) as HTMLCanvasElement;
      const context = canvas.getContext('2d')!;
      const size = canvas.height; // the retina disc is height × height at the left
      const retina = context.getImageData(size / 4, size / 4, size / 2, size / 2).data;
      const mapWidth = 180;
      const map = context.getImageData(canvas.width - mapWidth, (size - 80) / 2, mapWidth, 80).data;
      return { retinaSpread: spread(retina), mapSpread: spread(map), map: Array.from(map) };
    });
  });
}

function changedFraction(a: number[], b: number[], tolerance = 24): number {
  let changed = 0;
  for (let i = 0; i < a.length; i += 4) {
    if (Math.abs(a[i] - b[i]) > tolerance || Math.abs(a[i + 1] - b[i + 1]) > tolerance || Math.abs(a[i + 2] - b[i + 2]) > tolerance) {
      changed++;
    }
  }
  return changed / (a.length / 4);
}

test('both panels are drawn, and the moving ball changes the cortical maps', async ({ page }) => {
  await openApp(page, './?scene=ball-tracking');
  await page.evaluate(() => {
    window.homunculus.pause();
    window.homunculus.reset();
  });
  await expect(page.locator('#retina-panels')).toBeVisible();
  const start = await panelPixels(page);
  for (const [eye, panel] of start.entries()) {
    expect(panel.retinaSpread, `retina ${eye}`).toBeGreaterThan(8);
    expect(panel.mapSpread, `map ${eye}`).toBeGreaterThan(8);
  }

  // The scene's timeline carries the ball across the field of view…
  await page.evaluate(() => window.homunculus.step(2000));
  const drifted = await panelPixels(page);
  expect(changedFraction(start[0].map, drifted[0].map), 'left map after 2 s').toBeGreaterThan(0.005);

  // …and so does setBall: from the fovea (straight ahead) to the upper left periphery.
  await page.evaluate(() => window.homunculus.setBall([0, 1.255, 1.2]));
  const ahead = await panelPixels(page);
  await page.evaluate(() => window.homunculus.setBall([0.6, 1.6, 0.9]));
  expect((await state(page)).ball.pos).toEqual([0.6, 1.6, 0.9]);
  const moved = await panelPixels(page);
  expect(changedFraction(ahead[0].map, moved[0].map), 'left map').toBeGreaterThan(0.02);
  expect(changedFraction(ahead[1].map, moved[1].map), 'right map').toBeGreaterThan(0.02);
});

test('a bad ball is named and kept out; y toggles the rays; panels can be hidden', async ({ page }) => {
  await openApp(page, './?scene=ball-tracking');
  await page.evaluate(() => window.homunculus.pause());
  const before = await state(page);
  const messages = await thrownMessages(page, [
    () => window.homunculus.setBall([0, Number.NaN, 1]),
    () => window.homunculus.setBall([0, 1, 1], [0, 0, 0], -2),
    () => window.homunculus.setEyeAngles('middle', 0, 0),
  ]);
  expect(messages[0]).toContain('ball position');
  expect(messages[0]).toContain('[0, NaN, 1]');
  expect(messages[1]).toContain('-2');
  expect(messages[2]).toContain("'middle'");
  expect((await state(page)).ball).toEqual(before.ball);

  await page.locator('#view').focus();
  expect(before.display.photoreceptorRays).toBe(true);
  await page.keyboard.press('y');
  expect((await state(page)).display.photoreceptorRays).toBe(false);
  await page.evaluate(() => window.homunculus.setDisplay({ retinaPanels: false }));
  await expect(page.locator('#retina-panels')).toBeHidden();

  await page.evaluate(() => window.homunculus.resume());
  await expect.poll(async () => (await state(page)).time).toBeGreaterThan(before.time);
  expect((await state(page)).warnings).toEqual([]);
});
