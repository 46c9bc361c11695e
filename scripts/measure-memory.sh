#!/usr/bin/env bash
# Measures what the memory limits of docs/preset.md "Files and limits" are computed from: the
# peak resident memory of `glow` (GNU time's %M) at two sizes of one setting, everything else
# equal, so the difference over the size difference is the cost of one element. Compare with the
# estimates the refusals use (engine/render/film.cpp, io/mesh_readers/mesh_builder.h,
# strands/strand_set.cpp, discharge/glow_field.cpp).
#   scripts/measure-memory.sh [build/release]
set -euo pipefail
cd "$(dirname "$0")/.."
glow=${1:-build/release}/glow
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
peak() { /usr/bin/time -f %M "$@" 2>&1 >/dev/null | tail -1; }  # KiB

preset() {  # preset(meshes json, discharge json)
  cat > "$tmp/p.json" <<EOF
{"format": "glow-preset", "version": 1, "camera": {"position": [0, 1, 4], "target": [0, 0, 0]},
 "render": {"width": 16, "height": 16, "max_depth": 2}, "discharge": $2, "meshes": $1}
EOF
  echo "$tmp/p.json"
}
slope() {  # slope(name, elements a, KiB a, elements b, KiB b)
  awk -v n="$1" -v a="$2" -v ka="$3" -v b="$4" -v kb="$5" \
    'BEGIN { printf "%-34s %10.1f bytes each (%d -> %d: %.0f -> %.0f MiB peak)\n", n, (kb - ka) * 1024 / (b - a), a, b, ka / 1024, kb / 1024 }'
}

echo "glow memory, $(date -u +%Y-%m-%d), load $(cut -d' ' -f1-3 /proc/loadavg)"
p=$(preset '[{"source": {"procedural": "cube"}}]' '{}')
a=$(peak "$glow" render "$p" --spp 1 --denoise --resolution 512x512 -o "$tmp/a.exr")
b=$(peak "$glow" render "$p" --spp 1 --denoise --resolution 1536x1536 -o "$tmp/b.exr")
slope "film pixel (render --denoise, EXR)" $((512 * 512)) "$a" $((1536 * 1536)) "$b"

mesh() { preset "[{\"source\": {\"procedural\": \"sphere\", \"subdivisions\": $1}, \"strands\": {\"count\": 10}}]" '{}'; }
a=$(peak "$glow" render "$(mesh 6)" --spp 1 -o "$tmp/m.exr")
b=$(peak "$glow" render "$(mesh 8)" --spp 1 -o "$tmp/m.exr")
slope "mesh triangle (+1/2 vertex)" $((20 * 4 ** 6)) "$a" $((20 * 4 ** 8)) "$b"

strands() { preset "[{\"source\": {\"procedural\": \"chamfered_box\"}, \"strands\": {\"count\": $1}}]" '{"solver": {"steps": 1}}'; }
a=$(peak "$glow" render "$(strands 100000)" --spp 1 -o "$tmp/s.exr")
b=$(peak "$glow" render "$(strands 400000)" --spp 1 -o "$tmp/s.exr")
slope "strand (render, 2 table nodes)" 100000 "$a" 400000 "$b"
a=$(peak "$glow" strands "$(strands 100000)" --out "$tmp/s.json")
b=$(peak "$glow" strands "$(strands 400000)" --out "$tmp/s.json")
slope "strand (glow strands)" 100000 "$a" 400000 "$b"

steps() { preset '[{"source": {"procedural": "chamfered_box"}, "strands": {"count": 1000}}]' "{\"solver\": {\"steps\": $1}}"; }
a=$(peak "$glow" render "$(steps 100)" --spp 1 -o "$tmp/t.exr")
b=$(peak "$glow" render "$(steps 2000)" --spp 1 -o "$tmp/t.exr")
slope "table node (1000 strands x steps)" $((1000 * 101)) "$a" $((1000 * 2001)) "$b"
