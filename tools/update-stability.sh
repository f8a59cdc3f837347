#!/usr/bin/env bash
# Regenerates the stability table in docs/speed-vs-error.md from what the effects do now
# (tests/effects/test_stability.cpp renders it; FX_UPDATE_DOCS=1 makes it write the page).
#   tools/update-stability.sh [BUILD_DIR]      (default build; run from the repository root)
set -euo pipefail
build=${1:-build}
cmake --build "$build" --target fx_test_effects
FX_UPDATE_DOCS=1 "$build/tests/fx_test_effects" --test-case='stability:*'
