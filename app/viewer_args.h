// The viewer's command line, parsed without a window (tests/viewer checks it).
#pragma once

#include <string>

#include "engine/core/error.h"

namespace fx::viewer {

struct ViewerArgs {
  std::string chain = "assets/chains/default.json";
  std::string scene;       // "" uses the chain's
  int frames = 0;          // 0: run until the window closes
  std::string screenshot;  // written after the last frame (with --frames) or on exit
  std::string inspect;     // a plan resource to show in the texture view from the start
  int width = 1600, height = 900;
  bool fuse = true;    // --no-fuse runs every pass on its own
  bool showUi = true;  // --no-ui starts with the panels hidden; Tab shows them
  bool help = false;
};

// Errors are usage errors (exit 2).
[[nodiscard]] Result<ViewerArgs> parseViewerArgs(int argc, const char* const* argv);
[[nodiscard]] const char* viewerUsage();

}  // namespace fx::viewer
