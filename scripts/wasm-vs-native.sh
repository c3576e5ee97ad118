#!/usr/bin/env bash
# The core's 10 s runs natively and compiled to wasm32 with the web build's profile
# (wasm-release: the core at opt-level 3, the rest "z", fat LTO), run under Node's WASI, printed
# side by side with the ratio. Usage: bash scripts/wasm-vs-native.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --locked --quiet --release -p fuzzyarm-bench --bin ten_seconds
cargo build --locked --quiet --profile wasm-release --target wasm32-wasip1 -p fuzzyarm-bench --bin ten_seconds
native=$(target/release/ten_seconds)
wasm=$(node --no-warnings scripts/wasi-run.mjs target/wasm32-wasip1/wasm-release/ten_seconds.wasm)
awk 'NR == FNR { wasm[$1] = $2; next }
     FNR == 1 { printf "%-14s %10s %10s %8s\n", "controller", "native ms", "wasm ms", "ratio" }
     { printf "%-14s %10s %10s %7.2fx\n", $1, $2, wasm[$1], wasm[$1] / $2 }' \
    <(printf '%s\n' "$wasm") <(printf '%s\n' "$native")
