#!/usr/bin/env bash
# Issue 14's check that Blender imports glow's hand-off files (not a CI test: Debian's blender is
# not a build dependency): the default scene's strands as OBJ and PLY and its glow as a VDB Volume
# object; prints what Blender made of each and renders the volume (with the strands) from the
# preset's camera to docs/images/blender-vdb.png (the picture in docs/handoff.md). --curves-only
# checks the OBJ and PLY strands alone (seconds). --engine eevee (the default: 960x540, about
# 4 minutes on 2 busy cores, the VDB exported with --voxel 0.006, since EEVEE makes each grid a
# dense 3D texture) or cycles (480x270, the default voxel, most of an hour). --voxel SIZE: another
# voxel size for the export.
#   scripts/blender/check-handoff.sh [--curves-only] [--engine eevee|cycles] [--voxel SIZE] [path/to/glow] [OUT.png]
#   (needs: apt-get install blender)
set -euo pipefail
cd "$(dirname "$0")/../.."
curves_only=0 engine=eevee voxel=
while (($#)); do
  case "$1" in
    --curves-only) curves_only=1; shift ;;
    --engine) engine=$2; shift 2 ;;
    --voxel) voxel=$2; shift 2 ;;
    *) break ;;
  esac
done
case "$engine" in
  eevee) voxel=${voxel:-0.006} ;;
  cycles) ;;
  *) echo "check-handoff.sh: --engine is eevee or cycles, not $engine" >&2; exit 1 ;;
esac
glow=${1:-build/release/glow}
png=${2:-docs/images/blender-vdb.png}
command -v blender > /dev/null || { echo "check-handoff.sh: needs Debian's blender (apt-get install blender)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
preset=resources/default.json
segments=16
"$glow" strands "$preset" -o "$out/strands.obj" --segments "$segments" --json > "$out/strands.json"
"$glow" strands "$preset" -o "$out/strands.ply" --segments "$segments" --quiet
strands=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["strands"])' "$out/strands.json")
vdb=- image=-
if ((curves_only == 0)); then
  "$glow" export-vdb "$preset" -o "$out/glow.vdb" ${voxel:+--voxel "$voxel"} --json > "$out/vdb.json"
  grep -E '"(voxel_size|active_voxels)"' "$out/vdb.json"
  vdb=$out/glow.vdb image=$(realpath -m "$png")
fi
blender -b --factory-startup --python scripts/blender/import_handoff.py -- \
  "$preset" "$out/strands.obj" "$out/strands.ply" "$vdb" "$image" "$engine" 2> /dev/null |
  grep '^BLENDER' | sed 's/^BLENDER //' | tee "$out/seen.txt"
# Each strand is segments + 1 points and segments edges, in both formats.
grep -q "^obj: .* $((strands * (segments + 1))) vertices, $((strands * segments)) edges" "$out/seen.txt" ||
  { echo "FAIL: Blender's OBJ import is not $strands polylines of $segments segments"; exit 1; }
grep -q "^ply: .* $((strands * (segments + 1))) vertices, $((strands * segments)) edges" "$out/seen.txt" ||
  { echo "FAIL: Blender's PLY import is not $strands polylines of $segments segments"; exit 1; }
if ((curves_only)); then
  echo "OK: Blender imported $strands strands of $segments segments (OBJ and PLY); volume not checked (--curves-only)"
  exit 0
fi
grep -q '^vdb grid: emission | VECTOR_FLOAT | 3 channels' "$out/seen.txt" || { echo "FAIL: no RGB emission grid in Blender"; exit 1; }
grep -q '^vdb grid: density | FLOAT | 1 channels' "$out/seen.txt" || { echo "FAIL: no density grid in Blender"; exit 1; }
# Upright and in place: the rotated volume's world bounds are the OBJ strands' (Blender's OBJ
# importer converts Y-up to Z-up) to 0.2 (the glow reaches past a strand by its active radius).
python3 - "$out/seen.txt" <<'PY' || { echo "FAIL: the volume is not where Blender put the OBJ strands"; exit 1; }
import ast, re, sys
bounds = {}
for line in open(sys.argv[1]):
    m = re.match(r"(vdb|obj) world bounds: min (\[.*\]) max (\[.*\])", line)
    if m:
        bounds[m[1]] = ast.literal_eval(m[2]) + ast.literal_eval(m[3])
off = max(abs(a - b) for a, b in zip(bounds["vdb"], bounds["obj"]))
print("volume bounds vs strands bounds: %.2f at most" % off)
sys.exit(0 if off < 0.2 else 1)
PY
echo "OK: Blender imported $strands strands (OBJ and PLY) and the glow volume; rendered $png"
