#include "app/viewer_args.h"

#include <cstdio>
#include <string_view>

namespace fx::viewer {

const char* viewerUsage() {
  return "usage: fxgraph-viewer [CHAIN] [--scene FILE] [--frames N] [--screenshot OUT.png] "
         "[--size WxH] [--inspect RESOURCE] [--no-fuse] [--no-ui]\n"
         "  CHAIN defaults to assets/chains/default.json\n"
         "  --no-ui starts with the panels hidden (for screenshots and recordings)\n"
         "  keys: F12 screenshot, Space play/pause, F5 reload, Ctrl+S save, Tab hide/show the UI, "
         "Esc quit\n";
}

Result<ViewerArgs> parseViewerArgs(int argc, const char* const* argv) {
  ViewerArgs a;
  bool chainSet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    auto value = [&](const char* what) -> const char* { return i + 1 < argc ? argv[++i] : what; };
    if (arg == "--help" || arg == "-h") {
      a.help = true;
    } else if (arg == "--no-fuse") {
      a.fuse = false;
    } else if (arg == "--no-ui") {
      a.showUi = false;
    } else if (arg == "--scene" || arg == "--frames" || arg == "--screenshot" || arg == "--size" ||
               arg == "--inspect") {
      const char* v = value(nullptr);
      if (!v) return makeError({}, std::string(arg) + " needs a value");
      if (arg == "--scene") a.scene = v;
      if (arg == "--screenshot") a.screenshot = v;
      if (arg == "--inspect") a.inspect = v;
      if (arg == "--frames" && (std::sscanf(v, "%d", &a.frames) != 1 || a.frames < 1))
        return makeError({}, "--frames needs a positive count, not '" + std::string(v) + "'");
      if (arg == "--size" && (std::sscanf(v, "%dx%d", &a.width, &a.height) != 2 || a.width < 64 ||
                              a.height < 64 || a.width > 16384 || a.height > 16384))
        return makeError({}, "--size needs WxH between 64 and 16384, not '" + std::string(v) + "'");
    } else if (!arg.empty() && arg[0] == '-') {
      return makeError({}, "unknown option '" + std::string(arg) + "'");
    } else if (!chainSet) {
      a.chain = std::string(arg);
      chainSet = true;
    } else {
      return makeError({}, "one chain only; '" + std::string(arg) + "' is extra");
    }
  }
  return a;
}

}  // namespace fx::viewer
