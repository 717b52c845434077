/**
 * Test support for the model loader (web/src/models/loader.ts): where the exported
 * networks are, and a fetch that serves files from disk the way a static server would.
 *
 * The models directory is HOMUNCULUS_MODELS_DIR (e.g. a freshly exported tiny set), else
 * the shipped public/models/. Tests that need real networks skip, saying why, when the
 * variable is unset and public/models/ has no manifest.json; a HOMUNCULUS_MODELS_DIR without
 * one is an error, not a skip (the test layer sets it to a set it just exported). Under CI
 * (the environment variable CI set to anything but "", "0" or "false", as .ci/run sets it) a
 * missing manifest is an error too: the shipped set is committed, so its absence there is a
 * broken checkout, not a machine without models.
 */
import { existsSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const SHIPPED = fileURLToPath(new URL('../../public/models/', import.meta.url));

/** Whether the tests run under CI (the module header). */
export function underCi(): boolean {
  return !['', '0', 'false'].includes((process.env.CI ?? '').trim().toLowerCase());
}

/** The directory to test against and where the choice came from, or null with the reason (throws under CI instead). */
export function findModelsDir(): { dir: string; from: string } | { dir: null; reason: string } {
  const fromEnv = process.env.HOMUNCULUS_MODELS_DIR;
  if (fromEnv) {
    const dir = resolve(fromEnv);
    if (existsSync(`${dir}/manifest.json`)) return { dir, from: 'HOMUNCULUS_MODELS_DIR' };
    throw new Error(`HOMUNCULUS_MODELS_DIR=${fromEnv} has no manifest.json (did the export fail?)`);
  }
  if (existsSync(`${SHIPPED}manifest.json`)) return { dir: SHIPPED, from: 'public/models' };
  const reason =
    'no models to test: HOMUNCULUS_MODELS_DIR is unset and public/models/ has no manifest.json (export a set with `python -m training export`)';
  if (underCi()) throw new Error(`${reason}; CI is set, so this is a failure, not a skip`);
  return { dir: null, reason };
}

/** The file:// URL of a directory, with the trailing slash loadModels() expects. */
export const directoryUrl = (dir: string): string => pathToFileURL(`${resolve(dir)}/`).href;

/** Bytes per body chunk, so progress is reported several times per file. */
const CHUNK = 64 * 1024;

/**
 * A fetch over file:// URLs: 200 with the bytes streamed in chunks, or a rejection with
 * Node's message (ENOENT and the path) for a missing file, as a network failure would.
 */
export async function diskFetch(url: string, init?: { signal?: AbortSignal }): Promise<Response> {
  init?.signal?.throwIfAborted();
  const bytes = await readFile(fileURLToPath(url));
  let offset = 0;
  const body = new ReadableStream<Uint8Array>({
    pull(controller) {
      if (init?.signal?.aborted) {
        controller.error(init.signal.reason);
        return;
      }
      if (offset >= bytes.length) {
        controller.close();
        return;
      }
      controller.enqueue(new Uint8Array(bytes.subarray(offset, offset + CHUNK)));
      offset += CHUNK;
    },
  });
  return new Response(body, { status: 200 });
}

/** Decode the parity fixture's base64 little-endian float32. */
export function decodeFloats(base64: string): Float32Array {
  const bytes = Buffer.from(base64, 'base64');
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const values = new Float32Array(bytes.byteLength / 4);
  for (let i = 0; i < values.length; i++) values[i] = view.getFloat32(4 * i, true);
  return values;
}

export function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}
