#!/usr/bin/env bash
# Installs what is missing (scripts/ensure-tools.sh), then runs every check CI runs: format,
# clippy on native and wasm32, the architecture check (scripts/architecture.py), the core
# crate's tests (crates/fuzzyarm-core, no GUI crate in its build), the app's, the CLI's and the
# docs' tests (egui_kittest and wgpu snapshots on lavapipe), the web build and its test in
# headless Chromium, a native window under Xvfb and its accessibility tree over AT-SPI, the
# core's speed in wasm32 against native, and the paper comparison. Usage: bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n== %s (%d s)\n' "$*" "$((SECONDS - started))"; }
started=$SECONDS
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/fuzzyarm-xdg}
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"

step "tools"
bash scripts/ensure-tools.sh test

step "format"
cargo fmt --all --check

step "clippy, native, every crate and target, with and without the app"
cargo clippy --locked --workspace --all-targets -- -D warnings
cargo clippy --locked --workspace --all-targets --no-default-features -- -D warnings

step "clippy, wasm32 (the core, and the app)"
cargo clippy --locked --target wasm32-unknown-unknown -p fuzzyarm-core -- -D warnings
cargo clippy --locked --target wasm32-unknown-unknown -p fuzzyarm --lib --bins -- -D warnings

step "architecture, every crate: no import loop, no function over 100 lines, no file over 800, no struct over 12 fields"
python3 scripts/architecture.py --check

step "the core has no GUI or CLI crate among its dependencies"
if cargo tree --locked -p fuzzyarm-core -e normal,dev --prefix none \
    | grep -E '^(eframe|egui[a-z_-]*|wgpu[a-z_-]*|winit|clap|rayon|indicatif|anyhow) '; then
    echo "fuzzyarm-core must not depend on the crates above" >&2
    exit 1
fi

step "tests, the core (crates/fuzzyarm-core)"
cargo test --locked -p fuzzyarm-core

step "tests, the tuner and its worker protocol (crates/fuzzyarm-tune)"
cargo test --locked -p fuzzyarm-tune

step "tests, the hand-written loops the benchmarks measure against (crates/fuzzyarm-bench)"
cargo test --locked -p fuzzyarm-bench

step "tests, the app and the CLI (egui_kittest, wgpu snapshot)"
cargo test --locked -p fuzzyarm

# The benchmarks are compiled (checked) by clippy --all-targets above; run them with
# cargo bench -p fuzzyarm-bench (the core) and cargo bench --bench app_frame (the app).

step "web build (trunk, offline): the app and its batch worker"
trunk build --release
for wasm in dist/*_bg.wasm; do
  printf '   %s: %d bytes, %d gzipped\n' "$wasm" "$(stat -c %s "$wasm")" "$(gzip -9 -c "$wasm" | wc -c)"
done

step "the CLI, release (the web test times the page's sweep against its own)"
cargo build --locked --release --no-default-features

step "web test in headless Chromium"
node tests/web/e2e.mjs dist

step "native window under Xvfb"
bash scripts/native-screenshot.sh target/debug/fuzzyarm target/screenshots/native.png
# A URDF robot in 3-D, opened as a link would open it.
FUZZYARM_LINK='#preset=ur5' bash scripts/native-screenshot.sh target/debug/fuzzyarm target/screenshots/native-ur5.png

step "the native app's accessibility tree over AT-SPI, as Orca reads it"
bash scripts/atspi-check.sh target/debug/fuzzyarm

step "the core in wasm32 (the web build's profile, under Node's WASI and in Chromium) against native"
bash scripts/wasm-vs-native.sh

step "runs as MCAP, read back by Python's mcap and mcap-ros2-support"
bash scripts/mcap-check.sh target/release/fuzzyarm

step "the paper comparison"
cargo run --locked --release --no-default-features -- compare --preset paper-friction

printf '\n== all checks passed in %d s\n' "$((SECONDS - started))"
