# Shared set-up for the npm scripts: every ensure_* function installs what is missing, once,
# into a cache outside the repository (so fresh clones and CI reuse it), and does nothing
# when it is already there. Source this file from the repository root.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
HOMUNCULUS_CACHE=${HOMUNCULUS_CACHE:-$HOME/.cache/homunculus}
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$HOMUNCULUS_CACHE/target}
TOOLS=$HOMUNCULUS_CACHE/tools
export PATH="$TOOLS/bin:$HOME/.cargo/bin:$PATH"
mkdir -p "$HOMUNCULUS_CACHE"

# Pinned tool versions. wasm-bindgen-cli must equal the crate's wasm-bindgen version.
WASM_PACK_VERSION=0.15.1
WASM_BINDGEN_VERSION=$(sed -n 's/^wasm-bindgen = "=\(.*\)"/\1/p' sim-wasm/Cargo.toml)
CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
CHROMEDRIVER=${CHROMEDRIVER:-/usr/bin/chromedriver}

log() { printf '\033[1m[homunculus]\033[0m %s\n' "$*" >&2; }
die() { printf '\033[1;31m[homunculus] error:\033[0m %s\n' "$*" >&2; exit 1; }

# The cargo target dir is shared by every checkout (a fresh clone reuses the dependencies'
# builds), but cargo judges a workspace member up to date by file times alone: once another
# checkout has built sim-wasm there, edits made here before that build look built. So when
# another checkout built last, this one's sim-wasm files are touched (their contents stay):
# sim-wasm rebuilds, about 20 s per profile, and the dependencies stay built.
claim_target_dir() {
  local stamp=$CARGO_TARGET_DIR/.homunculus-checkout
  mkdir -p "$CARGO_TARGET_DIR"
  if [ "$(cat "$stamp" 2>/dev/null)" != "$ROOT" ]; then
    find sim-wasm -path sim-wasm/pkg -prune -o -type f -print0 | xargs -0 touch
    echo "$ROOT" > "$stamp"
  fi
}
claim_target_dir

need() { command -v "$1" >/dev/null 2>&1 || die "$1 not found: $2"; }

# Runs a command with its output in a log file; on failure shows the log and stops.
quietly() {
  local what=$1; shift
  local logfile
  logfile=$(mktemp -t homunculus.XXXXXX)
  if ! "$@" >"$logfile" 2>&1; then
    cat "$logfile" >&2
    rm -f "$logfile"
    die "$what failed"
  fi
  rm -f "$logfile"
}

# npm dependencies, when node_modules is missing or was installed from another lock file.
ensure_npm() {
  need node "install Node.js >= 20"
  need npm "install npm"
  local stamp=node_modules/.homunculus-lock-sha want
  want=$(sha256sum package-lock.json | cut -d' ' -f1)
  if [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
    log "installing npm dependencies (npm ci)"
    npm ci --no-audit --no-fund --loglevel=error
    echo "$want" > "$stamp"
  fi
}

ensure_wasm_target() {
  need rustup "install Rust with rustup (https://rustup.rs)"
  rustup target list --installed | grep -qx wasm32-unknown-unknown || {
    log "adding the wasm32-unknown-unknown Rust target"
    rustup target add wasm32-unknown-unknown
  }
}

# wasm-pack and wasm-bindgen-cli built from crates.io into $TOOLS (once; ~10 minutes cold).
ensure_wasm_tools() {
  ensure_wasm_target
  if [ "$("$TOOLS/bin/wasm-pack" --version 2>/dev/null)" != "wasm-pack $WASM_PACK_VERSION" ]; then
    log "building wasm-pack $WASM_PACK_VERSION into $TOOLS (once, ~4 min)"
    cargo install wasm-pack --version "$WASM_PACK_VERSION" --locked --root "$TOOLS" --quiet
  fi
  if [ "$("$TOOLS/bin/wasm-bindgen" --version 2>/dev/null)" != "wasm-bindgen $WASM_BINDGEN_VERSION" ]; then
    log "building wasm-bindgen-cli $WASM_BINDGEN_VERSION into $TOOLS (once, ~6 min)"
    # Not --locked: its lock file pins a webpki-roots release that the registry no longer serves.
    cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" --root "$TOOLS" --quiet --force
  fi
}

# Debian's chromium and chromedriver (wasm-pack's headless tests, Playwright) and Mesa's
# lavapipe Vulkan driver (the wgpu retina tests on the CPU).
LAVAPIPE_ICD=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
ensure_chromium() {
  [ -x "$CHROMIUM" ] && [ -x "$CHROMEDRIVER" ] && [ -f "$LAVAPIPE_ICD" ] && return 0
  log "installing Debian chromium, chromium-driver and mesa-vulkan-drivers"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq chromium chromium-driver mesa-vulkan-drivers >/dev/null \
    || die "could not install chromium/mesa; install the Debian packages chromium, chromium-driver and mesa-vulkan-drivers, or set CHROMIUM and CHROMEDRIVER"
}

# The Python venv, outside the repo, keyed by the requirements file.
ensure_venv() {
  need python3 "install Python ≥ 3.9"
  local key
  key=$(sha256sum training/requirements.txt | cut -c1-12)
  VENV=$HOMUNCULUS_CACHE/venv-$key
  if [ ! -f "$VENV/.complete" ]; then
    log "creating the Python environment $VENV"
    rm -rf "$VENV"
    python3 -m venv "$VENV"
    "$VENV/bin/pip" install --quiet --disable-pip-version-check -r training/requirements.txt
    touch "$VENV/.complete"
  fi
  export VIRTUAL_ENV=$VENV
}

# The browser package sim-wasm/pkg (cargo rebuilds only what changed).
build_wasm() {
  ensure_wasm_tools
  log "building the wasm package (sim-wasm/pkg)"
  quietly "the wasm build (wasm-pack build sim-wasm)" wasm-pack build sim-wasm --target web --out-dir pkg --release
}

# The Python module homunculus_sim, installed into the venv.
build_python() {
  ensure_venv
  log "building the Python module homunculus_sim"
  quietly "the Python build (maturin develop)" "$VENV/bin/maturin" develop --release --manifest-path sim-wasm/Cargo.toml
}
