/**
 * Creates the three.js WebGPURenderer: WebGPU where the browser offers an adapter,
 * otherwise three's built-in WebGL2 backend. `?renderer=webgl2` forces WebGL2.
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
