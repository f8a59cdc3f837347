#!/usr/bin/env bash
# The main job: render the default chain on the default scene (assets/scenes/default.gltf) to
# out/default.png (headless, through EGL) and print its plan; then assets/chains/openings.json,
# an effect in each opening of the scene, to out/openings.png, and assets/chains/stylised.json,
# the stylised effects together, to out/stylised.png. The room is closed and the renderer
# has no indirect light, so a little more ambient than the scene's 0.03 lifts the shadow sides.
# Opens the viewer as well when there is a display and the viewer is built.
set -euo pipefail
build=${1:-build}
chain=assets/chains/default.json
mkdir -p out
"$build/tools/fxgraph" plan "$chain"
"$build/tools/fxgraph" render "$chain" --ambient 0.1 --out out/default.png --hdr out/default.hdr
# Polygon and area post-processing on the same scene (docs/masks.md).
"$build/tools/fxgraph" render assets/chains/openings.json --ambient 0.1 --out out/openings.png
# The stylised effects together (docs/effects/README.md).
"$build/tools/fxgraph" render assets/chains/stylised.json --ambient 0.1 --out out/stylised.png
if [ -n "${DISPLAY:-}" ] && [ -x "$build/app/fxgraph-viewer" ]; then
  exec "$build/app/fxgraph-viewer" "$chain"
fi
