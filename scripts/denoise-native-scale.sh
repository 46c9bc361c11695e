#!/usr/bin/env bash
# Issue 5's 16x comparison at the default film's pixel scale (docs/denoiser.md, "A 16x saving"):
# the default scene's camera aimed at the gear and the box, its field of view narrowed so that a
# 240x135 film has the pixel footprint of the default 960x540 film. Renders two 4096-spp
# references (seeds 1001, 1002), a 16-spp and a 256-spp image (seed 5, denoised), and prints the
# RMSE of RGB against the first reference (oiiotool --diff). About 20 minutes on 2 cores.
#   scripts/denoise-native-scale.sh [BUILD_DIR] [OUT_DIR]     (defaults: build/release, out/native-scale)
# Needs python3 (to derive the view from resources/default.json) and oiiotool (openimageio-tools).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v python3 > /dev/null || { echo "denoise-native-scale.sh: needs python3" >&2; exit 1; }
build=${1:-build/release}
out=${2:-out/native-scale}
mkdir -p "$out"
python3 - "$out/view.json" <<'EOF'
import json, math, sys
preset = json.load(open("resources/default.json"))
preset["camera"]["target"] = [-1.1, 1.2, -0.6]
default_width, width = preset["render"]["width"], 240
preset["camera"]["fov_deg"] = 2 * math.degrees(math.atan(math.tan(math.radians(preset["camera"]["fov_deg"] / 2)) * width / default_width))
preset["render"]["width"], preset["render"]["height"] = width, 135
json.dump(preset, open(sys.argv[1], "w"), indent=2)
EOF
# Meshes are procedural, so the preset may live anywhere.
# Progress goes to a log, shown if the render fails.
render() {
  "$build/glow" render "$out/view.json" "$@" > /dev/null 2> "$out/render.log" || { cat "$out/render.log" >&2; exit 1; }
}
for seed in 1001 1002; do [[ -f "$out/ref$seed.exr" ]] || render --spp 4096 --seed "$seed" -o "$out/ref$seed.exr"; done
for spp in 16 256; do render --spp "$spp" --seed 5 --denoise -o "$out/spp$spp.exr"; done
# Channel names: docs/renderer.md "EXR layers" (with --denoise, Combined is the denoised image).
c=ViewLayer.Combined n="ViewLayer.Noisy Image"
rmse() { oiiotool "$1" --ch "$2" --chnames R,G,B "$out/ref1001.exr" --ch "$c.R,$c.G,$c.B" --chnames R,G,B --diff 2>&1 | awk '/RMS error/ {print $4}'; }
echo "reference 1002 vs 1001: $(rmse "$out/ref1002.exr" "$c.R,$c.G,$c.B")"
for spp in 16 256; do
  echo "$spp spp raw: $(rmse "$out/spp$spp.exr" "$n.R,$n.G,$n.B")  denoised: $(rmse "$out/spp$spp.exr" "$c.R,$c.G,$c.B")"
done
