#!/usr/bin/env bash
# The main job. At this stage: print the compiled plan of the example graph.
set -euo pipefail
build=${1:-build}
exec "$build/tools/fxgraph" plan assets/graphs/example.graph.json
