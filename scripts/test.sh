#!/usr/bin/env bash
# npm test: installs what is missing, then runs every test layer and prints a summary.
#   layout (import circles, the eval/ boundary) · cargo test (native, and the property tests of
#   sim-wasm/fuzz) · wasm-pack test (headless Chromium) · vitest · Playwright · pytest · soak (2
#   simulated minutes of random events)
# Usage: npm test [-- layer ...]   layers: layout cargo wasm vitest playwright pytest soak (default: all)
source "$(dirname "$0")/lib.sh"

layers=("$@")
[ ${#layers[@]} -eq 0 ] && layers=(layout cargo wasm vitest playwright pytest soak)

ensure_npm
ensure_wasm_tools
ensure_chromium
ensure_venv

declare -A result
failed=0
run_layer() {
  local name=$1; shift
  log "── $name ──────────────────────────────────────────────"
  local start=$SECONDS
  if "$@"; then result[$name]="ok ($((SECONDS - start)) s)"; else result[$name]="FAILED ($((SECONDS - start)) s)"; failed=1; fi
}

# No import circle in TypeScript (dependency-cruiser, which also keeps web/src/eval to itself),
# Rust or Python (scripts/import_cycles.py).
layer_layout() { npm run --silent check:imports && python3 scripts/import_cycles.py; }
layer_cargo() {
  cargo test --release -p sim-wasm || return 1
  # The property tests of the muscle-file loader and the API arguments, a short run (a long
  # one: npm run fuzz). Their own crate and lock file, sharing this target directory: the
  # dependencies' and sim-wasm's builds above are reused.
  cargo test --release --manifest-path sim-wasm/fuzz/Cargo.toml || return 1
  # The wgpu retina against the CPU one, on Mesa's lavapipe (a CPU Vulkan driver).
  # Its own build directory: switching one directory between feature sets rebuilds the crate each run.
  CARGO_TARGET_DIR="$CARGO_TARGET_DIR/gpu" HOMUNCULUS_REQUIRE_GPU=1 cargo test --release -p sim-wasm --features gpu --test retina_gpu
}
layer_wasm() {
  wasm-pack test --headless --chrome --chromedriver "$CHROMEDRIVER" --release sim-wasm --test wasm || return 1
  # The WebGPU retina against the CPU one in Chromium, on SwiftShader (flags: sim-wasm/webdriver.json).
  # Its own target directory: the crate's cdylib output is not named by features, so one shared
  # with the build above would recompile the crate (minutes) at every switch.
  CARGO_TARGET_DIR="$CARGO_TARGET_DIR/webgpu" HOMUNCULUS_REQUIRE_GPU=1 WASM_BINDGEN_TEST_TIMEOUT=120 wasm-pack test --headless --chrome --chromedriver "$CHROMEDRIVER" --release sim-wasm --features gpu --test wasm_gpu
}
layer_vitest() { build_wasm && npx tsc -p . && npx vitest run; }
layer_playwright() { build_wasm && npx vite build --logLevel warn && CI=1 npx playwright test; }
layer_pytest() {
  build_python || return 1
  # The tiny training pipeline runs inside pytest (test_pipeline.py) into $tiny; the browser's
  # onnxruntime-web must then reproduce Python onnxruntime on those fresh models.
  local tiny
  tiny=$(mktemp -d -t homunculus-tiny-XXXXXX)
  (cd training && HOMUNCULUS_TINY_OUT=$tiny "$VENV/bin/python" -m pytest -q -s -p no:cacheprovider) || { rm -rf "$tiny"; return 1; }
  HOMUNCULUS_MODELS_DIR=$tiny npx vitest run tests/unit/model_parity.test.ts
  local rc=$?
  rm -rf "$tiny"
  return $rc
}

# Two simulated minutes of the soak (scripts/soak.mjs) with the shipped networks: no NaN, no
# error, a flat heap; the hour-long record is in docs/records/.
layer_soak() { build_wasm && node --expose-gc scripts/soak.mjs --minutes 2 --seed 2 --controllers dnn > /dev/null; }

for layer in "${layers[@]}"; do
  case $layer in
    layout | cargo | wasm | vitest | playwright | pytest | soak) run_layer "$layer" "layer_$layer" ;;
    *) die "unknown test layer '$layer' (choose from: layout cargo wasm vitest playwright pytest soak)" ;;
  esac
done

log "── summary ──"
for layer in "${layers[@]}"; do printf '  %-11s %s\n' "$layer" "${result[$layer]}" >&2; done
exit $failed
