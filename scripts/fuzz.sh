#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz (built by `scripts/build.sh fuzz` into build/fuzz)
# for SECONDS each (default 8: about a minute for the eight, as CI runs them), under ASan + UBSan.
#   scripts/fuzz.sh [SECONDS] [TARGET...]
# Each target starts from its seed corpus: tests/fuzz/corpus/<target>/ and the crash regressions
# of tests/fuzz/regressions/<target>/ in the repo, plus, when ../shared is there, the inputs of
# ../shared/robustness-cases/ of its format and the shared meshes. New inputs it finds are kept
# in build/fuzz/corpus/<target>/, so a long run continues where the last one stopped.
# Prints one line a target (executions, edges covered, features, corpus size, seconds) and exits
# 1 on the first crash, leaving the input in build/fuzz/artifacts/: copy it to
# tests/fuzz/regressions/<target>/ once the bug is fixed (docs/testing.md "Fuzzing").
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-8}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(preset obj off ply stl om image pipeline)
shared=../shared
mkdir -p build/fuzz/artifacts

# The shared inputs each target starts from, by extension.
shared_inputs() {
  case "$1" in
    preset) ls "$shared"/robustness-cases/*.json resources/*.json 2>/dev/null ;;
    obj) ls "$shared"/robustness-cases/*.obj "$shared"/meshes/*.obj 2>/dev/null ;;
    off|ply|stl|om) ls "$shared"/robustness-cases/*."$1" "$shared"/meshes/*."$1" 2>/dev/null ;;
  esac || true
}

printf '%-9s %12s %10s %8s %8s %8s\n' target execs exec/s edges features corpus
for t in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$t
  mkdir -p "$corpus"
  cp -n tests/fuzz/corpus/"$t"/* "$corpus"/ 2>/dev/null || true
  cp -n tests/fuzz/regressions/"$t"/* "$corpus"/ 2>/dev/null || true
  for f in $(shared_inputs "$t"); do cp -n "$f" "$corpus"/ 2>/dev/null || true; done
  log=build/fuzz/$t.log
  # -rss_limit_mb: a target must stay within 2 GB whatever the input (the readers' memory checks
  # run against a 256 MiB budget set by the target itself). -timeout: 10 s an input is a hang.
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      build/fuzz/fuzz_"$t" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -artifact_prefix=build/fuzz/artifacts/"$t"- -print_final_stats=1 > "$log" 2>&1; then
    tail -40 "$log" >&2
    echo "fuzz_$t found a crash: build/fuzz/artifacts/$t-*" >&2
    exit 1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$')
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  edges=$(grep -o 'cov: [0-9]*' <<< "$last" | grep -o '[0-9]*')
  features=$(grep -o 'ft: [0-9]*' <<< "$last" | grep -o '[0-9]*')
  size=$(grep -o 'corp: [0-9]*' <<< "$last" | grep -o '[0-9]*')
  printf '%-9s %12s %10s %8s %8s %8s\n' "$t" "$execs" "$rate" "$edges" "$features" "$size"
done
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, no crash"
