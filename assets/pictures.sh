#!/usr/bin/env bash
# Regenerates the README's pictures from the program itself:
#   assets/render.png   `tracksteer render` of the default scene (offscreen, any GPU adapter)
#   assets/sandbox.png  the sandbox window on the default scene, under a virtual display
# and the window icon, assets/icon.png (python3 assets/make_icon.py).
#
# Needs: a GPU adapter (Mesa's software Vulkan will do: apt-get install mesa-vulkan-drivers
# libvulkan1), Xvfb and ImageMagick's `import` (apt-get install xvfb imagemagick), python3.
# Run from anywhere: assets/pictures.sh
set -euo pipefail
cd "$(dirname "$0")/.."

python3 assets/make_icon.py
# TRACKSTEER_BIN=path uses a binary already built (any profile draws the same pictures).
bin="${TRACKSTEER_BIN:-}"
if [ -z "$bin" ]; then
  cargo build --release --bin tracksteer
  bin="${CARGO_TARGET_DIR:-target}/release/tracksteer"
fi

scratch="$(mktemp -d)"
mkdir -m 700 "$scratch/run"
XDG_RUNTIME_DIR="$scratch/run" "$bin" render scenes/m113_redwood_7b.toml -o assets/render.png --size 1200x675

# The sandbox: a fresh home (no saved settings, so the built-in default scene and view), a
# virtual screen with no window manager, the 1280 x 720 window in its top-left corner and
# the pointer (at the screen's centre) outside it, a few seconds to start and solve, then
# the window's part of the screen.
display=":$((90 + RANDOM % 9))"
Xvfb "$display" -screen 0 2600x1500x24 -nolisten tcp &
xvfb=$!
trap 'kill ${app:-} "$xvfb" 2>/dev/null || true; rm -rf "$scratch"' EXIT
sleep 2
env -u WAYLAND_DISPLAY DISPLAY="$display" HOME="$scratch" XDG_RUNTIME_DIR="$scratch/run" \
  XDG_DATA_HOME="$scratch/data" "$bin" &
app=$!
sleep "${TRACKSTEER_SHOT_WAIT:-12}"
DISPLAY="$display" import -window root -crop 1280x720+0+0 +repage assets/sandbox.png
echo "wrote assets/render.png, assets/sandbox.png, assets/icon.png"
