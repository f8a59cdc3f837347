file(GLOB FXGRAPH_CLI_SRCS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fxgraph/*.cpp)
if(FXGRAPH_CLI_SRCS)
  # `fxgraph plan` and the chain input it shares with validate need no GL: a library without fx_gl.
  set(FXGRAPH_PLAN_SRCS ${CMAKE_CURRENT_SOURCE_DIR}/fxgraph/plan.cpp
                        ${CMAKE_CURRENT_SOURCE_DIR}/fxgraph/plan_input.cpp
                        ${CMAKE_CURRENT_SOURCE_DIR}/fxgraph/common.cpp)
  list(REMOVE_ITEM FXGRAPH_CLI_SRCS ${FXGRAPH_PLAN_SRCS})
  add_library(fxgraph_plan STATIC ${FXGRAPH_PLAN_SRCS})
  target_link_libraries(fxgraph_plan PUBLIC fx_scene fx_effect fx_graph fx_core CLI11::CLI11
                                     PRIVATE fx_warnings)
  target_compile_definitions(fxgraph_plan PUBLIC FXGRAPH_VERSION="${PROJECT_VERSION}")
  fx_precompile(fxgraph_plan)
  add_executable(fxgraph ${FXGRAPH_CLI_SRCS})
  fx_precompile(fxgraph)
  target_link_libraries(fxgraph PRIVATE fxgraph_plan fx_gl_scene fx_gl fx_effect fx_graph fx_core CLI11::CLI11 fx_warnings)
endif()

# The soak (docs/reliability.md): many frames with faults injected; the suite runs 500 of them.
add_executable(soak ${CMAKE_CURRENT_SOURCE_DIR}/soak/soak.cpp)
target_link_libraries(soak PRIVATE fx_gl_scene fx_gl fx_effect fx_core fx_warnings)
target_compile_definitions(soak PRIVATE FXGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
fx_precompile(soak)

# The copy probe needs only a GL context, so the light GPU build (tools/build-gpu.sh) has it too.
add_executable(gpu_copy_probe ${CMAKE_CURRENT_SOURCE_DIR}/bench/gpu_copy_probe/gpu_copy_probe.cpp)
target_link_libraries(gpu_copy_probe PRIVATE fx_gl fx_core fx_warnings)

if(FXGRAPH_BENCH)
  file(GLOB FXGRAPH_BENCH_SRCS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${FXGRAPH_BENCH_SRCS})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE fx_graph benchmark::benchmark fx_warnings)
  endforeach()
  # Needs a GL context, so not in the glob above: save -> frame latency of hot reload.
  add_executable(reload_latency ${CMAKE_CURRENT_SOURCE_DIR}/bench/reload_latency/reload_latency.cpp)
  target_link_libraries(reload_latency PRIVATE fx_gl fx_effect fx_core fx_warnings)
  target_compile_definitions(reload_latency PRIVATE FXGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Needs a GL context too: the executor's CPU time per frame for a 50-pass plan.
  add_executable(executor_frame_bench
                 ${CMAKE_CURRENT_SOURCE_DIR}/bench/executor_frame/executor_frame_bench.cpp)
  target_link_libraries(executor_frame_bench PRIVATE fx_gl fx_effect fx_core benchmark::benchmark
                                                     fx_warnings)
  target_compile_definitions(executor_frame_bench PRIVATE FXGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
