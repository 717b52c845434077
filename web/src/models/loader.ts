/**
 * Loads the 15 controller networks: manifest.json (checked by manifest.ts), then
 * every `<name>.onnx` beside it, fetched in parallel with byte-level progress, checked
 * against the manifest (byte count, sha256), opened as an onnxruntime-web session and
 * checked once more against the manifest (input/output names, dtype, shape [batch, n]) and
 * by a trial run on one all-zero row.
 *
 * Any failure is a ModelLoadError naming the file; the sessions opened so far are
 * released and the other downloads cancelled, so a failed load leaves nothing behind.
 */
import { ModelLoadError, messageOf } from './load_error';
import { MANIFEST_FILE, type NetworkEntry, type NetworkName, parseManifest } from './manifest';
import { NetworkSet, type LoadedNetwork } from './network_set';
import { type OrtRuntime, type OrtSession, configuredOrt } from './ort_runtime';
import { sha256Hex } from './sha256';

/** Download progress, reported after every chunk of every file. */
export interface LoadProgress {
  /** The file the chunk belongs to, e.g. 'motor_neck.onnx'. */
  file: string;
  /** Bytes of `file` received so far. */
  loaded: number;
  /** Bytes of `file` in all (the manifest's `bytes`). */
  total: number;
  /** Fraction (0…1) of the bytes of all 15 files received so far. */
  overall: number;
}

export interface LoadOptions {
  /** The fetch to use (default: globalThis.fetch); tests pass one that reads files from disk. */
  fetch?: (url: string, init?: { signal?: AbortSignal; cache?: RequestCache }) => Promise<Response>;
  onProgress?: (progress: LoadProgress) => void;
  /** The runtime (default: onnxruntime-web as ort_runtime.ts configures it). */
  ort?: OrtRuntime;
}

/**
 * Load the networks from the directory `baseUrl` (e.g. 'models/', resolved against the
 * page; in Node an absolute URL). Resolves when all 15 sessions are open.
 */
export async function loadModels(baseUrl: string | URL, options: LoadOptions = {}): Promise<NetworkSet> {
  const fetchFile = options.fetch ?? ((url, init) => globalThis.fetch(url, init));
  const ort = options.ort ?? configuredOrt();
  const base = directoryUrl(baseUrl);

  const manifestResponse = await get(fetchFile, new URL(MANIFEST_FILE, base), MANIFEST_FILE);
  const manifestText = await manifestResponse.text().catch((cause: unknown) => {
    throw new ModelLoadError(MANIFEST_FILE, `download broke off (${messageOf(cause)})`, { cause });
  });
  const manifest = parseManifest(manifestText);

  const totalBytes = manifest.networks.reduce((sum, entry) => sum + entry.bytes, 0);
  const loadedBytes = new Map<string, number>();
  let loadedSum = 0;
  const report = (file: string, loaded: number, total: number): void => {
    loadedSum += loaded - (loadedBytes.get(file) ?? 0);
    loadedBytes.set(file, loaded);
    options.onProgress?.({ file, loaded, total, overall: loadedSum / totalBytes });
  };

  // The first failure cancels the other downloads; it is the one reported.
  const abort = new AbortController();
  let firstError: unknown = null;
  const opened: OrtSession[] = [];
  const pending = manifest.networks.map((entry) =>
    loadNetwork(entry, { base, fetchFile, ort, signal: abort.signal, report, opened }).catch((error: unknown) => {
      if (firstError === null) {
        firstError = error;
        abort.abort();
      }
      throw error;
    }),
  );
  const results = await Promise.allSettled(pending);
  if (firstError !== null) {
    await Promise.allSettled(opened.map((session) => session.release()));
    throw firstError;
  }
  const networks = new Map<NetworkName, LoadedNetwork>();
  for (const result of results) {
    if (result.status === 'fulfilled') networks.set(result.value.entry.name, result.value);
  }
  return new NetworkSet(manifest, networks, ort);
}

interface NetworkLoadContext {
  base: URL;
  fetchFile: NonNullable<LoadOptions['fetch']>;
  ort: OrtRuntime;
  signal: AbortSignal;
  report: (file: string, loaded: number, total: number) => void;
  /** Every session created, so a failed load can release them. */
  opened: OrtSession[];
}

async function loadNetwork(entry: NetworkEntry, context: NetworkLoadContext): Promise<LoadedNetwork> {
  const { file } = entry;
  const response = await get(context.fetchFile, new URL(file, context.base), file, context.signal);
  const bytes = await readBody(response, entry, (loaded) => context.report(file, loaded, entry.bytes));
  const digest = await sha256Hex(bytes);
  if (digest !== entry.sha256) {
    throw new ModelLoadError(file, `sha256 mismatch (manifest ${entry.sha256.slice(0, 12)}…, file ${digest.slice(0, 12)}…)`);
  }
  if (context.signal.aborted) throw new ModelLoadError(file, 'cancelled (another file failed)');
  let session: OrtSession;
  try {
    session = await context.ort.InferenceSession.create(bytes, {
      executionProviders: ['wasm'],
      graphOptimizationLevel: 'all',
    });
  } catch (cause) {
    throw sessionError(file, cause);
  }
  context.opened.push(session);
  checkSession(session, entry);
  await trialRun(session, entry, context.ort);
  return { entry, session };
}

