#!/usr/bin/env bash
# CI's second half (.ci/run, after scripts/test.sh; docs/testing.md): the same code under the
# sanitizers and the fuzzers, each in its own build folder beside build/ (ccache-backed):
#   asan     build-asan/  ASan + UBSan (no recovery), the CTest suite minus ASAN_EXCLUDE;
#   asan-ci  build-asan/  the same build, only the CI subset's test programs (target asan_ci:
#                         STEREOVP_ASAN_CI_TESTS, cmake/StereovpTest.cmake), and their tests;
#   tsan     build-tsan/  ThreadSanitizer, the tests of the PNG writer thread;
#   fuzz     build-fuzz/  clang-14 + libFuzzer, each fuzz target for STEREOVP_FUZZ_SECONDS (20 s).
# Usage: scripts/test_sanitizers.sh [asan|asan-ci] [tsan] [fuzz]   (default: asan tsan fuzz)
# Any sanitizer report or fuzzer crash fails the stage (and the script).
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(pwd)}"
# These builds carry -g, for which ccache would also hash the current folder: a fresh clone in
# another place (CI) then compiled every instrumented file again. Without it, debug info names the
# folder of the build that filled the cache; the reports' file:line stay right (relative paths).
export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"
JOBS=${JOBS:-$(nproc)}
# What the asan stage leaves out, and why (a CTest label regex): the Slurm cluster test and the
# package test build and install other things than the code under test.
ASAN_EXCLUDE=${ASAN_EXCLUDE:-"^(slurm|package)$"}
stages=("$@")
[ ${#stages[@]} -gt 0 ] || stages=(asan tsan fuzz)

for stage in "${stages[@]}"; do
  echo "== sanitizers: $stage" >&2
  start=$SECONDS
  case "$stage" in
    asan)
      cmake --preset asan >/dev/null
      cmake --build --preset asan
      ctest --preset asan -j "$JOBS" -LE "$ASAN_EXCLUDE"
      ;;
    asan-ci)
      cmake --preset asan >/dev/null
      cmake --build --preset asan-ci
      ctest --preset asan-ci -j "$JOBS"
      ;;
    tsan)
      cmake --preset tsan >/dev/null
      cmake --build --preset tsan
      ctest --preset tsan -j "$JOBS"
      ;;
    fuzz)
      cmake --preset fuzz >/dev/null
      cmake --build --preset fuzz
      ctest --preset fuzz -j "$JOBS"
      ;;
    *) echo "test_sanitizers: unknown stage '$stage' (asan, asan-ci, tsan, fuzz)" >&2; exit 2 ;;
  esac
  echo "== sanitizers: $stage done in $((SECONDS - start)) s" >&2
done
