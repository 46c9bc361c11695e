#!/usr/bin/env bash
# Renders the reference images of bench/denoise_quality_bench.cpp: the default
# scene at 160x90, 4096 spp, with two seeds independent of the preset's own (about two minutes
# each on two cores). Run after a change to resources/default.json or to what the renderer
# computes (not to how fast it computes it); the benchmark names this script when they are stale.
#   scripts/make-denoise-references.sh [path/to/glow]
set -euo pipefail
cd "$(dirname "$0")/.."
glow=${1:-build/release/glow}
for seed in 1001 1002; do
  "$glow" render resources/default.json --resolution 160x90 --spp 4096 --seed "$seed" \
    -o "tests/data/default_scene_160x90_4096spp_seed$seed.exr"
done
