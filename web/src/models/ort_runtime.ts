/**
 * onnxruntime-web set up for the controllers: the only module that imports it.
 *
 * - The plain wasm backend only (`onnxruntime-web/wasm`): the 15 nets are small MLPs run one
 *   row at a time, where WebGPU's dispatch latency would cost more than it saves.
 * - Threads only where the page is cross-origin isolated (SharedArrayBuffer needs it):
 *   min(4, cores) there, 1 elsewhere, so a plain static host still works.
 * - The runtime's .mjs glue and .wasm binary come from our own build, never a CDN: the
 *   `?url` imports make vite serve them from node_modules in dev and emit them as hashed
 *   assets beside the app in `vite build` (base-relative URLs, so any sub-path works).
 *   In Node (vitest) the package finds its wasm in node_modules by itself.
 */
import * as ort from 'onnxruntime-web/wasm';
import ortMjsUrl from 'onnxruntime-web/ort-wasm-simd-threaded.mjs?url';
import ortWasmUrl from 'onnxruntime-web/ort-wasm-simd-threaded.wasm?url';

/** What the model loader needs of onnxruntime-web (injectable for tests). */
export type OrtRuntime = Pick<typeof ort, 'InferenceSession' | 'Tensor'>;
export type OrtSession = ort.InferenceSession;

/** Most worker threads: the nets are too small to gain from more. */
const MAX_THREADS = 4;

let configured = false;

/**
 * onnxruntime-web with the settings above applied (once: the runtime reads them when it
 * creates its first session, later changes are ignored).
 */
export function configuredOrt(): OrtRuntime {
  if (configured) return ort;
  configured = true;
  const isolated = globalThis.crossOriginIsolated === true;
  const cores = globalThis.navigator?.hardwareConcurrency || 1;
  ort.env.wasm.numThreads = isolated ? Math.min(MAX_THREADS, cores) : 1;
  ort.env.wasm.proxy = false;
  ort.env.logLevel = 'warning';
  if (!runsInNode()) {
    // The runtime wants absolute URLs; vite dev gives root-relative ones.
    const base = globalThis.location?.href;
    ort.env.wasm.wasmPaths = { mjs: new URL(ortMjsUrl, base).href, wasm: new URL(ortWasmUrl, base).href };
  }
  return ort;
}

/** The thread count the runtime was told to use (after configuredOrt()). */
export function ortThreads(): number {
  return ort.env.wasm.numThreads ?? 1;
}

function runsInNode(): boolean {
  return typeof process !== 'undefined' && typeof process.versions?.node === 'string';
}
