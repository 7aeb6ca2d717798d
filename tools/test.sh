#!/usr/bin/env bash
# Builds fxrt and runs its whole test suite through CTest (labels unit and gl; gl tests
# render headless through OSMesa, browser and window tests run under xvfb-run).
#
#   tools/test.sh              build/ (GCC, RelWithDebInfo, benchmarks too), all tests
#   tools/test.sh --sanitize   build-asan/: clang, AddressSanitizer + UndefinedBehaviorSanitizer
#                              (-O1, line tables, no benchmarks), all tests plus a short
#                              deterministic smoke run of each libFuzzer target (label fuzz)
#   CI=true tools/test.sh      both, in this order (what .ci/run does): the plain GCC build
#                              users build (the whole suite, the 1000-edit reload soak with
#                              its memory check, benchmarks compiled), then the ASan + UBSan
#                              pass; either failing fails the run
#   tools/test.sh -- ARGS...   extra arguments for ctest (e.g. -- -L unit, -- -R cli)
#
# After each pass's ctest, tools/check_skips.py reads its JUnit report
# (BUILD_DIR/Testing/ctest-junit.xml) and fails the pass when a test skipped that
# tests/skip_allowlist.txt does not allow to skip.
#
# Installs missing Debian packages first (tools/deps.sh, as root or via sudo). Exits
# non-zero when configuring, building, any test or the skip check of any pass fails.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

passes=(normal)
[ "${CI:-}" = "true" ] && passes=(normal sanitize)
ctest_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --sanitize) passes=(sanitize) ;;
    --) shift; ctest_args+=("$@"); break ;;
    -h|--help) sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "tools/test.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done

"$root/tools/deps.sh"

jobs="$(nproc 2>/dev/null || echo 2)"
# Headless GL: llvmpipe through OSMesa; keep Mesa's thread count bounded on small CI boxes.
export LP_NUM_THREADS="${LP_NUM_THREADS:-$jobs}"

# run_pass NAME BUILD_DIR CMAKE_ARGS...: configure, build, run ctest; returns ctest's status.
run_pass() {
  local name="$1" build_dir="$2"
  shift 2
  local generator=()
  if [ ! -f "$build_dir/CMakeCache.txt" ] && command -v ninja >/dev/null; then
    generator=(-G Ninja)
  fi
  local started=$SECONDS
  echo "== [$name] configure ($build_dir)"
  cmake -S "$root" -B "$build_dir" "${generator[@]}" "$@"
  echo "== [$name] build (-j$jobs)"
  cmake --build "$build_dir" -j"$jobs"
  echo "== [$name] test (built in $((SECONDS - started)) s)"
  local status=0 junit="$build_dir/Testing/ctest-junit.xml"
  rm -f "$junit"
  # A clean clone has no timings for ctest to start the longest tests first with, and a long
  # test started last leaves one core idle; tests/ctest_costs/ holds measured ones (>= 1 s).
  local costs="$build_dir/Testing/Temporary/CTestCostData.txt"
  if [ ! -f "$costs" ] && [ -f "$root/tests/ctest_costs/$name.txt" ]; then
    mkdir -p "$(dirname "$costs")"
    cp "$root/tests/ctest_costs/$name.txt" "$costs"
  fi
  ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" --output-junit "$junit" \
        "${ctest_args[@]}" || status=$?
  if [ "$status" -ne 0 ]; then
    echo "tools/test.sh: [$name] tests FAILED (ctest exit $status); logs: $build_dir/Testing/Temporary/LastTest.log" >&2
  fi
  echo "== [$name] skip check (tests/skip_allowlist.txt)"
  local skips=0
  python3 "$root/tools/check_skips.py" "$junit" "$root/tests/skip_allowlist.txt" || skips=$?
  if [ "$skips" -ne 0 ]; then
    echo "tools/test.sh: [$name] skip check FAILED (exit $skips): see the lines above" >&2
    [ "$status" -eq 0 ] && status=1
  fi
  echo "== [$name] done in $((SECONDS - started)) s"
  return "$status"
}

status=0
for pass in "${passes[@]}"; do
  case "$pass" in
    normal)
      # Everything on, also in a build/ that tools/demo.sh configured with tests and benchmarks off.
      args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DFXRT_BUILD_TESTS=ON -DFXRT_BUILD_BENCHMARKS=ON -DFXRT_BUILD_BROWSER=ON)
      run_pass normal "$root/build" "${args[@]}" || status=1
      ;;
    sanitize)
      # Benchmarks are compiled (and their tests run) by the plain pass, which CI runs first.
      # clang: the same build then also links the libFuzzer targets (fuzz/), whose CTest
      # smoke runs fail the pass on a crash, a leak or a sanitizer report.
      args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DFXRT_BUILD_TESTS=ON -DFXRT_SANITIZE=ON
            -DFXRT_BUILD_BENCHMARKS=OFF
            "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG"
            "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG"
            -DFXRT_FUZZ=ON -DFXRT_FUZZ_SMOKE_SEED="${FXRT_FUZZ_SMOKE_SEED:-1}")
      if [ ! -f "$root/build-asan/CMakeCache.txt" ]; then
        export CC=clang CXX=clang++
      elif ! grep -q '^CMAKE_CXX_COMPILER:FILEPATH=.*clang' "$root/build-asan/CMakeCache.txt"; then
        echo "tools/test.sh: build-asan/ was configured with GCC; the fuzz targets need clang" \
             "(remove build-asan/ to get them)" >&2
        args=("${args[@]/-DFXRT_FUZZ=ON/-DFXRT_FUZZ=OFF}")
      fi
      # Leak reports from Mesa and X11 internals are suppressed (tools/lsan.supp says why
      # for each); fxrt's own code never is.
      export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1}"
      export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tools/lsan.supp:print_suppressions=0}"
      export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
      run_pass sanitize "$root/build-asan" "${args[@]}" || status=1
      unset CC CXX
      ;;
  esac
done
exit "$status"
