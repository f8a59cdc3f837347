#!/usr/bin/env bash
# Runs a command with an X display: the current one if it answers, else a private Xvfb.
# Used by the window and viewer tests, which open real GLFW windows.
set -euo pipefail
if [ -n "${DISPLAY:-}" ] && command -v xdpyinfo >/dev/null && xdpyinfo >/dev/null 2>&1; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1920x1080x24" "$@"
