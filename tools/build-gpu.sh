#!/usr/bin/env bash
# Builds the light binaries that run on the GPU device machine (docs/benchmarks.md): fxgraph and
# the copy probe in Release, with libstdc++ and libgcc linked in, and the Debian shared libraries
# the device lacks (tinygltf, stb) copied beside them into BUILD/lib, where tools/gpu-bench.sh
# looks for them.
#   tools/build-gpu.sh [BUILD_DIR]      (default build-gpu; run from the repository root)
# Then, on the device: bash tools/gpu-bench.sh (with .gl and BUILD_DIR carried).
set -euo pipefail
out=${1:-build-gpu}
tools/install-deps.sh
cmake -S . -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=Release ${CMAKE_FLAGS:-} -DFXGRAPH_TESTS=OFF -DFXGRAPH_BENCH=OFF \
  -DFXGRAPH_VIEWER=OFF -DCMAKE_EXE_LINKER_FLAGS="-static-libstdc++ -static-libgcc" > /dev/null
cmake --build "$out" --target fxgraph gpu_copy_probe
mkdir -p "$out/lib"
ldd "$out/tools/fxgraph" | awk '/tinygltf|libstb/ {print $3}' | xargs -r -I{} cp -L {} "$out/lib/"
ls -l "$out/tools/fxgraph" "$out/lib"
