#!/usr/bin/env bash
# The native app's accessibility tree as a Linux screen reader (Orca) reads it: a private
# session bus, the AT-SPI bus with accessibility switched on (as a desktop does when a screen
# reader runs), the app under Xvfb, and scripts/atspi-check.py reading and driving it over
# AT-SPI. Usage: atspi-check.sh BINARY
set -euo pipefail
binary=$1
check=$(dirname "$0")/atspi-check.py
# Its own runtime directory and log, removed on the way out.
runtime=$(mktemp -d)
chmod 700 "$runtime"
log=$(mktemp)
trap 'rm -rf "$runtime" "$log"' EXIT
[ -x /usr/libexec/at-spi-bus-launcher ] || { echo "at-spi2-core is missing (scripts/ensure-tools.sh installs it)" >&2; exit 1; }
status=0
# Without the caller's display: the bus launcher would announce itself on a real desktop.
env -u DISPLAY -u WAYLAND_DISPLAY XDG_RUNTIME_DIR="$runtime" dbus-run-session -- bash -c '
  set -uo pipefail
  /usr/libexec/at-spi-bus-launcher --launch-immediately &
  bus=$!
  # The switch a desktop flips for a screen reader: AccessKit publishes the tree once it is on.
  enabled=no
  for _ in $(seq 50); do
    if dbus-send --session --dest=org.a11y.Bus --print-reply /org/a11y/bus \
      org.freedesktop.DBus.Properties.Set string:org.a11y.Status string:IsEnabled \
      variant:boolean:true >/dev/null 2>&1; then
      enabled=yes
      break
    fi
    sleep 0.2
  done
  if [ "$enabled" != yes ]; then
    echo "the AT-SPI bus never answered: accessibility could not be switched on" >&2
    kill $bus 2>/dev/null
    exit 1
  fi
  status=0
  xvfb-run -a -s "-screen 0 1400x900x24" bash -c "
    \"\$0\" >\"\$1\" 2>&1 &
    app=\$!
    status=0
    /usr/bin/python3 \"\$2\" || status=\$?
    kill \$app 2>/dev/null; wait \$app 2>/dev/null
    exit \$status
  " "$0" "$1" "$2" || status=$?
  kill $bus 2>/dev/null
  exit $status
' "$binary" "$log" "$check" 2> >(grep -v "fd limit" >&2) || status=$?
if [ "$status" -ne 0 ]; then
  echo "the AT-SPI check failed; app log:" >&2
  tail -20 "$log" >&2
  exit 1
fi
