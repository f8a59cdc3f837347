#include <cstdio>

#include "engine/graph/plan.h"
#include "tools/fxgraph/command.h"

namespace fx::cli {
namespace {

// "1920x1080" -> {1920, 1080}; false unless both sides are plain integers in range.
bool parseSize(const std::string& text, SizeArg& out) {
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) return false;
  auto side = [](const std::string& s, int& v) {
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
      return false;
    v = std::stoi(s);
    return v >= 1 && v <= graph::kMaxTextureSide;
  };
  return side(text.substr(0, x), out.width) && side(text.substr(x + 1), out.height);
}

}  // namespace

int reportErrors(const Errors& errors) {
  std::fputs(formatErrors(errors).c_str(), stderr);
  return kBadInput;
}

CLI::Option* addNoFuseFlag(CLI::App& app, bool& noFuse) {
  return app.add_flag("--no-fuse", noFuse,
                      "Run every pass on its own: no fusion of pointwise passes (as \"fuse\": "
                      "false in the chain)");
}

CLI::Option* addAliasOption(CLI::App& app, graph::AliasStrategy& alias) {
  auto* option = app.add_option_function<std::string>(
      "--alias",
      [&alias](const std::string& s) {
        if (auto parsed = graph::parseAliasStrategy(s)) {
          alias = *parsed;
          return;
        }
        throw CLI::ValidationError("--alias", "expected descriptor or view-class, got '" + s + "'");
      },
      "Memory aliasing: descriptor (equal format and size share a texture) or view-class (formats "
      "of one GL view class share storage through texture views; the default)");
  option->type_name("STRATEGY");
  return option;
}

CLI::Option* addNoTileFlag(CLI::App& app, bool& noTile) {
  return app.add_flag("--no-tile", noTile,
                      "Run passes that declare a tile without shared memory (texture reads only)");
}

CLI::Option* addNoLevelsFlag(CLI::App& app, bool& noLevels) {
  return app.add_flag("--no-levels", noLevels,
                      "Give each output that an effect declares as a mip level or an array layer "
                      "(\"level\") a texture of its own instead of one texture of levels or "
                      "layers (the same pixels)");
}

CLI::Option* addSizeOption(CLI::App& app, SizeArg& size, const std::string& help) {
  auto* option = app.add_option_function<std::string>(
      "--size",
      [&size](const std::string& s) {
        if (!parseSize(s, size))
          throw CLI::ValidationError("--size", "expected WxH with each side from 1 to " +
                                                   std::to_string(graph::kMaxTextureSide) +
                                                   ", got '" + s + "'");
      },
      help);
  option->type_name("WxH");
  return option;
}

}  // namespace fx::cli
