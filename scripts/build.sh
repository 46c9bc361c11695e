#!/usr/bin/env bash
# Configures and builds one configuration: release (default), asan (ASan + UBSan), fuzz (the
# libFuzzer targets, clang, ASan + UBSan) or tsan (ThreadSanitizer, the threaded parts' tests).
#   scripts/build.sh [release|asan|fuzz|tsan] [extra cmake args...]
set -euo pipefail
cd "$(dirname "$0")/.."
config=${1:-release}; shift || true
case "$config" in
  release) flags=(-DCMAKE_BUILD_TYPE=Release) ;;
  asan) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLOW_SANITIZE=ON) ;;
  fuzz) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLOW_BUILD_FUZZERS=ON -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++) ;;
  tsan) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLOW_TSAN=ON -DGLOW_BUILD_BENCH=OFF -DGLOW_BUILD_EDITOR=OFF -DGLOW_BUILD_PYTHON=OFF) ;;
  *) echo "usage: scripts/build.sh [release|asan|fuzz|tsan]" >&2; exit 2 ;;
esac
# The sanitizer builds keep line tables only (-g1) and optimise at -O1, as the sanitizers' own
# documentation recommends: their reports still name file and line, and
# the compile and link take much less time and disk than full debug information.
# They are CI's builds, made from scratch, so they compile in unity batches of eight files: each
# header (gtest's, CLI11's, the engine's) is parsed and instantiated once per batch, not per file
# (the asan build: 814 s -> 364 s on two cores, docs/testing.md "What CI runs"). The release
# build, the one developers rebuild file by file, does not, and so catches a missing include.
case "$config" in
  asan|fuzz|tsan) flags+=("-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
                          -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8) ;;
esac
targets=()
# TSan: only the threaded parts' tests (tests/CMakeLists.txt, docs/testing.md).
[[ "$config" == tsan ]] && targets=(--target glow_thread_tests)
cmake -S . -B "build/$config" -G Ninja "${flags[@]}" "$@" > /dev/null
cmake --build "build/$config" -j "$(nproc)" "${targets[@]}"
