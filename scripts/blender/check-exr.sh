#!/usr/bin/env bash
# Issue 14's check that Blender reads every pass of glow's EXR (not a CI test: Debian's blender
# is not a build dependency). Renders a small default scene with --denoise, opens it in Blender's
# compositor (exr_passes.py) and compares the passes Blender lists, with their socket types, to
# the ones glow writes. Exit 0 when they agree.
#   scripts/blender/check-exr.sh [path/to/glow]      (needs: apt-get install blender)
set -euo pipefail
cd "$(dirname "$0")/../.."
glow=${1:-build/release/glow}
command -v blender > /dev/null || { echo "check-exr.sh: needs Debian's blender (apt-get install blender)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$glow" render resources/default.json --resolution 64x36 --spp 2 --denoise --half -o "$out/passes.exr" --quiet
blender -b --factory-startup --python scripts/blender/exr_passes.py -- "$out/passes.exr" 2> /dev/null |
  grep '^BLENDER' | sed 's/^BLENDER //' | tee "$out/seen.txt"
# Blender 3.4 gives every multi-channel pass a Color (RGBA) socket, vectors included, and a
# Value socket to one-channel passes; Combined also gets its Alpha.
cat > "$out/expected.txt" << 'LIST'
image type: MULTILAYER
view layer: ViewLayer
pass: Combined | RGBA
pass: Alpha | VALUE
pass: Noisy Image | RGBA
pass: Depth | VALUE
pass: Normal | RGBA
pass: Denoising Albedo | RGBA
pass: Variance | VALUE
pass: Emit | RGBA
pass: Emit Variance | VALUE
pass: Scattered Variance | VALUE
pass: Surface Albedo | RGBA
pass: Surface Normal | RGBA
pass: Surface Depth | VALUE
pass: Sample Count | VALUE
LIST
missing=$(grep -vxFf "$out/seen.txt" "$out/expected.txt" || true)
extra=$(grep -vxFf "$out/expected.txt" "$out/seen.txt" || true)
if [[ -n "$missing$extra" ]]; then
  echo "FAIL: Blender's passes differ from glow's"
  [[ -n "$missing" ]] && echo "not seen by Blender:" && echo "$missing"
  [[ -n "$extra" ]] && echo "seen by Blender, not expected:" && echo "$extra"
  exit 1
fi
echo "OK: Blender $(blender -b --version 2> /dev/null | head -1 | cut -d' ' -f2) reads every pass: $(grep -c '^pass:' "$out/expected.txt") outputs of view layer ViewLayer"
