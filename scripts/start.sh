#!/usr/bin/env bash
# npm start: builds what is missing and serves the app (vite dev server) on $PORT (default 5173).
source "$(dirname "$0")/lib.sh"
PORT=${PORT:-5173}
HOST=${HOST:-127.0.0.1}
case $PORT in '' | *[!0-9]*) die "PORT must be a port number, got '$PORT'" ;; esac
ensure_npm
build_wasm
log "serving Homunculus at http://$HOST:$PORT/"
exec npx vite --host "$HOST" --port "$PORT" --strictPort
