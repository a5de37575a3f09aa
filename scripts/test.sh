#!/usr/bin/env bash
# Sets up (packages + build) and runs the whole test suite, then the fast
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
#   scripts/test.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"
phase() { echo "== $1 (at ${SECONDS} s)"; }

phase "build (Release) and full test suite"
"$root/scripts/setup.sh" "$root/build"
phase "Release tests"
ctest --test-dir "$root/build" --output-on-failure -j "$jobs"

phase "fast tests under ASan + UBSan"
# -O1 -g1 (line tables): what ASan recommends, and it compiles in 56 % of the
# CPU time of -O2 -g (mesh_repair.cc: 191 s against 344 s, measured 2026-12-14).
"$root/scripts/setup.sh" "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  -DGIFT_SANITIZE=ON -DGIFT_ONLY_FAST_TESTS=ON
phase "sanitizer tests"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0" \
  ctest --test-dir "$root/build-asan" --output-on-failure -j "$jobs" -L fast
phase "done"
