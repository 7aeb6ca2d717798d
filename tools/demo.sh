#!/usr/bin/env bash
# fxrt's main job in one command: installs what is missing (tools/deps.sh), configures and
# builds build/, then runs the showcase headless and prints where the results are and
# what was measured.
#
#   tools/demo.sh            the showcase, headless, results under out/demo/
#   tools/demo.sh --browser  the interactive sample browser (GLFW window; needs a display)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

mode=headless
case "${1:-}" in
  "") ;;
  --browser) mode=browser ;;
  -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  *) echo "tools/demo.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
esac

demo_started=$SECONDS
# Only the build's packages: clang, Xvfb and the test tools are tools/test.sh's.
"$root/tools/deps.sh" --build
packages_s=$((SECONDS - demo_started))

build_dir="$root/build"
configure=()
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  # A first configure leaves the tests and benchmarks out (tools/test.sh turns them on in the
  # same build/ and builds them); an existing build/ is reused with its own options.
  configure=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DFXRT_BUILD_TESTS=OFF -DFXRT_BUILD_BENCHMARKS=OFF)
  command -v ninja >/dev/null && configure+=(-G Ninja)
fi
jobs="$(nproc 2>/dev/null || echo 2)"
echo "== configure ($build_dir)"
build_started=$SECONDS
cmake -S "$root" -B "$build_dir" "${configure[@]}" >/dev/null
# Only what this script runs: the showcase (headless) or the browser. The CLI, the tests and
# the benchmarks are tools/test.sh's, and a first picture should not wait for them.
targets=(fxrt-showcase)
[ "$mode" = browser ] && targets=(fxrt_browser)
echo "== build ${targets[*]} (-j$jobs)"
cmake --build "$build_dir" -j"$jobs" --target "${targets[@]}"
build_s=$((SECONDS - build_started))

if [ "$mode" = browser ]; then
  browser=""
  for candidate in "$build_dir/bin/fxrt-browser" "$build_dir/samples/fxrt-browser" "$build_dir/bin/fxrt_browser"; do
    [ -x "$candidate" ] && { browser="$candidate"; break; }
  done
  [ -n "$browser" ] || { echo "tools/demo.sh: the sample browser is not part of this build" >&2; exit 1; }
  if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    echo "tools/demo.sh: no display; running the browser under xvfb-run (nothing visible)" >&2
    exec xvfb-run -a "$browser"
  fi
  exec "$browser"
fi

out="$root/out/demo"
mkdir -p "$out"

# The main job: the dual paraboloid sample rendered headless (OSMesa, llvmpipe). The
# showcase prints what it measured; the PNGs are listed after it.
echo "== dual paraboloid showcase (headless)"
# Pinned malloc thresholds (256 MiB / 512 MiB, as bench/ uses) and llvmpipe thread count keep
# frame times stable: glibc's defaults make llvmpipe page-fault heavily.
export MALLOC_MMAP_THRESHOLD_="${MALLOC_MMAP_THRESHOLD_:-268435456}" MALLOC_TRIM_THRESHOLD_="${MALLOC_TRIM_THRESHOLD_:-536870912}"
export LP_NUM_THREADS="${LP_NUM_THREADS:-$jobs}"
render_started=$SECONDS
"$build_dir/bin/fxrt-showcase" --out "$out"
render_s=$((SECONDS - render_started))
echo "== images"
for png in "$out"/*.png; do [ -e "$png" ] && echo "  $png"; done
echo "== tools/demo.sh took $((SECONDS - demo_started)) s (packages ${packages_s} s, configure and build ${build_s} s, rendering ${render_s} s)"
