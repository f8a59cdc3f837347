#!/usr/bin/env bash
# The sanitizer part of `make test` (docs/reliability.md, "Sanitizers"): one build with clang++,
# AddressSanitizer (leaks checked at exit) and UndefinedBehaviorSanitizer, any finding fatal, in
# a folder of its own; then
#   1. the suites without GL (core, graph, effect, scene),
#   2. the GL smoke tests (context and executor) and every effect's test, on llvmpipe,
#   3. every libFuzzer harness for FUZZ_SECONDS (default 30) on the committed corpus.
# The libraries are built once for all three: the fuzzing build's coverage instrumentation
# (-fsanitize=fuzzer-no-link) is harmless in a test binary.
#
#   tools/sanitize-test.sh [BUILD_DIR] [JOBS]     default build-san, nproc
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD=${1:-build-san}
JOBS=${2:-$(nproc)}
FUZZ_SECONDS=${FUZZ_SECONDS:-30}

# The same build folder as the fuzzing build, with the test suites added.
FUZZ_BUILD=$BUILD FUZZ_TESTS=ON tools/fuzz.sh configure
cmake --build "$BUILD" -j"$JOBS" --target fx_test_core fx_test_graph fx_test_effect fx_test_scene \
  fx_test_gl fx_test_effects fxgraph fx_fuzz

export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp:print_suppressions=0

# Mesa unloads its driver when a test terminates its EGL display. LeakSanitizer, run at exit, then
# finds the blocks that the driver's globals pointed to unreachable, allocated from an "<unknown
# module>" (two of 56 bytes after the GL smoke tests), which no suppression can name. Keeping the
# driver loaded until exit lets it see those pointers: no leak is left to suppress.
dri=$(ls /usr/lib/*/dri/swrast_dri.so 2> /dev/null | head -n 1)
export FX_SAN_PRELOAD=${dri}

# The suites run JOBS at a time (the graph suite alone takes minutes under the sanitizers), each
# into a log of its own that is printed when it fails.
start=$(date +%s)
runs=("fx_test_core" "fx_test_graph" "fx_test_effect" "fx_test_scene"
      "fx_test_gl --source-file=*test_context.cpp,*test_executor.cpp" "fx_test_effects")
printf '%s\n' "${runs[@]}" | xargs -P "$JOBS" -I{} sh -c '
  set -f; set -- {}; log="'"$BUILD"'/$1.san.log"
  if LD_PRELOAD="$FX_SAN_PRELOAD" "'"$BUILD"'/tests/$1" --minimal ${2:+"$2"} > "$log" 2>&1; then echo "== sanitizers: $1 passed"
  else echo "== sanitizers: $1 FAILED"; tail -n 60 "$log"; exit 1; fi' || {
  echo "sanitize-test: a suite failed under the sanitizers (logs: $BUILD/*.san.log)" >&2
  exit 1
}
echo "== sanitizers: suites passed in $(( $(date +%s) - start ))s"

FUZZ_BUILD=$BUILD FUZZ_JOBS=$JOBS tools/fuzz.sh "$FUZZ_SECONDS"
