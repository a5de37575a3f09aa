#!/usr/bin/env bash
# Sets up (packages + build) and runs the whole test suite: the tests not
# labelled fast in a Release build, then the fast ones under AddressSanitizer +
# UndefinedBehaviorSanitizer (GIFT_TEST_FAST_IN_RELEASE=1: in Release too).
#   scripts/test.sh
# Each phase line gives the elapsed wall seconds and the CPU seconds (user +
# sys of all the commands run so far): CI's split of its time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
cpu_times="$(mktemp)"
trap 'rm -f "$cpu_times"' EXIT
phase() {
  times > "$cpu_times"  # here, not in a subshell: a subshell's children's times start at 0
  local cpu
  cpu="$(awk 'NR == 2 { split($1, u, /[ms]/); split($2, s, /[ms]/); printf "%.0f", 60 * (u[1] + s[1]) + u[2] + s[2] }' "$cpu_times")"
  echo "== $1 (at ${SECONDS} s, CPU ${cpu} s)"
}

# Every test runs once: the tests not labelled fast in the Release build,
# the fast ones (70 of 87 programs) under the sanitizers below, which build
# the same sources; compiling and running them in Release too cost ~490 CPU-s
# of compile and ~70 s of tests (2026-12-14), a sixth of CI's time.
# GIFT_TEST_FAST_IN_RELEASE=1 runs them in Release as well (the whole suite there).
fast_in_release="${GIFT_TEST_FAST_IN_RELEASE:-0}"
skip_fast=ON
[[ "$fast_in_release" == 1 ]] && skip_fast=OFF
# The gift command files in two unity batches of 13 (sim/CMakeLists.txt), both builds.
phase "build (Release) and test suite (GIFT_SKIP_FAST_TESTS=$skip_fast)"
"$root/scripts/setup.sh" "$root/build" -DGIFT_SKIP_FAST_TESTS="$skip_fast" -DGIFT_UNITY_CLI_BATCH=13
phase "Release tests"
ctest --test-dir "$root/build" --output-on-failure -j "$jobs"

phase "fast tests under ASan + UBSan"
# -O1 -g1 (line tables): what ASan recommends, and it compiles in 56 % of the
# CPU time of -O2 -g (mesh_repair.cc: 191 s against 344 s, measured 2026-12-14).
# The command files at -O0 (argument glue: a batch compiles in 27 CPU-s against
# 39; sim/CMakeLists.txt); CGAL's mesh_repair.cc not instrumented (72 CPU-s
# against 265; what that gives up: gift/CMakeLists.txt, GIFT_SANITIZE_CGAL).
# UBSan without vptr, alignment, null, pointer-overflow, nonnull-attribute and
# returns-nonnull-attribute: together they cost ~40 % of a sanitized compile
# (laplacian_test.cc 25-26 CPU-s against 15-17, zoomout.cc 16-17 against 9-11,
# 2026-12-15; leaving any one or three out saves little). What stays: integer
# overflow, shifts, division by zero, bounds, object size, bool/enum loads,
# unreachable/return; a null dereference still stops under ASan (SEGV report).
"$root/scripts/setup.sh" "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  -DGIFT_SANITIZE=ON -DGIFT_UBSAN_EXCLUDE=vptr,alignment,null,pointer-overflow,nonnull-attribute,returns-nonnull-attribute \
  -DGIFT_ONLY_FAST_TESTS=ON -DGIFT_CLI_COMPILE_OPTIONS=-O0 -DGIFT_SANITIZE_CGAL=OFF \
  -DGIFT_UNITY_CLI_BATCH=13
phase "sanitizer tests"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0" \
  ctest --test-dir "$root/build-asan" --output-on-failure -j "$jobs" -L fast
phase "done"
