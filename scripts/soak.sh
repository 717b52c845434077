#!/usr/bin/env bash
# npm run soak -- [--minutes M] [--seed S] [--controllers dnn|oracle] [--out FILE]:
# the closed loop headless under random events (scripts/soak.mjs, web/src/soak/soak.ts);
# builds what is missing first. Node runs with --expose-gc so the heap is measured after a GC.
source "$(dirname "$0")/lib.sh"
ensure_npm
build_wasm
exec node --expose-gc scripts/soak.mjs "$@"
