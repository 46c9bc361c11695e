#!/usr/bin/env bash
# Issue 13's measurement, before and after in one run: the time from an edit to the first
# updated pass per edit kind (exposure, camera orbit step, material, strand count, alpha0, mesh
# transform) on the default scene with the live session's render threads running
# (bench/live_edit_bench.cpp), built once against the tree before the stage split ($BASELINE)
# and once against this tree, run alternately; then the drag proxy's frame time in the real
# editor window under Xvfb (glow-editor --script, a 90-frame orbit drag). Prints the table
# docs/editor.md shows, with the load before and after.
#
#   scripts/live-edit-bench.sh [REPS] [ROUNDS]   default 5 edits per kind, 2 rounds per build
#
# The baseline build takes the most time (a Release engine, about 15 minutes on two busy cores);
# it is kept in build/live-edit-bench/baseline for the next run.
set -euo pipefail
cd "$(dirname "$0")/.."
BASELINE=${BASELINE:-c9601de}  # the layering move, the commit before the stage split
REPS=${1:-5}
ROUNDS=${2:-2}
out=build/live-edit-bench
mkdir -p "$out"

if [ ! -d "$out/baseline/build" ]; then
  rm -rf "$out/baseline/src"
  mkdir -p "$out/baseline/src"
  git archive "$BASELINE" | tar -x -C "$out/baseline/src"
  cmake -S "$out/baseline/src" -B "$out/baseline/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGLOW_BUILD_EDITOR=OFF \
    -DGLOW_BUILD_TESTS=OFF -DCMAKE_CXX_FLAGS=-DGLOW_LIVE_BASELINE > /dev/null
fi
# The baseline measures with this tree's bench source (only that file is rebuilt when it changed).
cmp -s bench/live_edit_bench.cpp "$out/baseline/src/bench/live_edit_bench.cpp" ||
  cp bench/live_edit_bench.cpp "$out/baseline/src/bench/"
cmake --build "$out/baseline/build" -j2 --target live_edit_bench
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/release -j2 --target live_edit_bench glow-editor

results="$out/results.jsonl"
: > "$results"
echo "{\"load_before\": \"$(uptime)\"}" >> "$results"
for round in $(seq "$ROUNDS"); do
  "$out/baseline/build/bench/live_edit_bench" --reps "$REPS" | tee -a "$results"
  build/release/bench/live_edit_bench --reps "$REPS" | tee -a "$results"
done

# The drag proxy in the real window: orbit for 90 frames, a screenshot while dragging, release,
# a screenshot of the first traced passes after it. The proxy draws at the viewport's size
# whatever the film's; a 480x270 film keeps the traced passes around it short on a busy machine.
cat > "$out/drag.script" << SCRIPT
overlay off
set /render/width 480
set /render/height 270
wait_passes 2
reset_frame_times
drag_orbit 6 0 90
wait_frames 60
screenshot $out/proxy-drag.png
wait_frames 40
release
wait_passes 2
screenshot $out/after-drag.png
frame_times $out/drag-frames.json
quit
SCRIPT
xvfb-run -a -s '-screen 0 1600x900x24' build/release/glow-editor --size 1600x900 --script "$out/drag.script" \
  | sed -n 's/^frame times //p' | python3 -c 'import json,sys; d=json.loads(sys.stdin.read()); print(json.dumps({"proxy_frames": d["proxy_frames"], "proxy_median_ms": d["proxy_median_ms"], "proxy_p99_ms": d["proxy_p99_ms"], "proxy_cpu_median_ms": d["proxy_cpu_median_ms"], "proxy_cpu_p99_ms": d["proxy_cpu_p99_ms"], "ui_frame_median_ms": d["median_ms"], "ui_frame_p99_ms": d["p99_ms"]}))' \
  | tee -a "$results"
echo "{\"load_after\": \"$(uptime)\"}" >> "$results"
python3 scripts/live-edit-table.py "$results"
