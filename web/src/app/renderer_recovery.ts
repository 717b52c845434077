/**
 * The 3-D view's renderer and its recovery from a lost device (a GPU reset, a driver update,
 * the GPU process killed): on a loss (render/renderer.ts watchLoss) the animation loop stops,
 * the simulation goes on stepped from plain animation frames without drawing, the status line
 * says so once, and a new renderer of the same backend is made on the same canvas (WebGL2 once
 * its context is restored; up to RETRIES tries) and handed to the stage; three.js uploads the
 * scene again on its first frame. If no renderer can be made, the page says so and goes on
 * stepping without a view.
 */
import type * as THREE from 'three/webgpu';
import { contextRestored, createRenderer, loseDevice, watchLoss, type ActiveBackend } from '../render/renderer';

/** Tries at a new renderer before giving up on the view. */
const RETRIES = 3;
/** Wait before the next try (ms, times the try's number): the GPU process may still be restarting. */
const RETRY_DELAY_MS = 300;

export interface RecoveryParts {
  canvas: HTMLCanvasElement;
  backend: ActiveBackend;
  /** The frame that steps and draws (the renderer's animation loop). */
  frame: (nowMs: number) => void;
  /** One frame's work without drawing, while there is no renderer. */
  stepOnly: (nowMs: number) => void;
  /** Give the stage the new renderer. */
  adopt: (renderer: THREE.WebGPURenderer) => void;
  warn: (message: string) => void;
  error: (error: Error) => void;
}

export class RendererRecovery {
  private stopWatching: () => void;
  private recovering = false;
  private running = false;
  private disposed = false;

  constructor(
    private current: THREE.WebGPURenderer,
    private readonly parts: RecoveryParts,
  ) {
    this.stopWatching = this.watch();
  }

  get renderer(): THREE.WebGPURenderer {
    return this.current;
  }

  /** Run the frame loop (drawing when a renderer is up, stepping only while recovering). */
  start(): void {
    if (this.disposed || this.running) return;
    this.running = true;
    if (!this.recovering) this.current.setAnimationLoop(this.parts.frame);
  }

  stop(): void {
    this.running = false;
    this.current.setAnimationLoop(null);
  }

  get isRunning(): boolean {
    return this.running;
  }

  /** Lose the device on purpose (the page API's simulateDeviceLoss). */
  loseDevice(): void {
    loseDevice(this.current);
  }

  dispose(): void {
    this.disposed = true;
    this.stop();
    this.stopWatching();
    this.current.dispose();
  }

  private watch(): () => void {
    return watchLoss(this.current, this.parts.canvas, (reason) => void this.recover(reason));
  }

  private readonly stepWithoutDrawing = (nowMs: number): void => {
    if (!this.recovering || this.disposed) return;
    if (this.running) this.parts.stepOnly(nowMs);
    requestAnimationFrame(this.stepWithoutDrawing);
  };

  private async recover(reason: string): Promise<void> {
    if (this.disposed || this.recovering) return;
    this.recovering = true;
    const { canvas, backend } = this.parts;
    this.current.setAnimationLoop(null);
    this.parts.warn(`The 3-D view stopped: ${reason}. Drawing it again with a new ${backend} renderer; the simulation goes on.`);
    requestAnimationFrame(this.stepWithoutDrawing);
    try {
      this.current.dispose();
    } catch {
      // a lost device may refuse to free what it no longer has
    }
    await contextRestored(canvas, backend);
    for (let attempt = 1; ; attempt++) {
      if (this.disposed) return;
      try {
        this.current = (await createRenderer(canvas, backend)).renderer;
        break;
      } catch (error) {
        if (attempt < RETRIES) {
          await new Promise((resolve) => setTimeout(resolve, RETRY_DELAY_MS * attempt));
          continue;
        }
        // Keep stepping without drawing: the page goes on, and says why the view is gone.
        this.parts.error(new Error(`The 3-D view could not be drawn again (${error instanceof Error ? error.message : String(error)}); the simulation goes on without it. Reload the page to see it.`));
        return;
      }
    }
    if (this.disposed) {
      this.current.dispose();
      return;
    }
    this.parts.adopt(this.current);
    this.stopWatching = this.watch();
    this.recovering = false;
    if (this.running) this.current.setAnimationLoop(this.parts.frame);
  }
}
