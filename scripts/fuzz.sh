#!/usr/bin/env bash
# npm run fuzz -- [--minutes M] [--out FILE]: the property tests of the loaders and the APIs
# (sim-wasm/fuzz with proptest, tests/unit/fuzz_*.test.ts with fast-check), long, from fresh
# seeds, for about M CPU-minutes in all (scripts/fuzz.mjs); builds what is missing first.
source "$(dirname "$0")/lib.sh"
ensure_npm
build_wasm
exec node scripts/fuzz.mjs "$@"
