// Options shared by the commands that run chains on the GPU (render, bench).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "engine/gl/chain_renderer.h"
#include "tools/fxgraph/command.h"

namespace fx::cli {

struct GpuArgs {
  std::string input;
  SizeArg size;
  std::string mode = "auto";
  std::string precision = "fp16";

  [[nodiscard]] gl::RenderSettings settings() const;
};

void addGpuOptions(CLI::App& app, GpuArgs& args);

}  // namespace fx::cli
