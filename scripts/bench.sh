#!/usr/bin/env bash
# npm run bench [-- --json]: native, wasm and (where installed) MuJoCo measurements of the
# simulator, printed as a table; with --json, one JSON object last.
source "$(dirname "$0")/lib.sh"
json=0
for arg in "$@"; do
  case $arg in
    --json) json=1 ;;
    *) die "unknown option '$arg' (use --json)" ;;
  esac
done
ensure_npm
build_wasm
log "native measurements (cargo run --release --example bench)"
native=$(cargo run --release --quiet -p sim-wasm --example bench)
log "GPU retina on this machine's Vulkan adapter (cargo run --features gpu)"
gpu=$(CARGO_TARGET_DIR="$CARGO_TARGET_DIR/gpu" cargo run --release --quiet -p sim-wasm --features gpu --example bench 2>/dev/null | node -e 'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>{const o=JSON.parse(s);console.log(JSON.stringify({gpu_adapter:o.gpu_adapter,gpu_rays_per_s:o.gpu_rays_per_s,gpu_raycast_ms_102400x2:o.gpu_raycast_ms_102400x2}))})' || echo '{}')
log "wasm measurements (node scripts/bench_wasm.mjs)"
wasm=$(node scripts/bench_wasm.mjs)
log "the shipped controllers in onnxruntime-web (node scripts/bench_nets.mjs)"
nets=$(node scripts/bench_nets.mjs)
mujoco='{}'
if build_python && "$VENV/bin/python" -c 'import mujoco' 2>/dev/null; then
  log "MuJoCo on the same model (to_mjcf)"
  mujoco=$("$VENV/bin/python" scripts/bench_mujoco.py)
fi
log "the built site in headless Chromium, cold and warm (node scripts/bench_page.mjs)"
[ -f dist/homunculus-sim.js ] || npx vite build --logLevel warn
page=$(node scripts/bench_page.mjs || echo '{}')
node scripts/bench_report.mjs "$json" "$native" "$wasm" "$mujoco" "$gpu" "$nets" "$page"
