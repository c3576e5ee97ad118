#!/usr/bin/env bash
# Starts the native app under Xvfb (wgpu on lavapipe), takes a screenshot after a few seconds and
# fails if the window is blank or the app died. Usage: native-screenshot.sh BINARY OUT.png
set -euo pipefail
binary=$1
out=$2
mkdir -p "$(dirname "$out")"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/fuzzyarm-xdg}
mkdir -p "$XDG_RUNTIME_DIR"
log=$(mktemp)
xvfb-run -a -s "-screen 0 1400x900x24" bash -c '
  "$0" >"$2" 2>&1 &
  app=$!
  sleep 8
  kill -0 $app 2>/dev/null || { echo "the app exited early:"; cat "$2"; exit 1; }
  import -window root "$1"
  kill $app; wait $app 2>/dev/null || true
' "$binary" "$out" "$log"
colours=$(convert "$out" -format %k info:)
echo "   $out: $colours colours"
if [ "$colours" -lt 200 ]; then
  echo "the native window looks blank ($colours colours); app log:" >&2
  cat "$log" >&2
  exit 1
fi
