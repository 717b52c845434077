/**
 * Heads-up display: simulated time (s), frames per second, the active renderer
 * ('webgpu' or 'webgl2'), the count of divergence resets (shown once there is one) and the
 * pause button's label. Updated once per frame from
 * the current state, so pausing from the page API or the keyboard shows up the same.
 */

/** FPS is averaged over windows of this length, ms (wall clock: display only). */
const FPS_WINDOW_MS = 500;

export interface HudElements {
  time: HTMLElement;
  fps: HTMLElement;
  renderer: HTMLElement;
  /** The divergence-reset counter (hidden while 0). */
  resets: HTMLElement;
  pauseButton: HTMLButtonElement;
}

export class Hud {
  private windowStartMs: number | null = null;
  private framesInWindow = 0;
  private shownPaused: boolean | null = null;
  private shownResets = 0;

  constructor(private readonly elements: HudElements) {}

  /** Show the backend that actually draws. */
  setRenderer(backend: 'webgpu' | 'webgl2'): void {
    this.elements.renderer.textContent = backend;
    this.elements.renderer.dataset.renderer = backend;
  }

  /** Per-frame update. `nowMs`: frame timestamp; `simTime`: simulated s; `resets`: divergence resets so far. */
  update(nowMs: number, simTime: number, paused: boolean, resets: number): void {
    this.elements.time.textContent = `t = ${simTime.toFixed(3)} s`;
    this.countFrame(nowMs);
    if (resets !== this.shownResets) {
      this.shownResets = resets;
      this.elements.resets.textContent = `${resets} reset${resets === 1 ? '' : 's'}`;
      this.elements.resets.hidden = resets === 0;
    }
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