/** GET `url`; a network failure or a non-2xx status becomes a ModelLoadError on `file`. */
async function get(
  fetchFile: NonNullable<LoadOptions['fetch']>,
  url: URL,
  file: string,
  signal?: AbortSignal,
): Promise<Response> {
  let response: Response;
  try {
    // Revalidate (a 304 costs one round trip): after a retrain the page must not pair a new
    // manifest with a stale cached model, or the other way round.
    response = await fetchFile(url.href, { signal, cache: 'no-cache' });
  } catch (cause) {
    throw new ModelLoadError(file, `could not fetch ${url.href} (${messageOf(cause)})`, { cause });
  }
  if (!response.ok) {
    throw new ModelLoadError(file, `HTTP ${response.status}${response.statusText ? ` ${response.statusText}` : ''} for ${url.href}`);
  }
  // Single-page-app fallbacks (vite dev among them) answer a missing file with index.html.
  if (/^text\/html\b/i.test(response.headers.get('content-type') ?? '')) {
    await response.body?.cancel();
    throw new ModelLoadError(file, `the server sent an HTML page for ${url.href}, not the file (is it missing?)`);
  }
  return response;
}

/** The body, reporting progress per chunk; its length must be the manifest's `bytes`. */
async function readBody(response: Response, entry: NetworkEntry, progress: (loaded: number) => void): Promise<Uint8Array> {
  const expected = entry.bytes;
  const sizeError = (got: number) =>
    new ModelLoadError(entry.file, `has ${got.toLocaleString('en')} bytes, manifest says ${expected.toLocaleString('en')}`);
  if (!response.body) {
    const bytes = new Uint8Array(await response.arrayBuffer());
    if (bytes.length !== expected) throw sizeError(bytes.length);
    progress(bytes.length);
    return bytes;
  }
  const bytes = new Uint8Array(expected);
  const reader = response.body.getReader();
  let loaded = 0;
  for (;;) {
    let chunk: ReadableStreamReadResult<Uint8Array>;
    try {
      chunk = await reader.read();
    } catch (cause) {
      throw new ModelLoadError(entry.file, `download broke off after ${loaded.toLocaleString('en')} bytes (${messageOf(cause)})`, { cause });
    }
    const { done, value } = chunk;
    if (done) break;
    if (loaded + value.length <= expected) bytes.set(value, loaded);
    loaded += value.length;
    if (loaded <= expected) progress(loaded);
  }
  if (loaded !== expected) throw sizeError(loaded);
  return bytes;
}

/**
 * The runtime's refusal of the bytes. ORT says "Can't create a session" once its wasm is up
 * and the model itself is at fault; anything else means the runtime did not start.
 */
function sessionError(file: string, cause: unknown): ModelLoadError {
  const message = messageOf(cause);
  if (/can't create a session/i.test(message)) {
    return new ModelLoadError(file, `not a valid ONNX model (${message})`, { cause });
  }
  return new ModelLoadError(file, `onnxruntime-web could not open it (${message})`, { cause });
}

/** The session must have exactly the manifest's one input and one output, float32 [batch, n]. */
function checkSession(session: OrtSession, entry: NetworkEntry): void {
  const sides = [
    { side: 'input', spec: entry.input, names: session.inputNames, metadata: session.inputMetadata },
    { side: 'output', spec: entry.output, names: session.outputNames, metadata: session.outputMetadata },
  ] as const;
  for (const { side, spec, names, metadata } of sides) {
    if (names.length !== 1 || names[0] !== spec.name) {
      throw new ModelLoadError(entry.file, `model ${side}s are [${names.map((n) => `'${n}'`).join(', ')}], manifest says '${spec.name}'`);
    }
    const meta = metadata.find((m) => m.name === spec.name);
    if (!meta || !meta.isTensor) throw new ModelLoadError(entry.file, `${side} '${spec.name}' is not a tensor`);
    if (meta.type !== spec.dtype) {
      throw new ModelLoadError(entry.file, `${side} '${spec.name}' is ${meta.type}, manifest says ${spec.dtype}`);
    }
    // The batch dimension must be symbolic (any rows); the width must match exactly.
    const shape = meta.shape;
    if (shape.length !== 2 || typeof shape[0] !== 'string' || shape[1] !== spec.shape[1]) {
      throw new ModelLoadError(
        entry.file,
        `${side} '${spec.name}' has shape [${shape.join(',')}], manifest says [null,${spec.shape[1]}]`,
      );
    }
  }
}

/**
 * One all-zero row through the model: it must run and give the manifest's width of finite
 * values. This also warms the session: its first run costs tens of ms (buffers, weight
 * prepacking), which would otherwise land on the first control tick.
 */
async function trialRun(session: OrtSession, entry: NetworkEntry, ort: OrtRuntime): Promise<void> {
  const [nIn, nOut] = [entry.input.shape[1], entry.output.shape[1]];
  let values: unknown;
  try {
    const feeds = { [entry.input.name]: new ort.Tensor('float32', new Float32Array(nIn), [1, nIn]) };
    values = (await session.run(feeds))[entry.output.name]?.data;
  } catch (cause) {
    throw new ModelLoadError(entry.file, `fails a trial run on one all-zero row (${messageOf(cause)})`, { cause });
  }
  if (!(values instanceof Float32Array) || values.length !== nOut) {
    const got = values instanceof Float32Array ? `${values.length} values` : 'no float32 output';
    throw new ModelLoadError(entry.file, `a trial run on one row gave ${got}, manifest says ${nOut}`);
  }
  const bad = values.findIndex((value) => !Number.isFinite(value));
  if (bad >= 0) throw new ModelLoadError(entry.file, `a trial run on an all-zero row gave output[${bad}] = ${values[bad]}`);
}

/** `baseUrl` as an absolute directory URL (trailing slash), relative ones against the page. */
function directoryUrl(baseUrl: string | URL): URL {
  const text = String(baseUrl);
  const withSlash = text.endsWith('/') ? text : `${text}/`;
  try {
    return new URL(withSlash, globalThis.location?.href);
  } catch (cause) {
    throw new ModelLoadError(MANIFEST_FILE, `model directory '${text}' is not a URL (${messageOf(cause)})`, { cause });
  }
}
