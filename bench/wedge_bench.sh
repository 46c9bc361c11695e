#!/usr/bin/env bash
# A 16-point alpha0 wedge of the default scene with `glow wedge` against 16 separate
# `glow render --set /discharge/alpha0=V` runs of the same points (docs/wedge.md).
#   bench/wedge_bench.sh [BUILD_DIR] [WxH] [SPP] [REPEATS]
# Prints each repeat's wall times, then the medians and their ratio, and the load. The wedge
# builds the strands and the surface BVH once and re-solves per point; the separate runs load,
# build and solve everything 16 times. It also checks that both ways give the same pixels.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
resolution=${2:-320x180}
spp=${3:-4}
repeats=${4:-3}
glow="$build/glow"
preset=resources/default.json
values=$(python3 -c "print(','.join(repr(10 * 100 ** (i / 15)) for i in range(16)))")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

now() { date +%s.%N; }
calc() { python3 -c "print($1)"; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

echo "glow wedge vs 16 x glow render: default scene, $resolution, $spp spp, $repeats repeats"
echo "load before: $(uptime)"
wedge_times=() render_times=()
for r in $(seq 1 "$repeats"); do
  rm -rf "$work/wedge" "$work/renders"; mkdir -p "$work/renders"
  t0=$(now)
  "$glow" wedge "$preset" --vary "/discharge/alpha0=$values" --resolution "$resolution" --spp "$spp" \
    -o "$work/wedge" > "$work/wedge.log" 2>&1
  t1=$(now)
  i=0
  for v in ${values//,/ }; do
    "$glow" render "$preset" --set "/discharge/alpha0=$v" --resolution "$resolution" --spp "$spp" \
      -o "$work/renders/$(printf 'point-%04d.exr' $i)" > /dev/null 2>&1
    i=$((i + 1))
  done
  t2=$(now)
  wedge_times+=("$(calc "$t1 - $t0")")
  render_times+=("$(calc "$t2 - $t1")")
  printf 'repeat %d: wedge %.2f s, 16 renders %.2f s\n' "$r" "${wedge_times[-1]}" "${render_times[-1]}"
done
# The same pixels both ways (every channel of every point).
for f in "$work"/renders/*.exr; do
  idiff -q -fail 0 -failpercent 0 -warn 0 "$f" "$work/wedge/$(basename "$f")" > /dev/null ||
    { echo "MISMATCH: $(basename "$f") differs between the wedge and glow render" >&2; exit 1; }
done
w=$(printf '%s\n' "${wedge_times[@]}" | median)
s=$(printf '%s\n' "${render_times[@]}" | median)
printf 'median: wedge %.2f s, 16 renders %.2f s, ratio %.2fx (every point the same pixels both ways)\n' \
  "$w" "$s" "$(calc "$s / $w")"
python3 - "$work/wedge/wedge.json" <<'PY'
import json, sys
points = json.load(open(sys.argv[1]))["points"]
render = sum(p["seconds"] for p in points)
solve = sum(p["solver"]["solve_ms"] for p in points) / 1000
print(f"inside the last wedge: rendering {render:.2f} s, solving {solve:.2f} s over 16 points; "
      f"strands built {sum(p['stages']['strands'] == 'built' for p in points)}x, "
      f"BVH built {sum(p['stages']['surfaces'] == 'built' for p in points)}x")
PY
echo "load after: $(uptime)"
