/**
 * Creates the three.js WebGPURenderer: WebGPU where the browser offers an adapter,
 * otherwise three's built-in WebGL2 backend. `?renderer=webgl2` forces WebGL2.
 *
 * A lost device (a GPU reset, a driver update, the tab's GPU process killed) is watched
 * here: `watchLoss` reports it once, and the app makes a new renderer on the same canvas with
 * the backend it had (app/mount.ts), so the view comes back and the simulation goes on.
 */
import * as THREE from 'three/webgpu';
import type { RendererPreference } from '../app/params';

/** The backend that actually draws. */
export type ActiveBackend = 'webgpu' | 'webgl2';

export interface CreatedRenderer {
  renderer: THREE.WebGPURenderer;
  backend: ActiveBackend;
  /** Set when the requested backend could not be used (shown in the status line). */
  notice: string | null;
}

/** Build and initialise a renderer drawing into `canvas`. Rejects if neither backend works. */
export async function createRenderer(
  canvas: HTMLCanvasElement,
  preference: RendererPreference,
): Promise<CreatedRenderer> {
  const renderer = new THREE.WebGPURenderer({
    canvas,
    antialias: true,
    forceWebGL: preference === 'webgl2',
  });
  try {
    await renderer.init();
  } catch (cause) {
    renderer.dispose();
    const reason = cause instanceof Error ? cause.message : String(cause);
    throw new Error(`Could not start WebGPU or WebGL2 rendering: ${reason}`);
  }
  // A lost device is the app's to report and recover from (watchLoss), not a console error.
  renderer.onDeviceLost = () => {};
  renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFShadowMap;

  const backend = activeBackend(renderer);
  const notice =
    preference === 'webgpu' && backend !== 'webgpu'
      ? 'WebGPU was requested but is not available in this browser; drawing with WebGL2.'
      : null;
  return { renderer, backend, notice };
}

/** Which backend three.js ended up with (it falls back silently from WebGPU to WebGL2). */
export function activeBackend(renderer: THREE.WebGPURenderer): ActiveBackend {
  return (renderer.backend as { isWebGPUBackend?: boolean }).isWebGPUBackend ? 'webgpu' : 'webgl2';
}

/** What the watch needs of a GPUDevice (the WebGPU types are not part of this build). */
interface LosableDevice {
  lost: Promise<{ reason?: string; message?: string }>;
  destroy(): void;
}

/**
 * Call `onLost(reason)` once when the renderer's device or context is lost (WebGPU: the
 * device's `lost` promise, also for a destroyed device, which three itself ignores; WebGL2:
 * the canvas's webglcontextlost event, whose default is prevented so the context can be
 * restored). Returns a function that stops watching (before a deliberate dispose).
 */
export function watchLoss(renderer: THREE.WebGPURenderer, canvas: HTMLCanvasElement, onLost: (reason: string) => void): () => void {
  let watching = true;
  const lost = (reason: string) => {
    if (!watching) return;
    watching = false;
    onLost(reason);
  };
  const onContextLost = (event: Event) => {
    event.preventDefault();
    lost('the WebGL2 context was lost');
  };
  const device = (renderer.backend as { device?: LosableDevice | null }).device;
  if (activeBackend(renderer) === 'webgpu' && device) {
    void device.lost.then((info) => lost(`the WebGPU device was lost (${info.reason ?? 'unknown'}${info.message ? `: ${info.message}` : ''})`));
  } else {
    canvas.addEventListener('webglcontextlost', onContextLost);
  }
  return () => {
    watching = false;
    canvas.removeEventListener('webglcontextlost', onContextLost);
  };
}

/** Resolves once a lost WebGL2 context is back (or after `timeoutMs`: try anyway); at once for WebGPU. */
export function contextRestored(canvas: HTMLCanvasElement, backend: ActiveBackend, timeoutMs = 3000): Promise<void> {
  if (backend === 'webgpu') return Promise.resolve();
  return new Promise((resolve) => {
    const done = () => {
      canvas.removeEventListener('webglcontextrestored', done);
      clearTimeout(timer);
      resolve();
    };
    const timer = setTimeout(done, timeoutMs);
    canvas.addEventListener('webglcontextrestored', done);
  });
}

/**
 * Lose the renderer's device on purpose, as a GPU reset would (the page API's
 * simulateDeviceLoss, for tests): WebGPU destroys its device; WebGL2 loses its context through
 * WEBGL_lose_context and gets it back `restoreAfterMs` later.
 */
export function loseDevice(renderer: THREE.WebGPURenderer, restoreAfterMs = 200): void {
  const backend = renderer.backend as { device?: LosableDevice | null; gl?: WebGL2RenderingContext };
  if (activeBackend(renderer) === 'webgpu') {
    if (!backend.device) throw new Error('simulateDeviceLoss: the renderer has no WebGPU device');
    backend.device.destroy();
    return;
  }
  const extension = backend.gl?.getExtension('WEBGL_lose_context');
  if (!extension) throw new Error('simulateDeviceLoss: this browser cannot lose a WebGL2 context on request (no WEBGL_lose_context)');
  extension.loseContext();
  setTimeout(() => extension.restoreContext(), restoreAfterMs);
}
