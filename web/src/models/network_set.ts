/**
 * The 15 loaded networks and the one way the controller runs them: `run(name, input)`
 * with the input checked (a Float32Array of rows × the manifest's input width, every
 * value finite) and the output checked finite. Owns the onnxruntime sessions: call
 * `release()` when done. Built by loadModels() (loader.ts).
 */
import { NETWORK_NAMES, type Manifest, type NetworkEntry, type NetworkName } from './manifest';
import type { OrtRuntime, OrtSession } from './ort_runtime';

/** One network: its manifest entry and its open session. */
export interface LoadedNetwork {
  entry: NetworkEntry;
  session: OrtSession;
}

export class NetworkSet {
  private released = false;

  constructor(
    /** The manifest the networks were loaded from (training figures, layouts). */
    readonly manifest: Manifest,
    private readonly networks: ReadonlyMap<NetworkName, LoadedNetwork>,
    private readonly ort: OrtRuntime,
  ) {}

  /** The networks' names, in thesis-number order. */
  get names(): NetworkName[] {
    return NETWORK_NAMES.filter((name) => this.networks.has(name));
  }

  /** The manifest entry of `name` (input/output names, widths, layouts, training). */
  entry(name: string): NetworkEntry {
    return this.network(name).entry;
  }

  /** Values per input row of `name` (e.g. 10,800 for an ONV, 218 for the neck). */
  inputWidth(name: string): number {
    return this.network(name).entry.input.shape[1];
  }

  /** Values per output row of `name` (e.g. 2 for foveation, 216 for the neck). */
  outputWidth(name: string): number {
    return this.network(name).entry.output.shape[1];
  }

  /**
   * Run network `name` on `rows` input rows (row-major, rows × inputWidth values);
   * resolves to rows × outputWidth values. Throws, naming the network, on a bad name,
   * a wrong length, or a NaN/±Infinity in the input or the output.
   */
  async run(name: string, input: Float32Array, rows = 1): Promise<Float32Array> {
    const { entry, session } = this.network(name);
    const width = entry.input.shape[1];
    if (!(input instanceof Float32Array)) {
      throw new Error(`${name}: input must be a Float32Array, got ${describe(input)}`);
    }
    if (!Number.isInteger(rows) || rows < 1) throw new Error(`${name}: rows must be a positive integer, got ${rows}`);
    if (input.length !== rows * width) {
      const expected = rows === 1 ? `${width}` : `${rows} rows × ${width} = ${rows * width}`;
      throw new Error(`${name}: input '${entry.input.name}' has ${input.length} values, expected ${expected}`);
    }
    const bad = firstNonFinite(input);
    if (bad >= 0) {
      throw new Error(`${name}: input[${bad}] is ${input[bad]} (row ${Math.floor(bad / width)}, column ${bad % width}); inputs must be finite`);
    }
    const feeds = { [entry.input.name]: new this.ort.Tensor('float32', input, [rows, width]) };
    let results: Awaited<ReturnType<OrtSession['run']>>;
    try {
      results = await session.run(feeds);
    } catch (cause) {
      // onnxruntime's message names the failing node, not the network: say which one.
      throw new Error(`${name}: onnxruntime failed on this input (${cause instanceof Error ? cause.message : String(cause)})`, { cause });
    }
    const output = results[entry.output.name];
    if (!output || !(output.data instanceof Float32Array)) {
      throw new Error(`${name}: the model returned no float32 '${entry.output.name}'`);
    }
    const values = output.data;
    const badOut = firstNonFinite(values);
    if (badOut >= 0) throw new Error(`${name}: output[${badOut}] is ${values[badOut]}; the model produced a non-finite value`);
    return values;
  }

  /** Release every session; run() refuses afterwards. */
  async release(): Promise<void> {
    if (this.released) return;
    this.released = true;
    await Promise.all([...this.networks.values()].map(({ session }) => session.release()));
  }

  private network(name: string): LoadedNetwork {
    if (this.released) throw new Error(`${name}: the networks have been released`);
    const network = this.networks.get(name as NetworkName);
    if (!network) throw new Error(`Unknown network '${name}': expected one of ${this.names.join(', ')}`);
    return network;
  }
}

function firstNonFinite(values: Float32Array): number {
  for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i])) return i;
  return -1;
}

function describe(value: unknown): string {
  if (value === null) return 'null';
  if (typeof value === 'object') return (value as object).constructor?.name ?? 'an object';
  return typeof value;
}
