#!/usr/bin/env bash
# Builds fxrt and runs its whole test suite through CTest (labels unit and gl; gl tests
# render headless through OSMesa, browser tests run under xvfb-run).
#
#   tools/test.sh              build/ (RelWithDebInfo), all tests
#   tools/test.sh --sanitize   build-asan/ with -DFXRT_SANITIZE=ON (ASan + UBSan), all tests
#   tools/test.sh -- ARGS...   extra arguments for ctest (e.g. -- -L unit, -- -R cli)
#
# Installs missing Debian packages first (tools/deps.sh, as root or via sudo). Exits
# non-zero when configuring, building or any test fails.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

sanitize=0
ctest_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --sanitize) sanitize=1 ;;
    --) shift; ctest_args+=("$@"); break ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "tools/test.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
done

"$root/tools/deps.sh"

build_dir="$root/build"
cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DFXRT_BUILD_TESTS=ON)
if [ "$sanitize" -eq 1 ]; then
  build_dir="$root/build-asan"
  cmake_args+=(-DFXRT_SANITIZE=ON)
  # Fuzz smoke tests (owned by "json") hook in here: when fuzz/ exists they build with
  # -DFXRT_FUZZ=ON under clang and run as ordinary CTest tests labelled `fuzz`.
  if [ -f "$root/fuzz/CMakeLists.txt" ] && command -v clang++ >/dev/null; then
    cmake_args+=(-DFXRT_FUZZ=ON)
  fi
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
fi

generator=()
if [ ! -f "$build_dir/CMakeCache.txt" ] && command -v ninja >/dev/null; then
  generator=(-G Ninja)
fi

jobs="$(nproc 2>/dev/null || echo 2)"
echo "== configure ($build_dir)"
cmake -S "$root" -B "$build_dir" "${generator[@]}" "${cmake_args[@]}"
echo "== build (-j$jobs)"
cmake --build "$build_dir" -j"$jobs"
echo "== test"
# Headless GL: llvmpipe through OSMesa; keep Mesa's thread count bounded on small CI boxes.
export LP_NUM_THREADS="${LP_NUM_THREADS:-$jobs}"
status=0
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" "${ctest_args[@]}" || status=$?
if [ "$status" -ne 0 ]; then
  echo "tools/test.sh: tests FAILED (ctest exit $status); logs: $build_dir/Testing/Temporary/LastTest.log" >&2
fi
exit "$status"
