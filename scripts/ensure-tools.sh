#!/usr/bin/env bash
# Installs what fuzzyarm's build and tests need, skipping what is already there.
#   bash scripts/ensure-tools.sh web    # wasm32 target, Trunk, wasm-bindgen-cli (to serve the web app)
#   bash scripts/ensure-tools.sh test   # all of that, plus clippy/rustfmt, the wasm32-wasip1
#                                       # target, Debian packages
#                                       # (Chromium, Xvfb, Mesa/lavapipe, ImageMagick) and npm tools
# Versions are pinned: Trunk 0.21.14 (0.22 needs Rust 1.96), wasm-bindgen-cli exactly the
# wasm-bindgen of Cargo.lock (Trunk runs offline and cannot download either).
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-test}

TRUNK_VERSION=0.21.14
WASM_BINDGEN_VERSION=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/"/, "", $3); print $3; exit }' Cargo.lock)

say() { printf '   %s\n' "$*"; }

command -v cargo >/dev/null || { echo "cargo is missing: install Rust with rustup first" >&2; exit 1; }
if rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "rustup target wasm32-unknown-unknown: present"
else
  rustup target add wasm32-unknown-unknown
fi

if [ "$(trunk --version 2>/dev/null)" = "trunk $TRUNK_VERSION" ]; then
  say "trunk $TRUNK_VERSION: present"
else
  # Unoptimised: it builds in 5 minutes instead of 12, and what it does itself (hashing and
  # copying a few files around cargo and wasm-bindgen) takes under a second either way.
  say "installing trunk $TRUNK_VERSION (about 5 minutes)"
  cargo install trunk --version "$TRUNK_VERSION" --locked --debug
fi

if [ "$(wasm-bindgen --version 2>/dev/null)" = "wasm-bindgen $WASM_BINDGEN_VERSION" ]; then
  say "wasm-bindgen-cli $WASM_BINDGEN_VERSION: present"
else
  # Not --locked: its lock file pins a webpki-roots release this registry lacks.
  say "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (about 5 minutes)"
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" --force
fi

[ "$what" = web ] && exit 0

for component in clippy rustfmt; do
  rustup component list --installed | grep -q "^$component" || rustup component add "$component"
done
# The core compiled to wasm32 for Node's WASI (scripts/wasm-vs-native.sh).
if rustup target list --installed | grep -qx wasm32-wasip1; then
  say "rustup target wasm32-wasip1: present"
else
  rustup target add wasm32-wasip1
fi

# libudev-dev and pkg-config: gilrs (gamepads) in the native build; libasound2-dev: cpal's ALSA
# (the native app's sound); at-spi2-core, python3-pyatspi and D-Bus: the native app's tree read
# as Orca reads it (scripts/atspi-check.sh).
packages=(chromium xvfb xauth mesa-vulkan-drivers libegl-mesa0 libgl1-mesa-dri libvulkan1 imagemagick libudev-dev pkg-config libasound2-dev at-spi2-core python3-pyatspi dbus-daemon dbus-bin)
missing=()
for package in "${packages[@]}"; do
  dpkg -s "$package" >/dev/null 2>&1 || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  say "Debian packages: present"
elif [ "$(id -u)" -eq 0 ]; then
  say "installing Debian packages: ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
else
  echo "missing Debian packages (run as root or install them): ${missing[*]}" >&2
  exit 1
fi

command -v node >/dev/null || { echo "node is missing (the browser test needs Node.js and npm)" >&2; exit 1; }
if [ -d node_modules/playwright-core ] && [ -d node_modules/pngjs ] && [ -d node_modules/scorm-again ] && [ -d node_modules/omggif ] && [ -d node_modules/axe-core ] && [ node_modules/.package-lock.json -nt package-lock.json ]; then
  say "npm packages: present"
else
  npm ci --no-audit --no-fund
fi
