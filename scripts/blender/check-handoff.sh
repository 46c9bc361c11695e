#!/usr/bin/env bash
# Issue 14's check that Blender imports glow's hand-off files (not a CI test: Debian's blender is
# not a build dependency): the default scene's strands as OBJ and PLY and its glow as a VDB Volume
# object; prints what Blender made of each and renders the volume with Cycles from the preset's
# camera to docs/images/blender-vdb.png (the picture in docs/handoff.md).
#   scripts/blender/check-handoff.sh [path/to/glow] [OUT.png]     (needs: apt-get install blender)
set -euo pipefail
cd "$(dirname "$0")/../.."
glow=${1:-build/release/glow}
png=${2:-docs/images/blender-vdb.png}
command -v blender > /dev/null || { echo "check-handoff.sh: needs Debian's blender (apt-get install blender)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
preset=resources/default.json
"$glow" strands "$preset" -o "$out/strands.obj" --quiet
"$glow" strands "$preset" -o "$out/strands.ply" --quiet
"$glow" export-vdb "$preset" -o "$out/glow.vdb" --json > "$out/vdb.json"
grep -E '"(voxel_size|active_voxels)"' "$out/vdb.json"
strands=$(grep -c '^l ' "$out/strands.obj")
blender -b --factory-startup --python scripts/blender/import_handoff.py -- \
  "$preset" "$out/strands.obj" "$out/strands.ply" "$out/glow.vdb" "$(realpath -m "$png")" 2> /dev/null |
  grep '^BLENDER' | sed 's/^BLENDER //' | tee "$out/seen.txt"
segments=16
grep -q "^obj: .* $((strands * (segments + 1))) vertices, $((strands * segments)) edges" "$out/seen.txt" ||
  { echo "FAIL: Blender's OBJ import is not $strands polylines of $segments segments"; exit 1; }
grep -q "^ply: .* $((strands * (segments + 1))) vertices, $((strands * segments)) edges" "$out/seen.txt" ||
  { echo "FAIL: Blender's PLY import is not $strands polylines of $segments segments"; exit 1; }
grep -q '^vdb grid: emission | VECTOR_FLOAT | 3 channels' "$out/seen.txt" || { echo "FAIL: no RGB emission grid in Blender"; exit 1; }
grep -q '^vdb grid: density | FLOAT | 1 channels' "$out/seen.txt" || { echo "FAIL: no density grid in Blender"; exit 1; }
echo "OK: Blender imported $strands strands (OBJ and PLY) and the glow volume; rendered $png"
