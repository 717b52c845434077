#!/usr/bin/env node
/**
 * Tiny static server for the BUILT site (dist/), mounted under a sub-path, to prove the
 * build works from anywhere (e.g. a course page at /courses/bio101/homunculus/).
 *
 *   node tests/e2e/serve_dist.mjs [--port 4174] [--prefix /sub/path/homunculus/] [--dir dist] [--csp POLICY] [--cache]
 *
 * Only URLs under the prefix are served, so an absolute /assets/... link in the build
 * fails loudly. GET /healthz answers 200 (readiness probe for Playwright). Every answer
 * allows any origin to read it (CORS), as a static host serving the element's assets to
 * other sites' course pages does; `--csp` sends that Content-Security-Policy with every page;
 * `--cache` lets the browser keep what it fetched for an hour, with an ETag it answers 304 to
 * (else nothing is cached).
 */
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { parseArgs } from 'node:util';

const { values } = parseArgs({
  options: {
    port: { type: 'string', default: process.env.PORT ?? '4174' },
    prefix: { type: 'string', default: '/sub/path/homunculus/' },
    dir: { type: 'string', default: 'dist' },
    csp: { type: 'string' },
    cache: { type: 'boolean', default: false },
  },
});
const port = Number(values.port);
const prefix = values.prefix.endsWith('/') ? values.prefix : `${values.prefix}/`;
const root = resolve(values.dir);

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.onnx': 'application/octet-stream',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.txt': 'text/plain; charset=utf-8',
};

const server = createServer((request, response) => {
  const url = new URL(request.url ?? '/', 'http://localhost');
  if (url.pathname === '/healthz') return send(response, 200, 'ok');
  if (request.method !== 'GET' && request.method !== 'HEAD') return send(response, 405, 'method not allowed');
  if (url.pathname === prefix.slice(0, -1)) {
    response.writeHead(301, { location: prefix });
    return response.end();
  }
  if (!url.pathname.startsWith(prefix)) return send(response, 404, `not under ${prefix}: ${url.pathname}`);
  if (!existsSync(join(root, 'index.html'))) {
    return send(response, 500, `${root}/index.html is missing: run \`npm run build\` first`);
  }

  let relative = decodeURIComponent(url.pathname.slice(prefix.length));
  if (relative === '' || relative.endsWith('/')) relative += 'index.html';
  const file = normalize(join(root, relative));
  if (file !== root && !file.startsWith(root + sep)) return send(response, 403, 'outside the site');
  if (!existsSync(file) || !statSync(file).isFile()) return send(response, 404, `no such file: ${relative}`);

  const stat = statSync(file);
  const etag = `"${stat.size.toString(16)}-${Math.round(stat.mtimeMs).toString(16)}"`;
  const headers = {
    'content-type': MIME[extname(file)] ?? 'application/octet-stream',
    'cache-control': values.cache ? 'public, max-age=3600' : 'no-store',
    'access-control-allow-origin': '*',
    ...(values.cache ? { etag } : {}),
    ...(values.csp && extname(file) === '.html' ? { 'content-security-policy': values.csp } : {}),
  };
  // A cached copy still current (with --cache): 304 and no body, as a static host answers.
  if (values.cache && request.headers['if-none-match'] === etag) {
    response.writeHead(304, headers);
    return response.end();
  }
  response.writeHead(200, headers);
  if (request.method === 'HEAD') return response.end();
  createReadStream(file).pipe(response);
});

function send(response, status, text) {
  response.writeHead(status, { 'content-type': 'text/plain; charset=utf-8' });
  response.end(text);
}

server.listen(port, '127.0.0.1', () => {
  console.log(`serving ${root} at http://127.0.0.1:${port}${prefix}`);
});
