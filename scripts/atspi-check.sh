#!/usr/bin/env bash
# The native app's accessibility tree as a Linux screen reader (Orca) reads it: a private
# session bus, the AT-SPI bus with accessibility switched on (as a desktop does when a screen
# reader runs), the app under Xvfb, and scripts/atspi-check.py reading and driving it over
# AT-SPI. Usage: atspi-check.sh BINARY
set -euo pipefail
binary=$1
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/fuzzyarm-xdg}
mkdir -p "$XDG_RUNTIME_DIR"
log=$(mktemp)
dbus-run-session -- bash -c '
  set -euo pipefail
  /usr/libexec/at-spi-bus-launcher --launch-immediately &
  bus=$!
  # The switch a desktop flips for a screen reader: AccessKit publishes the tree once it is on.
  for _ in $(seq 50); do
    dbus-send --session --dest=org.a11y.Bus --print-reply /org/a11y/bus \
      org.freedesktop.DBus.Properties.Set string:org.a11y.Status string:IsEnabled \
      variant:boolean:true >/dev/null 2>&1 && break
    sleep 0.2
  done
  xvfb-run -a -s "-screen 0 1400x900x24" bash -c "
    \"\$0\" >\"\$1\" 2>&1 &
    app=\$!
    status=0
    /usr/bin/python3 \"\$2\" || status=\$?
    kill \$app 2>/dev/null; wait \$app 2>/dev/null || true
    exit \$status
  " "$0" "$1" "$2"
  status=$?
  kill $bus 2>/dev/null || true
  exit $status
' "$binary" "$log" "$(dirname "$0")/atspi-check.py" 2> >(grep -v "fd limit" >&2) || {
  echo "the AT-SPI check failed; app log:" >&2
  tail -20 "$log" >&2
  exit 1
}
