#!/usr/bin/env bash
# GPU benchmarks on the device machine (docs/benchmarks.md). Run from the repo root there, with
# the headless GL user-space libraries in .gl/ (see the device notes) and the light binaries in
# build-gpu/ (tools/build-gpu.sh: Release, -static-libstdc++ -static-libgcc, so they need only
# libc and libEGL). Everything lands as JSON in $OUT (default out/); the human-readable tables
# are printed last.
#   FRAMES=60 bash tools/gpu-bench.sh                 the whole suite
#   FX=other/tools/fxgraph bash tools/gpu-bench.sh    the same with another build (a baseline)
#   ONLY=probe|sweep|fusion|suite|tiling|levels|effects|scenefx bash tools/gpu-bench.sh   one part
set -uo pipefail
for f in .gl/*.deb; do dpkg -x "$f" /; done
ldconfig
if [ -f /usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json ]; then
  export __EGL_VENDOR_LIBRARY_FILENAMES=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
fi
out=${OUT:-out}
mkdir -p "$out"
fx=${FX:-build-gpu/tools/fxgraph}
# tinygltf and stb are shared libraries in Debian; the device lacks them (build-gpu/lib).
export LD_LIBRARY_PATH=$PWD/$(dirname "$(dirname "$fx")")/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.mem --format=csv || true
date -u
frames=${FRAMES:-100}
only=${ONLY:-}
part() { [ -z "$only" ] || [ "$only" = "$1" ]; }
bench() {  # bench NAME CHAIN ARGS...: one JSON file per run
  local name=$1 chain=$2
  shift 2
  $fx bench "$chain" --frames "$frames" --json "$@" > "$out/$name.json" && echo "$name ok"
}

# 1. The copy probe: the fastest copy this card does, and what each part of the wrapper costs.
probe=$(dirname "$fx")/gpu_copy_probe
if part probe && [ -x "$probe" ]; then
  "$probe" --size 3840x2160 --size 1920x1080 --reps 50 --json > "$out/copy_probe.json" &&
    echo "copy probe ok"
fi

# 2. Compute shapes on real passes: pointwise passes unfused, the Gaussian, bloom.
if part sweep; then
  for shape in ${SHAPES:-8x8 16x16 32x8 16x8 64x4 32x8x2 16x16x2 32x4x4}; do
    for size in 3840x2160 1920x1080; do
      bench "sweep_pointwise5_${shape}_$size" assets/chains/bench/pointwise5.json --no-fuse \
        --size $size --compute-shape "$shape"
    done
    bench "sweep_gaussian_${shape}" assets/chains/bench/gaussian_sigma4.json --size 3840x2160 \
      --compute-shape "$shape"
    bench "sweep_bloom_${shape}" assets/chains/bench/bloom.json --size 3840x2160 \
      --compute-shape "$shape"
  done
fi

# 3. Fusion: the same chains fused (the default) and with --no-fuse.
if part fusion; then
  for size in 3840x2160 1920x1080; do
    for c in pointwise5 default; do
      path=assets/chains/bench/$c.json
      [ "$c" = default ] && path=assets/chains/bench/post_default.json
      bench "fusion_${c}_fused_$size" $path --size $size
      bench "fusion_${c}_unfused_$size" $path --size $size --no-fuse
    done
  done
fi

# 4. The suite of earlier runs: masks and areas on the default scene against the same effects
# full screen (docs/masks.md), the default chain with its all-compute and all-fragment
# baselines, and the single-effect workloads.
if part suite; then
  for c in openings bench/openings_fullscreen bench/masked6; do
    for size in 1920x1080 3840x2160; do
      bench "$(basename $c)_$size" assets/chains/$c.json --scene assets/scenes/default.gltf \
        --size $size
    done
  done
  for size in 1920x1080 3840x2160; do
    bench "default_$size" assets/chains/bench/post_default.json --size $size --baselines
  done
  for c in gaussian_sigma4 bloom bloom_exact pointwise5; do
    bench "${c}_3840x2160" assets/chains/bench/$c.json --size 3840x2160 --baselines
  done
fi

# 6. Shared-memory tiling: the tiled blurs against the same passes with --no-tile, and tiled
# shapes on the Gaussian (--compute-shape sets both of its passes).
if part tiling; then
  for c in gaussian_sigma4 box_r4; do
    for size in 3840x2160 1920x1080; do
      bench "tiling_${c}_tiled_$size" assets/chains/bench/$c.json --size $size
      bench "tiling_${c}_untiled_$size" assets/chains/bench/$c.json --size $size --no-tile
    done
  done
  for shape in ${TILE_SHAPES:-32x8x4 32x8x2 32x8 16x16 16x16x2 64x4x2 32x4x4 16x32 8x32x2}; do
    bench "tiling_gaussian_${shape}" assets/chains/bench/gaussian_sigma4.json --size 3840x2160 \
      --compute-shape "$shape"
  done
fi

# 8. Textures of levels: bloom's pyramids as two textures of levels (the default) against one
# texture per level (--no-levels), at both sizes and in every quality.
if part levels; then
  for c in bloom bloom_exact bloom_box bloom_dual_kawase; do
    for size in 3840x2160 1920x1080; do
      bench "levels_${c}_levels_$size" assets/chains/bench/$c.json --size $size
      bench "levels_${c}_separate_$size" assets/chains/bench/$c.json --size $size --no-levels
    done
  done
fi

# 5. Every effect of the library alone at its defaults, 1080p and 4K, for its docs/effects page
# (the chain is generated: one entry, rgba16f output; effects/ is found from the repo root). An
# effect that reads depth, normals or velocity, which only a scene renders, runs on the default
# scene; tools/effect-times.py leaves the scene pass out of its time.
if part effects; then
  gen=$(mktemp -d)
  for dir in effects/*/; do
    e=$(basename "$dir")
    [ -f "$dir/effect.json" ] || continue
    printf '{"effects": [{"effect": "%s"}], "output_format": "rgba16f"}\n' "$e" > "$gen/$e.json"
    for size in 1920x1080 3840x2160; do
      bench "effect_${e}_$size" "$gen/$e.json" --size $size 2> /dev/null ||
        bench "effect_${e}_$size" "$gen/$e.json" --size $size --scene assets/scenes/default.gltf
    done
  done
fi

# 7. The scene-buffer effects on the default scene at 4K (their goals: ssao <= 0.35 ms at its
# default quality, depth_of_field <= 0.4 ms, motion_blur <= 0.3 ms, summed over their passes;
# the scene pass is listed apart), every quality, and the default chain that uses them.
if part scenefx; then
  scene=assets/scenes/default.gltf
  for c in ssao_low ssao_medium ssao_high ssao_ultra ssao_medium_half dof_low dof_medium dof_high \
    depth_fog underwater; do
    bench "scenefx_${c}" assets/chains/bench/$c.json --size 3840x2160 --scene $scene
  done
  for q in low medium high ultra; do
    bench "scenefx_motion_blur_$q" assets/chains/bench/motion_blur_$q.json --size 3840x2160 \
      --scene assets/chains/bench/motion_blur_camera.gltf --time 0.5
  done
  for size in 1920x1080 3840x2160; do
    bench "scenefx_default_$size" assets/chains/default.json --size $size --scene $scene
  done
fi

# The human-readable tables last, so they end up in the reply's tail.
if part probe && [ -x "$probe" ]; then "$probe" --size 3840x2160 --size 1920x1080 --reps 50; fi
$fx bench assets/chains/bench/post_default.json --size 3840x2160 --frames "$frames"
