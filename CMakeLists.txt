cmake_minimum_required(VERSION 3.25)
project(fxgraph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(FXGRAPH_WERROR "Treat warnings as errors in fxgraph's own code" ON)
option(FXGRAPH_TESTS "Build the test suites" ON)
option(FXGRAPH_BENCH "Build the benchmarks (Google Benchmark)" ON)
option(FXGRAPH_VIEWER "Build the GLFW + Dear ImGui viewer" ON)

# Every dependency is a Debian package (see tools/install-deps.sh); nothing is downloaded.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(FXGRAPH_VIEWER)
  find_package(glfw3 3.3 REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()
if(FXGRAPH_TESTS)
  find_package(doctest REQUIRED)
  enable_testing()
endif()
if(FXGRAPH_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Warnings for our own targets only; dependencies are included as SYSTEM.
add_library(fx_warnings INTERFACE)
target_compile_options(fx_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)
if(FXGRAPH_WERROR)
  target_compile_options(fx_warnings INTERFACE -Werror)
endif()

include(cmake/glad.cmake)

# Helper: a library from every .cpp in a folder (one responsibility per file, no list to maintain).
function(fx_module name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE fx_warnings)
endfunction()

add_subdirectory(engine)
add_subdirectory(tools)
if(FXGRAPH_VIEWER)
  add_subdirectory(app)
endif()
if(FXGRAPH_TESTS)
  add_subdirectory(tests)
endif()

# What `make run` builds: the programs tools/run-main.sh runs, not the test suite or benches, so a
# first build shows a picture without compiling the tests (docs/benchmarks.md, "First build").
add_custom_target(fx_run_targets)
add_dependencies(fx_run_targets fxgraph)
if(FXGRAPH_VIEWER)
  add_dependencies(fx_run_targets fxgraph-viewer)
endif()
