#!/usr/bin/env bash
# Installs what is missing, builds the sanitizer configuration (ASan + UBSan, with the benchmarks
# compiled) and runs the whole test suite under it; then the fuzzers for about a minute (ASan +
# UBSan) and the threaded parts' tests under ThreadSanitizer (docs/testing.md). This is CI's run.
# The suite runs once, under the sanitizers, which check everything a release run checks and
# memory and undefined behaviour besides; CI has two cores, and a second full build and run of
# the suite in release would take a third of its time (docs/testing.md "What CI runs").
#   GLOW_SKIP_ASAN=1  the release build and the suite on it only (a quick check while working)
#   GLOW_RELEASE=1    the release build and its suite as well, before the rest (before a merge)
# Each phase prints its wall time.
set -euo pipefail
cd "$(dirname "$0")/.."
phase() {  # phase NAME COMMAND...: runs it and says how long it took
  local name=$1 start=$SECONDS
  shift
  "$@"
  echo "test.sh: $name took $((SECONDS - start)) s"
}
release_suite() {
  phase "release build" scripts/build.sh release
  phase "release tests" ctest --test-dir build/release --output-on-failure -j 2
}
phase install-deps scripts/install-deps.sh
if [[ "${GLOW_SKIP_ASAN:-0}" == 1 ]]; then
  release_suite
  exit 0
fi
[[ "${GLOW_RELEASE:-0}" == 1 ]] && release_suite
phase "asan build" scripts/build.sh asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  phase "asan tests" ctest --test-dir build/asan --output-on-failure -j 2
phase "fuzz build" scripts/build.sh fuzz
phase "fuzzing" scripts/fuzz.sh 8
phase "tsan build" scripts/build.sh tsan
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions="$PWD/tests/tsan.supp" \
  phase "tsan tests" ctest --test-dir build/tsan --output-on-failure -j 2
echo "test.sh: all phases took $SECONDS s"
