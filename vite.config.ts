/**
 * Vite config for the browser app in web/.
 *
 * - `base: './'`: every URL in the built `dist/` is relative, so the site works when
 *   served from any sub-path (e.g. /courses/bio101/homunculus/).
 * - `publicDir`: the repo's `public/` (shipped ONNX models live in public/models/).
 * - `server.fs.allow`: the dev server may read the wasm package in sim-wasm/pkg.
 * - Dev port: `PORT` env (default 5173); the CLI `--port` overrides it.
 */
import { defineConfig } from 'vite';
import { fileURLToPath } from 'node:url';

const repoRoot = fileURLToPath(new URL('.', import.meta.url));

export default defineConfig({
  root: 'web',
  base: './',
  publicDir: '../public',
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    // three.js alone is ~1 MB minified; the warning is noise at this stage.
    chunkSizeWarningLimit: 2000,
  },
  server: {
    host: '127.0.0.1',
    port: Number(process.env.PORT) || 5173,
    fs: { allow: [`${repoRoot}web`, `${repoRoot}sim-wasm/pkg`, `${repoRoot}node_modules`] },
  },
  preview: { host: '127.0.0.1' },
});
