#!/usr/bin/env bash
# Builds wsdf-slam and runs the whole test suite with CTest, then names the tests that skipped.
# Usage: scripts/test.sh            (build/, Release -O3 as packagers build it: every test, including the
#                                    hardware-in-loop replays and the `package` test, which builds the .deb)
#        scripts/test.sh --sanitize (build-asan/, AddressSanitizer + UndefinedBehaviorSanitizer at -O1;
#                                    without the `package` test: a package of sanitizer builds is no use)
#        scripts/test.sh --release  (build-release/, Release with install prefix /usr as in the Debian
#                                    package, the tree scripts/package.sh uses; CI does not run it: the default
#                                    suite is the same build type)
# Extra arguments go to ctest (e.g. -R OutputSet).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ctest_args=()
case ${1:-} in
  --sanitize)
    shift
    build_dir=$root/build-asan
    # -O1, as the sanitizers' own documentation advises: a reasonable speed with exact stack traces
    # (-fno-omit-frame-pointer); -O0 made the long searches 10-20x slower than the optimised build.
    WSDF_BUILD_TYPE=Debug "$root/scripts/build.sh" "$build_dir" -DWSDF_SANITIZE=ON -DWSDF_BUILD_BENCHMARKS=OFF \
      "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1" "-DCMAKE_C_FLAGS_DEBUG=-g -O1"
    export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
    # Without the package test (a package of sanitizer builds is no use) and without the HIL label: those
    # replay recordings at 1-4x into the real daemon and expect it to keep up, which an ASan build does not
    # promise. The daemon runs under ASan in DaemonProcessTest, PipelineTest and the server and runtime unit
    # tests. Also without the longest searches, so that CI stays inside its budget (each runs in the default
    # suite; measured at -O0, not yet re-measured at -O1): SlamLoop (~200 s each at -O0), NeverPrunesTheOptimum
    # (~190 s), the CSAIL --slam prefix and the CSAIL relocalisation guard (whole-log front-end runs). The
    # same code runs under ASan in the shorter slam, matching, localisation, relocalisation and saved-state
    # tests (5-25 s each at -O1), and the state loader in its fuzz target.
    ctest_args=(-LE 'package|hil'
                -E '^(SynthCli\.WholeCsailLog|RelocalisationCsail\..*|BothFrontEnds/SlamLoop\..*|BranchAndBoundScanMatcher\.NeverPrunesTheOptimum|CsailSlamPrefix\..*)$')
    ;;
  --release)
    shift
    build_dir=$root/build-release
    WSDF_BUILD_TYPE=Release "$root/scripts/build.sh" "$build_dir" -DCMAKE_INSTALL_PREFIX=/usr \
      -DWSDF_BUILD_BENCHMARKS=OFF
    ctest_args=(-LE hil -E '^SynthCli\.WholeCsailLog$')  # the HIL tests run in the default suite
    ;;
  *)
    build_dir=$root/build
    "$root/scripts/build.sh" "$build_dir"
    ;;
esac
log=$build_dir/ctest-output.txt
rc=0
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" --timeout 600 "${ctest_args[@]}" "$@" \
  2>&1 | tee "$log" || rc=$?
# A test that skips on every run must be visible: name them all.
mapfile -t skipped < <(sed -n 's/^ *[0-9]*\/[0-9]* Test *#[0-9]*: \([^ ]*\) .*\*\*\*Skipped.*/\1/p' "$log" | sort)
if ((${#skipped[@]})); then
  echo "skipped tests (${#skipped[@]}) in $(basename "$build_dir"):"
  printf '  %s\n' "${skipped[@]}"
else
  echo "skipped tests in $(basename "$build_dir"): none"
fi
exit "$rc"
