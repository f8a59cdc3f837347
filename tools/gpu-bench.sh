#!/usr/bin/env bash
# GPU benchmarks on the device machine (docs/benchmarks.md). Run from the repo root there, with
# the headless GL user-space libraries in .gl/ (see the device notes) and the light binary in
# build-gpu/ (Release, -static-libstdc++ -static-libgcc, so it needs only libc and libEGL).
set -uo pipefail
for f in .gl/*.deb; do dpkg -x "$f" /; done
ldconfig
if [ -f /usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json ]; then
  export __EGL_VENDOR_LIBRARY_FILENAMES=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
fi
out=${OUT:-out}
mkdir -p "$out"
# FX picks another build, e.g. a baseline measured in the same run.
fx=${FX:-build-gpu/tools/fxgraph}
# tinygltf and stb are shared libraries in Debian; the device lacks them (build-gpu/lib).
export LD_LIBRARY_PATH=$PWD/$(dirname "$(dirname "$fx")")/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.mem --format=csv || true
date -u
frames=${FRAMES:-100}
# Masks and areas on the default scene (docs/masks.md) against the same effects full screen.
for c in openings bench/openings_fullscreen; do
  for size in 1920x1080 3840x2160; do
    $fx bench assets/chains/$c.json --scene assets/scenes/default.gltf --size $size \
      --frames "$frames" --json > "$out/$(basename $c)_$size.json" && echo "$c $size ok"
  done
done
if [ "${ONLY:-}" = openings ]; then
  $fx bench assets/chains/openings.json --scene assets/scenes/default.gltf --size 3840x2160 \
    --frames "$frames"
  exit 0
fi
for size in 1920x1080 3840x2160; do
  $fx bench assets/chains/default.json --size $size --frames "$frames" --baselines \
    --json > "$out/default_$size.json" && echo "default $size ok"
done
for c in gaussian_sigma4 bloom bloom_exact pointwise5; do
  $fx bench assets/chains/bench/$c.json --size 3840x2160 --frames "$frames" --baselines \
    --json > "$out/${c}_3840x2160.json" && echo "$c ok"
done
# The human-readable tables last, so they end up in the reply's tail.
$fx bench assets/chains/default.json --size 3840x2160 --frames "$frames" --baselines
