#!/usr/bin/env bash
# The main job: render the default chain to out/default.png (headless, through EGL) and print
# its plan. Until the scene issue lands, the chain's bundled HDR image is the scene colour.
# Opens the viewer as well when there is a display and the viewer is built.
set -euo pipefail
build=${1:-build}
chain=assets/chains/default.json
mkdir -p out
"$build/tools/fxgraph" plan "$chain"
"$build/tools/fxgraph" render "$chain" --out out/default.png --hdr out/default.hdr
if [ -n "${DISPLAY:-}" ] && [ -x "$build/app/fxgraph-viewer" ]; then
  exec "$build/app/fxgraph-viewer" "$chain"
fi
