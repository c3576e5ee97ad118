#!/usr/bin/env bash
# Installs what is missing on this machine (skipping what is there), then runs every check CI
# runs: format, clippy on native and wasm32, the core's wasm32 build, all tests, the benchmarks'
# build and the paper comparison. Usage: bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n== %s\n' "$*"; }
started=$SECONDS

step "toolchain: rustup target wasm32-unknown-unknown, clippy, rustfmt"
command -v cargo >/dev/null || { echo "cargo is missing: install Rust with rustup first" >&2; exit 1; }
rustup target list --installed | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown
rustup component list --installed | grep -q '^clippy' || rustup component add clippy
rustup component list --installed | grep -q '^rustfmt' || rustup component add rustfmt

step "format"
cargo fmt --all --check

step "clippy, native, all targets"
cargo clippy --locked --all-targets --no-default-features -- -D warnings

step "clippy, wasm32 core"
cargo clippy --locked --target wasm32-unknown-unknown --no-default-features --lib -- -D warnings

step "build, wasm32 core"
cargo build --locked --target wasm32-unknown-unknown --no-default-features --lib

step "tests, core alone"
cargo test --locked --no-default-features

step "benchmarks build (run them with: cargo bench --bench controllers)"
cargo bench --locked --no-default-features --no-run

step "the paper comparison"
cargo run --locked --release --no-default-features -- compare --preset paper-friction

printf '\n== all checks passed in %d s\n' "$((SECONDS - started))"
