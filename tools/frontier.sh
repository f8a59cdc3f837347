#!/usr/bin/env bash
# Speed against error for every spec in assets/frontier (docs/speed-vs-error.md): one
# `fxgraph frontier --json` run per spec into $OUT (default out/frontier), then the plots.
#   SIZE=3840x2160 FRAMES=60 bash tools/frontier.sh         on the device machine (GPU figures)
#   SIZE=256x144 FRAMES=3 bash tools/frontier.sh            here, on llvmpipe (errors only)
# On the device, run it from the repository root with .gl carried, like tools/gpu-bench.sh, and
# FX= pointing at the light build; plot afterwards here (tools/frontier-plot.py needs matplotlib).
set -uo pipefail
if [ -d .gl ] && ls .gl/*.deb > /dev/null 2>&1 && [ "$(id -u)" = 0 ] && [ -n "${FRONTIER_DEVICE:-}" ]; then
  for f in .gl/*.deb; do dpkg -x "$f" /; done
  ldconfig
  if [ -f /usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json ]; then
    export __EGL_VENDOR_LIBRARY_FILENAMES=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
  fi
fi
fx=${FX:-build/tools/fxgraph}
export LD_LIBRARY_PATH=$PWD/$(dirname "$(dirname "$fx")")/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
out=${OUT:-out/frontier}
mkdir -p "$out"
size=${SIZE:+--size $SIZE}
# The 65^3 LUT of assets/frontier/color_grade.json is 8 MB of text and not committed.
lut65=assets/luts/generated/grade_look_65.cube
[ -f "$lut65" ] || /usr/bin/python3 tools/make-luts.py --size 65 > /dev/null || echo "no $lut65"
for spec in ${SPECS:-assets/frontier/*.json}; do
  name=$(basename "$spec" .json)
  if $fx frontier "$spec" $size --frames "${FRAMES:-30}" --json > "$out/$name.json"; then
    echo "$name ok"
  else
    echo "$name FAILED"
  fi
done
if [ -z "${NO_PLOTS:-}" ] && /usr/bin/python3 -c "import matplotlib" 2> /dev/null; then
  for j in "$out"/*.json; do /usr/bin/python3 tools/frontier-plot.py "$j" "${j%.json}.png"; done
fi
