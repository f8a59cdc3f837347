# Builds for reliability checks (docs/reliability.md), each in a build folder of its own:
#
#   FXGRAPH_SANITIZE  every target with AddressSanitizer (leaks checked at exit) and
#                     UndefinedBehaviorSanitizer, any finding fatal: `make sanitize-test`
#   FXGRAPH_FUZZ      the libFuzzer harnesses of tests/fuzz/ (clang++ only, sanitizers on):
#                     tools/fuzz.sh
#
# Both are off by default; the normal build is unchanged.
option(FXGRAPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FXGRAPH_FUZZ "Build the libFuzzer harnesses of tests/fuzz (needs clang++)" OFF)

if(FXGRAPH_SANITIZE OR FXGRAPH_FUZZ)
  # -fno-sanitize-recover: undefined behaviour stops the program (and fails the test) instead of
  # printing a line that a passing test would hide.
  set(FX_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  add_compile_options(${FX_SANITIZE_FLAGS})
  add_link_options(${FX_SANITIZE_FLAGS})
endif()

if(FXGRAPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FXGRAPH_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++): "
                        "libFuzzer is part of clang")
  endif()
  # Coverage instrumentation for every library; the harnesses link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${PROJECT_BINARY_DIR}/tests/fuzz)
endif()
