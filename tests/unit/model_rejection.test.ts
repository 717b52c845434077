//! The loader refuses a damaged model set with a message that names the file and what is
//! wrong, and leaves no session open behind it: a flipped byte (sha256), a file of garbage
//! whose manifest entry was updated to match (not ONNX), a size that disagrees, a manifest
//! width or name that disagrees with the model, a missing file (ENOENT, HTTP 404) and a
//! malformed manifest field. Each case is a temp directory of links to the real set with
//! the one file under test replaced. Models: HOMUNCULUS_MODELS_DIR, else public/models.
import { copyFileSync, mkdtempSync, readFileSync, readdirSync, rmSync, symlinkSync, unlinkSync, writeFileSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { ModelLoadError } from '../../web/src/models/load_error';
import { type LoadOptions, loadModels } from '../../web/src/models/loader';
import { configuredOrt, type OrtRuntime } from '../../web/src/models/ort_runtime';
import { diskFetch, directoryUrl, findModelsDir } from './model_support';

const found = findModelsDir();
if (found.dir === null) console.warn(`model_rejection: SKIPPED — ${found.reason}`);

// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the tests edit it freely
type ManifestJson = { networks: any[]; [key: string]: unknown };

describe.skipIf(found.dir === null)('loadModels refuses a damaged model set', () => {
  const source = found.dir as string;
  const temps: string[] = [];
  afterAll(() => temps.forEach((dir) => rmSync(dir, { recursive: true, force: true })));

  /** A directory of links to `source`; `change` may replace files and edit the manifest. */
  function damagedCopy(change: (dir: string, manifest: ManifestJson) => void): string {
    const dir = mkdtempSync(join(tmpdir(), 'homunculus-models-'));
    temps.push(dir);
    for (const name of readdirSync(source)) {
      if (name.endsWith('.onnx')) symlinkSync(join(source, name), join(dir, name));
    }
    const manifest = JSON.parse(readFileSync(join(source, 'manifest.json'), 'utf8')) as ManifestJson;
    change(dir, manifest);
    writeFileSync(join(dir, 'manifest.json'), JSON.stringify(manifest));
    return dir;
  }
  /** Replace the link `file` by a real copy that `edit` may change. */
  function replaceFile(dir: string, file: string, edit: (bytes: Buffer) => Buffer): Buffer {
    unlinkSync(join(dir, file));
    copyFileSync(join(source, file), join(dir, file));
    const bytes = edit(readFileSync(join(dir, file)));
    writeFileSync(join(dir, file), bytes);
    return bytes;
  }
  const entryOf = (manifest: ManifestJson, name: string) => manifest.networks.find((n) => n.name === name);

  /** The ModelLoadError of loading from `dir` (a path, or an http(s) URL with `options.fetch`). */
  async function loadError(dir: string, options: LoadOptions = {}): Promise<ModelLoadError> {
    const base = /^https?:/.test(dir) ? dir : directoryUrl(dir);
    const error = await loadModels(base, { fetch: diskFetch, ...options }).then(
      () => null,
      (e: unknown) => e,
    );
    expect(error).toBeInstanceOf(ModelLoadError);
    return error as ModelLoadError;
  }

  it('a flipped byte: sha256 mismatch naming the file', async () => {
    const dir = damagedCopy((d) =>
      replaceFile(d, 'foveation_left.onnx', (bytes) => {
        bytes[bytes.length >> 1] ^= 0xff;
        return bytes;
      }),
    );
    const error = await loadError(dir);
    expect(error.file).toBe('foveation_left.onnx');
    expect(error.message).toMatch(/^foveation_left\.onnx: sha256 mismatch \(manifest [0-9a-f]{12}…, file [0-9a-f]{12}…\)$/);
  });

  it('garbage bytes with a matching manifest entry: not a valid ONNX model', async () => {
    const dir = damagedCopy((d, manifest) => {
      const garbage = replaceFile(d, 'motor_neck.onnx', (bytes) => Buffer.from(bytes.map((_, i) => (i * 7919 + 13) & 0xff)));
      Object.assign(entryOf(manifest, 'motor_neck'), {
        bytes: garbage.length,
        sha256: createHash('sha256').update(garbage).digest('hex'),
      });
    });
    const error = await loadError(dir);
    expect(error.message).toMatch(/^motor_neck\.onnx: not a valid ONNX model \(.+\)$/);
  });

  it('a size that disagrees with the manifest', async () => {
    const dir = damagedCopy((_, manifest) => (entryOf(manifest, 'motor_left_arm').bytes += 1));
    const error = await loadError(dir);
    const size = entryOf(JSON.parse(readFileSync(join(source, 'manifest.json'), 'utf8')), 'motor_left_arm').bytes as number;
    expect(error.message).toBe(
      `motor_left_arm.onnx: has ${size.toLocaleString('en')} bytes, manifest says ${(size + 1).toLocaleString('en')}`,
    );
  });

  it('a manifest input width or output name the model does not have', async () => {
    let dir = damagedCopy((_, manifest) => (entryOf(manifest, 'motor_left_arm').input.shape = [null, 47]));
    let error = await loadError(dir);
    expect(error.message).toBe("motor_left_arm.onnx: input 'error_activations' has shape [batch,46], manifest says [null,47]");

    dir = damagedCopy((_, manifest) => (entryOf(manifest, 'foveation_right').output.name = 'gaze_error'));
    error = await loadError(dir);
    expect(error.message).toBe("foveation_right.onnx: model outputs are ['delta_angles'], manifest says 'gaze_error'");
  });

  it('a missing file: ENOENT or HTTP 404, naming the file and its URL', async () => {
    const dir = damagedCopy((d) => unlinkSync(join(d, 'perception_right_eye_left_leg.onnx')));
    let error = await loadError(dir);
    expect(error.file).toBe('perception_right_eye_left_leg.onnx');
    expect(error.message).toMatch(/^perception_right_eye_left_leg\.onnx: could not fetch file:\/\/.+\/perception_right_eye_left_leg\.onnx \(ENOENT/);

    // Over HTTP: a 404 for the manifest, then for one model, each naming its URL.
    const site = 'https://example.test/course/models/';
    const notFound = () => Promise.resolve(new Response('no such file', { status: 404, statusText: 'Not Found' }));
    error = await loadError(site, { fetch: notFound });
    expect(error.message).toBe(`manifest.json: HTTP 404 Not Found for ${site}manifest.json`);
    const oneMissing = (url: string) =>
      url.endsWith('/motor_right_leg.onnx') ? notFound() : diskFetch(url.replace(site, directoryUrl(source)));
    error = await loadError('https://example.test/course/models', { fetch: oneMissing });
    expect(error.message).toBe(`motor_right_leg.onnx: HTTP 404 Not Found for ${site}motor_right_leg.onnx`);
  });

  it('a malformed manifest field, named by its path', async () => {
    let dir = damagedCopy((_, manifest) => delete manifest.networks[3].bytes);
    expect((await loadError(dir)).message).toBe('manifest.json: networks[3].bytes missing');
    dir = damagedCopy((_, manifest) => (manifest.networks[5].input.shape = [1, 10800]));
    expect((await loadError(dir)).message).toMatch(/^manifest\.json: networks\[5\]\.input\.shape is \[1,10800\], expected \[null, n\]/);
    dir = damagedCopy((_, manifest) => (manifest.format = 'homunculus-models v2'));
    expect((await loadError(dir)).message).toMatch(/^manifest\.json: format is 'homunculus-models v2', expected 'homunculus-models v1'/);
  });

  it('releases every session it opened before the failure', async () => {
    const real = configuredOrt();
    let open = 0;
    let created = 0;
    const counting = {
      Tensor: real.Tensor,
      InferenceSession: {
        create: async (...args: Parameters<typeof real.InferenceSession.create>) => {
          const session = await real.InferenceSession.create(...args);
          open++;
          created++;
          const release = session.release.bind(session);
          session.release = async () => {
            open--;
            await release();
          };
          return session;
        },
      },
    } as unknown as OrtRuntime;
    // The last network in the manifest fails its shape check, after the others opened.
    const dir = damagedCopy((_, manifest) => (manifest.networks.at(-1).output.shape = [null, 40]));
    const error = await loadError(dir, { ort: counting });
    expect(error.message).toMatch(/^motor_right_leg\.onnx: output 'delta_activations' has shape \[batch,39\], manifest says \[null,40\]$/);
    expect(created).toBeGreaterThan(0);
    expect(open).toBe(0);
  });
});
