#!/usr/bin/env bash
# Installs the Debian 12 packages fxgraph needs, only those missing. Idempotent and quick when
# everything is present: it asks dpkg first and runs apt-get only for what is absent.
#   tools/install-deps.sh            what `make run` and `make test` need
#   tools/install-deps.sh sanitize   also clang and its runtimes, for `make sanitize-test`
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build pkg-config clang-format
  # libraries (all found by CMake; nothing is vendored or downloaded)
  libglfw3-dev libglm-dev nlohmann-json3-dev libtinygltf-dev libstb-dev libimgui-dev
  doctest-dev libcli11-dev libbenchmark-dev python3-glad
  # GL at run time: glvnd's EGL/GL and Mesa (llvmpipe) for headless rendering
  libegl1 libgl1 libegl-mesa0 libgl1-mesa-dri glslang-tools
  # the effect tests validate effect and chain files against docs/schemas/ with Debian's python3
  python3-jsonschema
  # the viewer tests open real windows under Xvfb
  xvfb xauth x11-utils
)
# The sanitizer build and the libFuzzer harnesses (tools/sanitize-test.sh, tools/fuzz.sh) only.
[ "${1:-}" != sanitize ] || packages+=(clang libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [ "$status" = "installed" ] || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}"
sudo=()
[ "$(id -u)" -eq 0 ] || sudo=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
