#!/usr/bin/env bash
# Installs what is missing, builds the release and the sanitizer (ASan + UBSan) configurations,
# and runs the whole test suite under both. GLOW_SKIP_ASAN=1 runs the release suite only.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh release
ctest --test-dir build/release --output-on-failure -j 2
if [[ "${GLOW_SKIP_ASAN:-0}" != 1 ]]; then
  scripts/build.sh asan
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0 \
    ctest --test-dir build/asan --output-on-failure -j 2
fi
