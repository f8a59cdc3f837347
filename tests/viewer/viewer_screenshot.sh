#!/usr/bin/env bash
# The viewer for real: 30 frames of the default chain with the UI, a screenshot, exit 0; then the
# screenshot must show both the scene and the panels. Usage: viewer_screenshot.sh VIEWER OUTDIR
set -euo pipefail
viewer=$1 out=$2
mkdir -p "$out"
rm -f "$out/viewer.png"
here=$(cd "$(dirname "$0")" && pwd)
"$here/../../tools/with-display.sh" "$viewer" assets/chains/default.json --frames 30 \
  --screenshot "$out/viewer.png" --size 960x540
test -s "$out/viewer.png"
/usr/bin/python3 "$here/check_screenshot.py" "$out/viewer.png"
