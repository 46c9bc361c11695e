#!/usr/bin/env bash
# Issue 14's check that Blender imports glow's hand-off files (not a CI test: Debian's blender is
# not a build dependency): the default scene's strands as OBJ and PLY and its glow as a VDB Volume
# object; prints what Blender made of each and renders the volume with Cycles from the preset's
# camera to docs/images/blender-vdb.png (the picture in docs/handoff.md). --curves-only checks the
# OBJ and PLY strands alone (seconds; the volume's render takes most of an hour on 2 busy cores).
#   scripts/blender/check-handoff.sh [--curves-only] [path/to/glow] [OUT.png]   (needs: apt-get install blender)
set -euo pipefail
cd "$(dirname "$0")/../.."
curves_only=0
if [[ "${1:-}" == --curves-only ]]; then curves_only=1; shift; fi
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
  "$glow" export-vdb "$preset" -o "$out/glow.vdb" --json > "$out/vdb.json"
  grep -E '"(voxel_size|active_voxels)"' "$out/vdb.json"
  vdb=$out/glow.vdb image=$(realpath -m "$png")
fi
blender -b --factory-startup --python scripts/blender/import_handoff.py -- \
  "$preset" "$out/strands.obj" "$out/strands.ply" "$vdb" "$image" 2> /dev/null |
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
echo "OK: Blender imported $strands strands (OBJ and PLY) and the glow volume; rendered $png"
