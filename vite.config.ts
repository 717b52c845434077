/**
 * Vite config for the browser app in web/.
 *
 * - `base: './'`: every URL in the built `dist/` is relative, so the site works when
 *   served from any sub-path (e.g. /courses/bio101/homunculus/).
 * - `publicDir`: the repo's `public/` (shipped ONNX models live in public/models/).
 * - `server.fs.allow`: the dev server may read the wasm package in sim-wasm/pkg.
 * - Dev port: `PORT` env (default 5173); the CLI `--port` overrides it.
 * - Three entries: the app page (index.html), the iframe page (embed.html) and the
 *   `<homunculus-sim>` element's module, emitted as `dist/homunculus-sim.js` under a fixed
 *   name so a course page can load it (docs/embedding.md). With the relative base, the
 *   assets a module imports (the physics wasm, onnxruntime's files) are found from the
 *   module's own URL, so the element works from any page on any path.
 * - `examples/` (the example course page) is copied into `dist/examples/` as it is, not
 *   bundled: it loads the built element as a course author's page would.
 */
import { defineConfig, type Plugin } from 'vite';
import { cpSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const repoRoot = fileURLToPath(new URL('.', import.meta.url));

/** Copy examples/ into the build's examples/ once the bundle is written. */
function copyExamples(): Plugin {
  return {
    name: 'homunculus-copy-examples',
    apply: 'build',
    closeBundle() {
      cpSync(`${repoRoot}examples`, `${repoRoot}dist/examples`, { recursive: true });
    },
  };
}

export default defineConfig({
  root: 'web',
  plugins: [copyExamples()],
  base: './',
  publicDir: '../public',
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    // three.js alone is ~1 MB minified; the warning is noise at this stage.
    chunkSizeWarningLimit: 2000,
    rollupOptions: {
      input: {
        index: fileURLToPath(new URL('web/index.html', import.meta.url)),
        embed: fileURLToPath(new URL('web/embed.html', import.meta.url)),
        'homunculus-sim': fileURLToPath(new URL('web/src/embed/element_entry.ts', import.meta.url)),
      },
      output: {
        entryFileNames: (chunk) => (chunk.name === 'homunculus-sim' ? 'homunculus-sim.js' : 'assets/[name]-[hash].js'),
      },
    },
  },
  server: {
    host: '127.0.0.1',
    port: Number(process.env.PORT) || 5173,
    fs: { allow: [`${repoRoot}web`, `${repoRoot}sim-wasm/pkg`, `${repoRoot}node_modules`] },
  },
  preview: { host: '127.0.0.1' },
});
