#!/usr/bin/env bash
# tests/fuzz/run.sh: builds the libFuzzer targets (clang, ASan + UBSan, cmake -DESCORT_FUZZ=ON) in
# their own tree and fuzzes each for FUZZ_TIME seconds over its seed corpus (tests/fuzz/corpus/<t>/).
# A crash, a leak, a UBSan report, an out-of-memory or a timeout fails the run and prints the
# reproducer's path and the command that replays it.
#   FUZZ_TIME=10          seconds per target (test_fuzz in `make test`; `make fuzz` uses 60)
#   FUZZ_TARGETS="pose …" which targets (default: all, as tests/fuzz/CMakeLists.txt lists them)
#   FUZZ_JOBS=2           targets fuzzed at once
#   ESCORT_FUZZ_BUILD     the tree (default build/fuzz); new inputs go to its corpus/, crashes to crashes/
#   run.sh --seeds        regenerate the committed seed corpora (tests/fuzz/make_seeds.cpp) and exit
set -euo pipefail
src=${ESCORT_SOURCE_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
build=${ESCORT_FUZZ_BUILD:-$src/build/fuzz}
time_per=${FUZZ_TIME:-10}
jobs=${FUZZ_JOBS:-2}
all="pose clock intruders terrain report team plan params status mission belief rejections config map_png"
targets=${FUZZ_TARGETS:-$all}

cxx=${FUZZ_CXX:-clang++}
if ! command -v "$cxx" > /dev/null; then
  echo "run.sh: $cxx not found (scripts/install-deps.sh installs clang and libclang-rt-14-dev)" >&2
  exit 1
fi

start=$(date +%s)
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# -O1 and line tables: the usual libFuzzer build; assertions on (no NDEBUG).
cmake -S "$src" -B "$build" -DESCORT_FUZZ=ON -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Fuzz \
  -DCMAKE_CXX_FLAGS_FUZZ="-O1 -gline-tables-only" "${launcher[@]}" > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j "${FUZZ_BUILD_JOBS:-2}" > "$build.build.log" 2>&1 || { tail -50 "$build.build.log"; exit 1; }
built=$(date +%s)
echo "fuzz tree built in $((built - start)) s ($build)"

if [[ ${1:-} == --seeds ]]; then
  rm -rf "$src/tests/fuzz/corpus"
  "$build/bin/fuzz_make_seeds" "$src/tests/fuzz/corpus" "$src"
  echo "seeds written to $src/tests/fuzz/corpus"
  exit 0
fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
logs=$build/logs
mkdir -p "$logs"

# One target: its own scratch corpus (grows; the committed seeds stay as they are) and crash dir.
fuzz_one() {
  local t=$1 corpus=$build/corpus/$1 crashes=$build/crashes/$1
  mkdir -p "$corpus" "$crashes"
  if "$build/bin/fuzz_$t" -max_total_time="$time_per" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$crashes/" "$corpus" "$src/tests/fuzz/corpus/$t" > "$logs/$t.log" 2>&1; then
    echo "fuzz_$t: ok ($(grep -o 'stat::number_of_executed_units: *[0-9]*' "$logs/$t.log" | grep -o '[0-9]*$') runs," \
      "$(find "$corpus" -type f | wc -l) corpus inputs)"
    return 0
  fi
  echo "fuzz_$t: FAILED; log $logs/$t.log:" >&2
  grep -E 'ERROR|runtime error|fuzz finding|terminate called|what\(\)|SUMMARY|out-of-memory|timeout' "$logs/$t.log" | head -20 >&2 || true
  for r in $(grep -o "Test unit written to [^ ]*" "$logs/$t.log" | awk '{print $5}'); do
    echo "fuzz_$t: reproducer $r (replay: $build/bin/fuzz_$t $r)" >&2
  done
  return 1
}

failed=0
running=0
for t in $targets; do
  fuzz_one "$t" &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while ((running > 0)); do
  wait -n || failed=1
  running=$((running - 1))
done
echo "fuzzing took $(($(date +%s) - built)) s; whole run $(($(date +%s) - start)) s"
exit $failed
