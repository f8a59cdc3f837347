# libFuzzer harnesses, one per kind of input file (docs/reliability.md, "Fuzzing"); built only
# with FXGRAPH_FUZZ (cmake/reliability.cmake) and run by tools/fuzz.sh. fx_fuzz builds them all.
add_custom_target(fx_fuzz)
function(fx_fuzz_harness name)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE fx_warnings ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fuzz_${name} PRIVATE FX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(fx_fuzz fuzz_${name})
endfunction()

fx_fuzz_harness(graph fx_graph)
fx_fuzz_harness(effect fx_effect)
fx_fuzz_harness(chain fx_effect)
fx_fuzz_harness(glsl fx_effect)
fx_fuzz_harness(cube fx_effect)
fx_fuzz_harness(image fx_core)
fx_fuzz_harness(gltf fx_scene)
