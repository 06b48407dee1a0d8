#!/usr/bin/env bash
# Builds wsdf-slam and runs the whole test suite with CTest.
# Usage: scripts/test.sh            (build/ , RelWithDebInfo)
#        scripts/test.sh --sanitize (build-asan/, AddressSanitizer + UndefinedBehaviorSanitizer)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [[ ${1:-} == --sanitize ]]; then
  build_dir=$root/build-asan
  WSDF_BUILD_TYPE=Debug "$root/scripts/build.sh" "$build_dir" -DWSDF_SANITIZE=ON -DWSDF_BUILD_BENCHMARKS=OFF
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
else
  build_dir=$root/build
  "$root/scripts/build.sh" "$build_dir"
fi
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" --timeout 600
