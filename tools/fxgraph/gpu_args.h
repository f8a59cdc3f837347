// Options shared by the commands that run chains on the GPU (render, bench).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "engine/gl/chain_renderer.h"
#include "engine/gl/scene/scene_chain_renderer.h"
#include "tools/fxgraph/command.h"

namespace fx::cli {

struct GpuArgs {
  std::string input;
  SizeArg size;
  std::string mode = "auto";
  std::string precision = "fp16";
  std::string computeShape;  // "" keeps the default
  bool noFuse = false;
  bool noTile = false;
  bool noLevels = false;
  graph::AliasStrategy alias = graph::AliasStrategy::viewClass;

  [[nodiscard]] gl::RenderSettings settings() const;
};

void addGpuOptions(CLI::App& app, GpuArgs& args);

// --scene, --camera, --time, --ambient: which glTF scene renders the chain's scene pass, from
// which camera, from which animation time, with which ambient light.
struct SceneArgs {
  std::string scene;
  int camera = -1;
  double time = 0.0;
  float ambient = -1.0f;

  [[nodiscard]] gl::SceneRenderSettings settings(const GpuArgs& gpu) const;
};

void addSceneOptions(CLI::App& app, SceneArgs& args);

}  // namespace fx::cli
