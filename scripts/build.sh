#!/usr/bin/env bash
# npm run build: a static site in dist/ that works from any sub-path (relative asset URLs): the
# app page, the iframe page embed.html, the <homunculus-sim> module and examples/ (vite.config.ts).
source "$(dirname "$0")/lib.sh"
ensure_npm
build_wasm
log "building the static site into dist/"
npx vite build --logLevel warn
log "done: serve dist/ from any path, e.g. python3 -m http.server -d dist"
