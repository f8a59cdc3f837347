cmake_minimum_required(VERSION 3.25)
# RelWithDebInfo keeps line tables only (-g1): backtraces and profiles still give file:line, and
# each file compiles about a third faster than with full -g (docs/benchmarks.md, "First build").
# A Debug build, or -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g", has the full debug information.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "Flags of RelWithDebInfo")
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "Flags of RelWithDebInfo")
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
include(cmake/reliability.cmake)

# Precompiled headers: nlohmann/json (and tinygltf, doctest) are parsed by most of our files and
# cost about a quarter of each file's compile time, so every target precompiles them once
# (docs/benchmarks.md, "First build"). -DFXGRAPH_PCH=OFF compiles without. Of engine/graph only
# the plan writers include the JSON header, so fx_graph precompiles the standard headers alone:
# the JSON header brings <iomanip>, and std::quoted, which argument-dependent lookup finds for a
# std::string, would then win over the compiler's own quoted().
option(FXGRAPH_PCH "Precompile the heavy library headers once per target" ON)
set(FX_PCH_STD <algorithm> <cstdint> <functional> <map> <memory> <optional> <string>
               <string_view> <vector>)
set(FX_PCH_HEADERS ${FX_PCH_STD} <nlohmann/json.hpp>)
function(fx_precompile target)
  if(FXGRAPH_PCH)
    target_precompile_headers(${target} PRIVATE ${FX_PCH_HEADERS} ${ARGN})
  endif()
endfunction()
function(fx_precompile_std target)
  if(FXGRAPH_PCH)
    target_precompile_headers(${target} PRIVATE ${FX_PCH_STD})
  endif()
endfunction()

# Helper: a library from every .cpp in a folder (one responsibility per file, no list to maintain).
# Extra arguments are headers to precompile besides FX_PCH_HEADERS, or STD_PCH for FX_PCH_STD alone.
function(fx_module name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE fx_warnings)
  if(ARGN STREQUAL "STD_PCH")
    fx_precompile_std(${name})
  else()
    fx_precompile(${name} ${ARGN})
  endif()
endfunction()

# Unity builds: the engine's, the tools' and the viewer's files are compiled eight to a
# translation unit, so the headers they share (nlohmann/json's templates above all) are parsed
# and instantiated once per eight files instead of once per file; a first `make run` builds a
# third less (docs/benchmarks.md, "First build"). Files of one module therefore must not define
# two different functions of one name, even in anonymous namespaces. The test binaries are unity
# builds too, under the same option (tests/CMakeLists.txt, FX_TEST_UNITY_BATCH files to a unit):
# 20 units instead of 139 files (docs/benchmarks.md, "Unity builds of the tests", has what was
# measured). -DFXGRAPH_UNITY=OFF compiles file by file: touching one test file then recompiles
# that file alone instead of its unit of eight.
option(FXGRAPH_UNITY "Compile the engine, tools, viewer and tests as unity builds" ON)
set(CMAKE_UNITY_BUILD ${FXGRAPH_UNITY})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
add_subdirectory(engine)
add_subdirectory(tools)
if(FXGRAPH_VIEWER)
  add_subdirectory(app)
endif()
set(CMAKE_UNITY_BUILD OFF)
if(FXGRAPH_TESTS)
  add_subdirectory(tests)
endif()
