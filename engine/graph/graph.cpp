#include "engine/graph/graph.h"

namespace fx::graph {

std::string_view passKindName(PassKind k) {
  switch (k) {
    case PassKind::scene: return "scene";
    case PassKind::mask: return "mask";
    case PassKind::fullscreen: return "fullscreen";
    case PassKind::masked: return "masked";
  }
  return "?";
}

std::string_view passModeName(PassMode m) {
  switch (m) {
    case PassMode::auto_: return "auto";
    case PassMode::compute: return "compute";
    case PassMode::fragment: return "fragment";
  }
  return "?";
}

const std::vector<ResourceDesc>& importedDefaults() {
  static const std::vector<ResourceDesc> defaults = [] {
    auto make = [](const char* name, Format f) {
      ResourceDesc r;
      r.name = name;
      r.format = f;
      r.imported = true;
      return r;
    };
    return std::vector<ResourceDesc>{
        make(kSceneColor, Format::rgba16f), make(kSceneDepth, Format::depth32f),
        make(kSceneVelocity, Format::rg16f), make(kSceneNormal, Format::rgba16f),
        make(kOutput, Format::rgba8)};
  }();
  return defaults;
}

const ResourceDesc* importedDefault(const std::string& name) {
  for (const ResourceDesc& r : importedDefaults())
    if (r.name == name) return &r;
  return nullptr;
}

}  // namespace fx::graph
