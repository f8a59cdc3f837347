// fxgraph-viewer: the chain on its scene, with live-editing panels (app/viewer.h).
#include <cstdio>

#include "app/viewer.h"
#include "app/viewer_args.h"

int main(int argc, char** argv) {
  auto args = fx::viewer::parseViewerArgs(argc, argv);
  if (!args) {
    for (const auto& e : args.errors()) std::fprintf(stderr, "error: %s\n", e.message.c_str());
    std::fputs(fx::viewer::viewerUsage(), stderr);
    return 2;
  }
  if (args->help) {
    std::fputs(fx::viewer::viewerUsage(), stdout);
    return 0;
  }
  return fx::viewer::runViewer(args.value());
}
