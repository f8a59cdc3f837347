#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz/) and runs each for a given time.
#
#   tools/fuzz.sh [SECONDS] [HARNESS...]     default: 60 seconds each, every harness
#   FUZZ_BUILD=dir  the build folder (default build-fuzz); FUZZ_JOBS=n  build jobs (default 2)
#
# The build is clang++ with -fsanitize=fuzzer,address,undefined (cmake -DFXGRAPH_FUZZ=ON), in a
# folder of its own, so the normal build is untouched. Each harness starts from its committed
# seeds (tests/fuzz/corpus/NAME, only read) plus what earlier runs here found
# ($FUZZ_BUILD/corpus/NAME, where new inputs go). A crash, a leak, undefined behaviour, an input
# running past 30 s or a run past 2 GB is a finding: the input is saved as
# $FUZZ_BUILD/findings/NAME-*, the other harnesses go on and the script exits 1 at the end.
# FUZZ_PARALLEL=n harnesses run at a time (default FUZZ_JOBS), each on one core.
# docs/reliability.md, "Fuzzing", has the runs made so far.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh sanitize  # clang and libFuzzer; quick when present

SECONDS_EACH=${1:-60}  # or "configure": make the build folder and stop (sanitize-test.sh)
shift || true
ALL=(graph effect chain glsl cube image gltf)
HARNESSES=("$@")
[ ${#HARNESSES[@]} -gt 0 ] || HARNESSES=("${ALL[@]}")
BUILD=${FUZZ_BUILD:-build-fuzz}
JOBS=${FUZZ_JOBS:-2}

launcher=()
if command -v ccache > /dev/null; then
  # ccache does not cache precompiled headers' users reliably: without it (CI) they stay on.
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache -DFXGRAPH_PCH=OFF)
fi
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  # Warnings are errors in the normal build (GCC); clang's own extra warnings are not made fatal
  # here, so this build checks behaviour, not a second compiler's style. FXGRAPH_FUZZ turns the
  # sanitizers on too; FUZZ_TESTS=ON adds the test suites (sanitize-test.sh runs them).
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
    -DFXGRAPH_FUZZ=ON -DFXGRAPH_WERROR=OFF -DFXGRAPH_TESTS="${FUZZ_TESTS:-OFF}" \
    -DFXGRAPH_BENCH=OFF -DFXGRAPH_VIEWER=OFF > "$BUILD.configure.log" 2>&1 ||
    { cat "$BUILD.configure.log"; exit 1; }
fi
[ "$SECONDS_EACH" != configure ] || exit 0
targets=()
for h in "${HARNESSES[@]}"; do targets+=("fuzz_$h"); done
nice -n 5 cmake --build "$BUILD" -j"$JOBS" --target "${targets[@]}"

mkdir -p "$BUILD/findings"
# One harness: its log in $BUILD/fuzz_NAME.log, its verdict in $BUILD/fuzz_NAME.result.
fuzz_one() {
  local h=$1 work="$BUILD/corpus/$1" start
  rm -f "$BUILD/fuzz_$h.result"
  mkdir -p "$work"
  start=$(date +%s)
  # -timeout: one input taking 30 s is a hang (a 66-byte PNG that stb decodes in 2 s under the
  # sanitizers took 12 s on the loaded 2-core box, so 10 s flagged load); -rss_limit_mb: a
  # runaway allocation;
  # -max_len: seeds are under 8 KB, mutations may double them.
  if nice -n 10 "$BUILD/tests/fuzz/fuzz_$h" "$work" "tests/fuzz/corpus/$h" \
       -max_total_time="$SECONDS_EACH" -timeout=30 -rss_limit_mb=2048 -max_len=16384 \
       -print_final_stats=1 -artifact_prefix="$BUILD/findings/$h-" > "$BUILD/fuzz_$h.log" 2>&1; then
    echo "   no finding in $(( $(date +%s) - start ))s: $(grep -E '^stat::number_of_executed_units' "$BUILD/fuzz_$h.log" | awk '{print $2}') inputs" > "$BUILD/fuzz_$h.result"
  else
    echo "FINDING" > "$BUILD/fuzz_$h.result"
  fi
}
# The harnesses run FUZZ_PARALLEL at a time (default JOBS), each single-threaded on a core of
# its own: on CI's 2 cores the seven take about four slots of SECONDS_EACH instead of seven.
parallel=${FUZZ_PARALLEL:-$JOBS}
echo "== fuzzing ${#HARNESSES[@]} harnesses for ${SECONDS_EACH}s each, $parallel at a time"
running=0
for h in "${HARNESSES[@]}"; do
  fuzz_one "$h" &
  running=$((running + 1))
  if [ "$running" -ge "$parallel" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait
failed=()
for h in "${HARNESSES[@]}"; do
  echo "== fuzz_$h"
  result=$(cat "$BUILD/fuzz_$h.result" 2> /dev/null || echo FINDING)
  if [ "$result" = FINDING ]; then
    echo "   FINDING (see $BUILD/fuzz_$h.log and $BUILD/findings/$h-*)"
    tail -n 30 "$BUILD/fuzz_$h.log"
    failed+=("$h")
  else
    echo "$result"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]}" >&2
  exit 1
fi
