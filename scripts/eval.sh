#!/usr/bin/env bash
# npm run eval -- [--scenario …] [--shots …] [--seed S | --seeds LIST] [--controller …] [--ablate …] [--models DIR] [--out FILE]
# (npm run eval -- --help lists them):
# the closed loop headless (web/src/eval/ through scripts/eval.mjs); builds
# what is missing first. Progress on stderr, one JSON object last on stdout (and in FILE).
# --models and --out are taken relative to the directory npm was called from.
# The model card's figures (public/models/README.md, training/training/card.py):
#   npm run eval -- --scenario all --controller dnn --out public/models/closed_loop_dnn.json
#   npm run eval -- --scenario all --controller oracle --out public/models/closed_loop_oracle.json
source "$(dirname "$0")/lib.sh"
ensure_npm
build_wasm
exec node scripts/eval.mjs "$@"
