#!/usr/bin/env bash
# The core's 10 s runs natively and compiled to wasm32 with the web build's profile
# (wasm-release: the core at opt-level 3, the rest "z", fat LTO), run under Node's WASI and in
# headless Chromium (scripts/wasi-run-chromium.mjs: the engine the page runs in, years newer
# than Node's), printed side by side with the ratios: full runs (the live page's) and batch
# runs (the workers'). This machine's speed drifts within minutes, so the three alternate,
# three rounds of each, and each keeps its fastest median. Usage: bash scripts/wasm-vs-native.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --locked --quiet --release -p fuzzyarm-bench --bin ten_seconds
cargo build --locked --quiet --profile wasm-release --target wasm32-wasip1 -p fuzzyarm-bench --bin ten_seconds
wasm=target/wasm32-wasip1/wasm-release/ten_seconds.wasm
runs=$(mktemp)
trap 'rm -f "$runs"' EXIT
for round in 1 2 3; do
  for mode in full batch; do
    flag=$([ "$mode" = batch ] && echo --batch || true)
    target/release/ten_seconds $flag | sed "s/^/native $mode /" >>"$runs"
    node --no-warnings scripts/wasi-run.mjs "$wasm" $flag | sed "s/^/node $mode /" >>"$runs"
    node scripts/wasi-run-chromium.mjs "$wasm" $flag | sed "s/^/chromium $mode /" >>"$runs"
  done
done
awk '{ key = $1 " " $2 " " $3
       if (!(key in best) || $4 < best[key]) best[key] = $4
       if (!($3 in seen)) { seen[$3] = 1; order[++n] = $3 } }
     END {
       for (m = 1; m <= 2; m++) {
         mode = m == 1 ? "full" : "batch"
         printf "%s runs%s\n", mode, m == 1 ? " (the live page'"'"'s)" : " (the workers'"'"')"
         printf "  %-14s %9s %18s %18s\n", "controller", "native", "Node (WASI)", "Chromium"
         for (k = 1; k <= n; k++) {
           c = order[k]; base = best["native " mode " " c]
           printf "  %-14s %6.1f ms %7.1f ms %6.2fx %7.1f ms %6.2fx\n", c, base,
             best["node " mode " " c], best["node " mode " " c] / base,
             best["chromium " mode " " c], best["chromium " mode " " c] / base
         }
       } }' "$runs"
