// Copies of plan textures for display: the chain output onto the window (letterboxed) and any
// colour resource into an RGBA8 texture that ImGui can sample whatever the source's format.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/error.h"

namespace fx::viewer {

class GpuBlit {
 public:
  GpuBlit();
  ~GpuBlit();
  GpuBlit(const GpuBlit&) = delete;
  GpuBlit& operator=(const GpuBlit&) = delete;

  // Draws `texture` over the default framebuffer, centred, keeping its aspect.
  void toScreen(uint32_t texture, int width, int height, int screenW, int screenH);
  // A displayable copy (linear, RGBA8) of a colour texture (app/buffer_view.h shows the others).
  [[nodiscard]] uint32_t toDisplay(uint32_t texture, int width, int height);

 private:
  uint32_t readFbo_ = 0, drawFbo_ = 0, display_ = 0;
  int displayW_ = 0, displayH_ = 0;
};

// The default framebuffer's back buffer as a PNG (after the UI, before the swap).
[[nodiscard]] Status saveScreenshot(const std::string& path, int width, int height);

}  // namespace fx::viewer
