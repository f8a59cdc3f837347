include(${doctest_DIR}/doctest.cmake)

# doctest_main.cpp defines doctest's implementation macro before its include: it must not get the
# precompiled doctest header first, nor share a unity unit with test files.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp PROPERTIES
  SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)

# Unity builds of the test binaries (option FXGRAPH_UNITY, top-level CMakeLists.txt): the files of
# one binary are compiled FX_TEST_UNITY_BATCH to a unit, so doctest's, nlohmann's and the engine
# headers' templates are parsed and instantiated once per unit. The files of one folder therefore
# must not define two helpers, constants or types of one name, even in anonymous namespaces
# (shared helpers live in the folder's *_util.h headers). docs/benchmarks.md, "Unity builds of
# the tests", has the measurements behind the batch size.
set(FX_TEST_UNITY_BATCH 8 CACHE STRING "Test files per unity unit")
function(fx_test_unity target)
  if(FXGRAPH_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON
                                               UNITY_BUILD_BATCH_SIZE ${FX_TEST_UNITY_BATCH})
  endif()
endfunction()

# One doctest binary per engine module: tests/<module>/*.cpp -> fx_test_<module>.
function(fx_test_suite module)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(fx_test_${module} ${srcs} ${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp)
  target_link_libraries(fx_test_${module} PRIVATE doctest::doctest fx_warnings ${ARGN})
  target_include_directories(fx_test_${module} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fx_test_${module} PRIVATE FXGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  fx_precompile(fx_test_${module} <doctest/doctest.h>)
  fx_test_unity(fx_test_${module})
  if(TARGET fxgraph)
    target_compile_definitions(fx_test_${module} PRIVATE FXGRAPH_CLI="$<TARGET_FILE:fxgraph>")
    add_dependencies(fx_test_${module} fxgraph)
  endif()
  doctest_discover_tests(fx_test_${module} TEST_PREFIX "${module}: "
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

fx_test_suite(core fx_core)
fx_test_suite(graph fx_graph)
fx_test_suite(effect fx_effect)
fx_test_suite(gl fx_gl fx_effect)
fx_test_suite(scene fx_scene)
fx_test_suite(scene_gl fx_gl_scene)

# Window tests open real GLFW windows, under Xvfb when there is no display.
if(FXGRAPH_VIEWER)
  add_executable(fx_test_window ${CMAKE_CURRENT_SOURCE_DIR}/window/test_window.cpp
                                ${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp)
  target_link_libraries(fx_test_window PRIVATE doctest::doctest fx_warnings fx_gl_window glfw)
  target_include_directories(fx_test_window PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME "window: GLFW context under a display"
           COMMAND ${PROJECT_SOURCE_DIR}/tools/with-display.sh $<TARGET_FILE:fx_test_window>)
  # The viewer's window-free logic (chain edits, parameter widgets), then the viewer itself.
  fx_test_suite(viewer fx_viewer_logic)
  add_test(NAME "viewer: 30 frames with the UI under a display, screenshot shows scene and panels"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_screenshot.sh
                   $<TARGET_FILE:fxgraph-viewer> ${CMAKE_CURRENT_BINARY_DIR}/viewer_out
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# GPU effect tests: every effect against its CPU reference, on the headless context.
file(GLOB FX_EFFECT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/effects/*.cpp)
if(FX_EFFECT_TESTS)
  add_executable(fx_test_effects ${FX_EFFECT_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/doctest_main.cpp)
  target_link_libraries(fx_test_effects PRIVATE doctest::doctest fx_warnings fx_gl fx_effect)
  target_include_directories(fx_test_effects PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fx_test_effects PRIVATE FXGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  fx_precompile(fx_test_effects <doctest/doctest.h>)
  fx_test_unity(fx_test_effects)
  doctest_discover_tests(fx_test_effects TEST_PREFIX "effects: " WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# The soak's short run (tools/soak): 500 frames of the default scene through every history and
# scene-buffer effect with NaN and Inf injected every 100th frame; outputs finite after each
# injection, memory and GL object counts flat.
if(TARGET soak)
  add_test(NAME "soak: 500 frames with NaN and Inf injected, finite after, memory and GL objects flat"
           COMMAND $<TARGET_FILE:soak> --frames 500 --report 100
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
