#!/usr/bin/env bash
# npm run eval -- [--scenario cannon|foveation|neck|reach] [--shots N] [--seed S] [--controller dnn|oracle|none] [--models DIR]:
# the closed loop headless (web/src/control/eval_runner.ts through scripts/eval.mjs); builds
# what is missing first. Progress on stderr, one JSON object last on stdout.
source "$(dirname "$0")/lib.sh"
ensure_npm
build_wasm
exec node scripts/eval.mjs "$@"
