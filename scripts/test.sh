#!/usr/bin/env bash
# Installs what is missing (scripts/ensure-tools.sh), then runs every check CI runs: format,
# clippy on native and wasm32, the core alone, all tests (UI tests with egui_kittest and a wgpu
# snapshot on lavapipe), the web build and its test in headless Chromium,
# a native window under Xvfb, and the paper comparison. Usage: bash scripts/test.sh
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

step "clippy, native, all targets and features"
cargo clippy --locked --all-targets -- -D warnings
cargo clippy --locked --all-targets --no-default-features -- -D warnings

step "clippy, wasm32 (core alone, and the app)"
cargo clippy --locked --target wasm32-unknown-unknown --no-default-features --lib -- -D warnings
cargo clippy --locked --target wasm32-unknown-unknown --lib --bins -- -D warnings

step "build, wasm32 core alone"
cargo build --locked --target wasm32-unknown-unknown --no-default-features --lib

step "tests, core alone"
cargo test --locked --no-default-features

step "tests, everything (app UI through egui_kittest, wgpu snapshot)"
cargo test --locked

# The benchmarks are compiled (checked) by clippy --all-targets above; run them with cargo bench.

step "web build (trunk, offline)"
trunk build --release
wasm=$(ls dist/*_bg.wasm)
printf '   %s: %d bytes, %d gzipped\n' "$wasm" "$(stat -c %s "$wasm")" "$(gzip -9 -c "$wasm" | wc -c)"

step "web test in headless Chromium"
node tests/web/e2e.mjs dist

step "native window under Xvfb"
bash scripts/native-screenshot.sh target/debug/fuzzyarm target/screenshots/native.png

step "the paper comparison"
cargo run --locked --release --no-default-features -- compare --preset paper-friction

printf '\n== all checks passed in %d s\n' "$((SECONDS - started))"
