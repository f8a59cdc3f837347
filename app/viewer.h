// The viewer's window loop: load, apply edits, render, draw the panels, screenshots.
#pragma once

#include "app/viewer_args.h"

namespace fx::viewer {

// The process exit code: 0, 1 when the window or the first chain cannot be loaded.
[[nodiscard]] int runViewer(const ViewerArgs& args);

}  // namespace fx::viewer
