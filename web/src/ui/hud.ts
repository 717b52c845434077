/**
 * Heads-up display: simulated time (s), frames per second, the active renderer
 * ('webgpu' or 'webgl2') and the pause button's label. Updated once per frame from
 * the current state, so pausing from the page API or the keyboard shows up the same.
 */

/** FPS is averaged over windows of this length, ms (wall clock: display only). */
const FPS_WINDOW_MS = 500;

export interface HudElements {
  time: HTMLElement;
  fps: HTMLElement;
  renderer: HTMLElement;
  pauseButton: HTMLButtonElement;
}

export class Hud {
  private windowStartMs: number | null = null;
  private framesInWindow = 0;
  private shownPaused: boolean | null = null;

  constructor(private readonly elements: HudElements) {}

  /** Show the backend that actually draws. */
  setRenderer(backend: 'webgpu' | 'webgl2'): void {
    this.elements.renderer.textContent = backend;
    this.elements.renderer.dataset.renderer = backend;
  }

  /** Per-frame update. `nowMs`: frame timestamp; `simTime`: simulated s. */
  update(nowMs: number, simTime: number, paused: boolean): void {
    this.elements.time.textContent = `t = ${simTime.toFixed(3)} s`;
    this.countFrame(nowMs);
    if (paused !== this.shownPaused) {
      this.shownPaused = paused;
      this.elements.pauseButton.textContent = paused ? 'Resume' : 'Pause';
      this.elements.pauseButton.setAttribute('aria-pressed', String(paused));
    }
  }

  private countFrame(nowMs: number): void {
    if (this.windowStartMs === null) {
      this.windowStartMs = nowMs;
      return;
    }
    this.framesInWindow++;
    const elapsed = nowMs - this.windowStartMs;
    if (elapsed >= FPS_WINDOW_MS) {
      this.elements.fps.textContent = `${Math.round((this.framesInWindow * 1000) / elapsed)} fps`;
      this.windowStartMs = nowMs;
      this.framesInWindow = 0;
    }
  }
}
