#!/usr/bin/env bash
# Installs what is missing, builds the release and the sanitizer (ASan + UBSan) configurations,
# and runs the whole test suite under both; then the fuzzers for about a minute (ASan + UBSan)
# and the threaded parts' tests under ThreadSanitizer (docs/testing.md). GLOW_SKIP_ASAN=1 runs
# the release suite only. Each phase prints its wall time.
set -euo pipefail
cd "$(dirname "$0")/.."
phase() {  # phase NAME COMMAND...: runs it and says how long it took
  local name=$1 start=$SECONDS
  shift
  "$@"
  echo "test.sh: $name took $((SECONDS - start)) s"
}
phase install-deps scripts/install-deps.sh
phase "release build" scripts/build.sh release
phase "release tests" ctest --test-dir build/release --output-on-failure -j 2
if [[ "${GLOW_SKIP_ASAN:-0}" != 1 ]]; then
  phase "asan build" scripts/build.sh asan
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    phase "asan tests" ctest --test-dir build/asan --output-on-failure -j 2
  phase "fuzz build" scripts/build.sh fuzz
  phase "fuzzing" scripts/fuzz.sh 8
  phase "tsan build" scripts/build.sh tsan
  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions="$PWD/tests/tsan.supp" \
    phase "tsan tests" ctest --test-dir build/tsan --output-on-failure -j 2
fi
