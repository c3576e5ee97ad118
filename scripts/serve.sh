#!/usr/bin/env bash
# Builds the web app and serves it on http://127.0.0.1:8080 (installing Trunk, wasm-bindgen-cli
# and the wasm32 target first if they are missing). Opens a browser where one can be opened.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-tools.sh web
url="http://127.0.0.1:8080/"
echo "fuzzyarm will be at $url (Ctrl-C to stop)"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && command -v xdg-open >/dev/null; then
  (sleep 5; xdg-open "$url" >/dev/null 2>&1 || true) &
fi
exec trunk serve --release
