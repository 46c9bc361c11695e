#!/usr/bin/env bash
# The main job: installs what is missing, builds, and opens the editor on the default scene.
# Without a display it renders the default scene headless instead (out/default.exr, .png).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh release
preset=${1:-resources/default.json}
mkdir -p out
if [[ -n "${DISPLAY:-}" && -x build/release/glow-editor ]]; then
  exec build/release/glow-editor "$preset"
elif build/release/glow render --help > /dev/null 2>&1; then
  exec build/release/glow render "$preset" -o out/default.exr --png out/default.png
else
  exec build/release/glow strands "$preset" --out out/strands.json --heatmap out/sharpness.ply
fi
