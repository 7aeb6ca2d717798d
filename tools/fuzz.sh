#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz/ and runs each for a
# bounded time over a seed corpus (effects/, the test fixtures, ../shared/corpus/fx) copied
# to a temporary folder, then prints the executions each target ran.
#
#   tools/fuzz.sh [seconds-per-target] [target...]     (default 60 s, all four targets)
#
# A crash, hang or sanitizer report leaves its input in build-fuzz/findings/<target>/;
# turn each into a regression fixture under tests/fixtures/fuzz/ (tests/json runs them;
# open findings of another module wait in tests/fixtures/fuzz/pending/, not used as seeds).
# Exit status: 0 when every target ran clean, 1 otherwise.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_fx_parser fuzz_json_loader fuzz_check_pipeline fuzz_preprocess_memo)
build="${FXRT_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${FXRT_FUZZ_BUILD_JOBS:-2}"

mkdir -p "$build"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFXRT_FUZZ=ON \
    -DFXRT_BUILD_TESTS=OFF -DFXRT_BUILD_BENCHMARKS=OFF -DFXRT_BUILD_BROWSER=OFF >"$build/fuzz-configure.log" 2>&1 ||
    { tail -30 "$build/fuzz-configure.log" >&2; exit 1; }
fi
cmake --build "$build" -j"$jobs" --target "${targets[@]}" >"$build/fuzz-build.log" 2>&1 ||
  { grep -E "error|Error" "$build/fuzz-build.log" | head -30 >&2; exit 1; }

seeds="$(mktemp -d /tmp/fxrt-fuzz-seeds.XXXXXX)"
trap 'rm -rf "$seeds"' EXIT
# Seeds: every effect-shaped file; names are flattened so the copies cannot collide.
for dir in "$root/effects" "$root/tests/fixtures" "$root/tests/json/fixtures" "$root/../shared/corpus/fx"; do
  [ -d "$dir" ] || continue
  find "$dir" -type f -not -path '*/pending/*' \( -name '*.fx' -o -name '*.fxh' -o -name '*.json' -o -name '*.hlsl' -o -name '*.txt' \) -size -256k |
    while read -r f; do cp "$f" "$seeds/$(echo "${f#"$dir"/}" | tr '/' '_')_$(cksum <"$f" | cut -d' ' -f1)"; done
done
echo "fuzz.sh: $(ls "$seeds" | wc -l) seed files, ${seconds}s per target"

status=0
printf '%-22s %12s %10s %s\n' target executions exec/s result
for target in "${targets[@]}"; do
  corpus="$(mktemp -d /tmp/fxrt-fuzz-$target.XXXXXX)"
  cp "$seeds"/* "$corpus"/
  findings="$build/findings/$target"
  mkdir -p "$findings"
  dict=""
  case "$target" in
    fuzz_json_loader) dict="-dict=$root/fuzz/json.dict" ;;
    *) dict="-dict=$root/fuzz/fx.dict" ;;
  esac
  log="$build/$target.log"
  set +e
  "$build/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$findings/" $dict "$corpus" >"$log" 2>&1
  rc=$?
  set -e
  execs="$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')"
  rate="$(grep -E '^stat::average_exec_per_sec' "$log" | awk '{print $2}')"
  result="clean"
  if [ $rc -ne 0 ]; then
    result="FOUND (rc=$rc, see $log and $findings/)"
    status=1
  fi
  printf '%-22s %12s %10s %s\n' "$target" "${execs:-?}" "${rate:-?}" "$result"
  rm -rf "$corpus"
done
exit $status
