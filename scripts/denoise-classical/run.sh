#!/usr/bin/env bash
# Classical denoisers against issue 5's 16x criterion (docs/denoiser.md, "Classical filters and a
# truth-guided bound"): renders the default scene at the references' 160x90 (16 spp seeds 1-8, raw
# and with `--denoise`; 8 half-buffer pairs of 8 spp; 256 spp seeds 1-4; 64 one-sample images),
# then prints the raw figures (baseline.py), the best settings of each filter on more seeds
# (final.py: dual-buffer NL-means, NFOR-style regression, joint bilateral, hybrids) and the bound
# of a bilateral filter guided by the second reference (oracle3.py). RMSE of linear RGB against
# tests/data/default_scene_160x90_4096spp_seed1001.exr. About 6 minutes on 2 cores.
#   scripts/denoise-classical/run.sh [BUILD_DIR]      (default build/release; renders in
#                                                       $GLOW_TRIAL_DIR, default out/denoise-classical)
# The sweeps that chose the settings: nlm_trial.py, nfor_trial.py 2, bil_trial.py emission|scattered,
# oracle.py. Needs /usr/bin/python3 with numpy (python3-numpy; PYTHON overrides) and oiiotool (openimageio-tools).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$repo/build/release}" && pwd)
export GLOW_TRIAL_DIR=${GLOW_TRIAL_DIR:-$repo/out/denoise-classical}
# Debian's python3 (python3-numpy), not whatever python3 comes first on PATH.
py=${PYTHON:-/usr/bin/python3}
"$py" -c 'import numpy' 2> /dev/null || { echo "run.sh: $py has no numpy (apt-get install python3-numpy, or set PYTHON)" >&2; exit 1; }
r=$GLOW_TRIAL_DIR/r
mkdir -p "$r"
render() {  # SPP SEED FILE [FLAGS]
  [[ -f "$r/$3" ]] || "$build/glow" render "$repo/resources/default.json" --spp "$1" --resolution 160x90 --seed "$2" \
      -o "$r/$3" "${@:4}" > /dev/null 2> "$r/render.log" || { cat "$r/render.log" >&2; exit 1; }
}
for s in 1 2 3 4 5 6 7 8; do render 16 $s s16_$s.exr; render 16 $s d16_$s.exr --denoise; done
for s in $(seq 101 116); do render 8 $s s8_$s.exr; done
for s in 1 2 3 4; do render 256 $s s256_$s.exr; done
for k in $(seq 0 63); do render 1 $((3000 + k)) s1_$((3000 + k)).exr; done
cd "$here"
for step in baseline.py "final.py 4" oracle3.py; do echo "== $step"; "$py" $step; done
