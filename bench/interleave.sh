#!/bin/bash
# Before and after on a shared, noisy machine: runs two builds of a Google Benchmark binary
# (say render_bench of the parent commit and of this one) alternately, ROUNDS times each, and
# prints every run's median per benchmark, then per binary the median of its rounds' medians and
# the ratio after / before. Interleaving puts both under the same load drift; the load average is
# printed at the start and the end.
#
#   bench/interleave.sh BEFORE AFTER FILTER [ROUNDS]
#   e.g. git worktree add /tmp/before HEAD~1 && cmake -S /tmp/before -B /tmp/before/build -G Ninja \
#          -DGLOW_BUILD_EDITOR=OFF && ninja -C /tmp/before/build render_bench
#        bench/interleave.sh /tmp/before/build/bench/render_bench build/release/bench/render_bench \
#          'BM_DefaultScene_CameraPaths/' 5
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 BEFORE AFTER FILTER [ROUNDS]" >&2
  exit 2
fi
before=$1 after=$2 filter=$3 rounds=${4:-5}
for bin in "$before" "$after"; do
  [ -x "$bin" ] || { echo "$0: $bin: not an executable" >&2; exit 2; }
done
echo "# $(date -u +%FT%TZ), load average $(cut -d' ' -f1-3 /proc/loadavg), $rounds rounds of: $filter"
runs=$(mktemp)
trap 'rm -f "$runs"' EXIT
for round in $(seq "$rounds"); do
  # Each side goes first in every other round, so a drift of the load favours neither.
  order="before after"
  [ $((round % 2)) -eq 0 ] && order="after before"
  for side in $order; do
    bin=$before
    [ "$side" = after ] && bin=$after
    # Medians of 3 repetitions; the time column in the benchmark's own unit.
    "$bin" --benchmark_filter="$filter" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
      --benchmark_min_time=1 2>/dev/null | awk -v side="$side" -v round="$round" \
      '$1 ~ /_median$/ { name = $1; sub(/\/repeats:[0-9]+/, "", name); sub(/\/min_time:[0-9.]+/, "", name);
                         sub(/_median$/, "", name); print side, round, name, $2, $3 }' | tee -a "$runs"
  done
done
echo "# load average at the end $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# benchmark: median over rounds before, after (unit), after / before"
awk '
  { key = $3; unit[key] = $5; v[$1, key, ++n[$1, key]] = $4; names[key] = 1 }
  function median(side, key,    m, i, j, t, a) {
    m = n[side, key]
    for (i = 1; i <= m; i++) a[i] = v[side, key, i]
    for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
    return m % 2 ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2
  }
  END {
    for (key in names) {
      if (!n["before", key] || !n["after", key]) { printf "%s: in one binary only\n", key; continue }
      b = median("before", key); a = median("after", key)
      printf "%s: %.4g, %.4g %s, %.3f\n", key, b, a, unit[key], (b > 0 ? a / b : 0)
    }
  }' "$runs" | sort
