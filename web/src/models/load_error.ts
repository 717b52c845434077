/**
 * The one error type of model loading: every failure names the file it is about
 * (`manifest.json` or `<name>.onnx`) and says what is wrong, so the status line can show
 * it as is, e.g. "motor_neck.onnx: sha256 mismatch (manifest 1e05…, file 9c3a…)".
 */
export class ModelLoadError extends Error {
  constructor(
    /** The file at fault: 'manifest.json' or a network's `<name>.onnx`. */
    readonly file: string,
    /** What is wrong with it, without the file name. */
    readonly problem: string,
    options?: { cause?: unknown },
  ) {
    super(`${file}: ${problem}`, options);
    this.name = 'ModelLoadError';
  }
}

/** The message of anything thrown (ORT throws Errors; fetch shims may throw strings). */
export function messageOf(cause: unknown): string {
  return cause instanceof Error ? cause.message : String(cause);
}
