/**
 * One panel per eye, in a 2-D canvas overlay (so it works on WebGPU and WebGL2 alike): the
 * retina on the left (each photoreceptor a dot at its retinal position, coloured by its ONV
 * response) and the 40 × 90 retino-cortical map on the right (rows = rings, fovea at the
 * top; columns = angles), as in thesis Figs. 4.8–4.10 and 5.22.
 *
 * Rendering an ONV is a CPU raycast (a few ms per eye), so the panels refresh only every
 * REFRESH_EVERY_FRAMES frames, and only when simulated time moved since the last refresh —
 * or at once when forced (the page API after step() or setBall()).
 */
import { EYE_NAMES, simConstants, type EyeName, type Simulation } from '../sim/simulation';
import { corticalImage, drawRetina, retinaDots, type RetinaDots } from './retina_drawing';

/** Retina disc diameter, px. */
export const RETINA_SIZE = 112;
/** Cortical map magnification: each map cell is MAP_SCALE × MAP_SCALE px. */
export const MAP_SCALE = 2;
const GAP = 8;
/** Panel canvas height, px (the width: the retina, a gap, the map, `panelWidth`). */
export const PANEL_HEIGHT = RETINA_SIZE;

/** Panel canvas width, px, for a map of `angles` columns: the retina, a gap, the map. */
export function panelWidth(angles: number): number {
  return RETINA_SIZE + GAP + angles * MAP_SCALE;
}
/** Refresh the panels at most every this many frames. */
export const REFRESH_EVERY_FRAMES = 4;

interface Panel {
  eye: EyeName;
  canvas: HTMLCanvasElement;
  context: CanvasRenderingContext2D;
  dots: RetinaDots;
}

export class RetinaPanels {
  private readonly panels: Panel[];
  private readonly mapCanvas: HTMLCanvasElement;
  private readonly mapContext: CanvasRenderingContext2D;
  private readonly mapImage: ImageData;
  /** The retina's photoreceptor rings and angles (the sim's RETINA_RINGS, RETINA_ANGLES). */
  private readonly rings: number;
  private readonly angles: number;
  private readonly width: number;
  private frames = 0;
  private drawnAt: number | null = null;
  /** How many times the panels were redrawn (for tests and the page API). */
  refreshes = 0;

  constructor(
    private readonly container: HTMLElement,
    sim: Simulation,
  ) {
    const { RETINA_RINGS: rings, RETINA_ANGLES: angles } = simConstants();
    [this.rings, this.angles, this.width] = [rings, angles, panelWidth(angles)];
    this.mapCanvas = document.createElement('canvas');
    this.mapCanvas.width = angles;
    this.mapCanvas.height = rings;
    this.mapContext = context2d(this.mapCanvas);
    this.mapImage = this.mapContext.createImageData(angles, rings);
    this.panels = EYE_NAMES.map((eye) => {
      const figure = document.createElement('figure');
      figure.className = 'retina-panel';
      const caption = document.createElement('figcaption');
      caption.textContent = `${eye} eye — retina · retino-cortical map (rings × angles)`;
      const canvas = document.createElement('canvas');
      canvas.id = `retina-${eye}`;
      canvas.width = this.width;
      canvas.height = PANEL_HEIGHT;
      canvas.setAttribute('role', 'img');
      canvas.setAttribute('aria-label', `What the ${eye} eye sees: its retina and its retino-cortical map`);
      figure.append(caption, canvas);
      container.append(figure);
      return { eye, canvas, context: context2d(canvas), dots: retinaDots(sim.retinaLayout(eye), RETINA_SIZE) };
    });
  }

  get visible(): boolean {
    return !this.container.hidden;
  }
  set visible(shown: boolean) {
    this.container.hidden = !shown;
    if (!shown) this.drawnAt = null; // redraw when shown again
  }

  /** Call once per frame; redraws when due (see the module comment) or when `force`d. */
  sync(sim: Simulation, force = false): void {
    this.frames++;
    if (!this.visible) return;
    const due = this.frames % REFRESH_EVERY_FRAMES === 0 && sim.time !== this.drawnAt;
    if (!(force || due || this.drawnAt === null)) return;
    for (const panel of this.panels) this.draw(panel, sim.onv(panel.eye));
    this.drawnAt = sim.time;
    this.refreshes++;
  }

  private draw(panel: Panel, onv: Float32Array): void {
    const { context } = panel;
    const { rings, angles } = this;
    context.clearRect(0, 0, this.width, PANEL_HEIGHT);
    drawRetina(context, panel.dots, onv, RETINA_SIZE);
    corticalImage(onv, rings, angles, this.mapImage.data);
    this.mapContext.putImageData(this.mapImage, 0, 0);
    context.imageSmoothingEnabled = false;
    const top = (PANEL_HEIGHT - rings * MAP_SCALE) / 2;
    context.drawImage(this.mapCanvas, RETINA_SIZE + GAP, top, angles * MAP_SCALE, rings * MAP_SCALE);
  }
}

function context2d(canvas: HTMLCanvasElement): CanvasRenderingContext2D {
  // willReadFrequently keeps the canvas in CPU memory, drawn on the CPU: a panel is 3,600
  // dots per eye, and on a GPU-rasterised canvas each forced redraw (the page API draws
  // after every step() and setBall()) queues GPU raster work. On a software GPU
  // (SwiftShader) that queue outran the page — 2 frames/s — and a closed page's backlog
  // held up the next page in the same browser for 10–25 s (an e2e flake).
  const context = canvas.getContext('2d', { willReadFrequently: true });
  if (!context) throw new Error('This browser cannot draw 2-D canvases (needed for the retina panels)');
  return context;
}
