#include "app/gpu_blit.h"

#include <glad/gl.h>

#include <algorithm>

#include "engine/core/image.h"

namespace fx::viewer {

GpuBlit::GpuBlit() {
  glCreateFramebuffers(1, &readFbo_);
  glCreateFramebuffers(1, &drawFbo_);
}

GpuBlit::~GpuBlit() {
  glDeleteFramebuffers(1, &readFbo_);
  glDeleteFramebuffers(1, &drawFbo_);
  if (display_) glDeleteTextures(1, &display_);
}

void GpuBlit::toScreen(uint32_t texture, int width, int height, int screenW, int screenH) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, screenW, screenH);
  glClearColor(0.05f, 0.05f, 0.06f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (!texture || width <= 0 || height <= 0) return;
  const float scale = std::min(float(screenW) / float(width), float(screenH) / float(height));
  const int w = int(float(width) * scale), h = int(float(height) * scale);
  const int x = (screenW - w) / 2, y = (screenH - h) / 2;
  glNamedFramebufferTexture(readFbo_, GL_COLOR_ATTACHMENT0, texture, 0);
  glBlitNamedFramebuffer(readFbo_, 0, 0, 0, width, height, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT,
                         GL_LINEAR);
  glNamedFramebufferTexture(readFbo_, GL_COLOR_ATTACHMENT0, 0, 0);
}

uint32_t GpuBlit::toDisplay(uint32_t texture, int width, int height) {
  if (!texture || width <= 0 || height <= 0) return 0;
  if (width != displayW_ || height != displayH_) {
    if (display_) glDeleteTextures(1, &display_);
    glCreateTextures(GL_TEXTURE_2D, 1, &display_);
    glTextureStorage2D(display_, 1, GL_RGBA8, width, height);
    glTextureParameteri(display_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(display_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glNamedFramebufferTexture(drawFbo_, GL_COLOR_ATTACHMENT0, display_, 0);
    displayW_ = width;
    displayH_ = height;
  }
  glNamedFramebufferTexture(readFbo_, GL_COLOR_ATTACHMENT0, texture, 0);
  if (glCheckNamedFramebufferStatus(readFbo_, GL_READ_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return 0;
  glBlitNamedFramebuffer(readFbo_, drawFbo_, 0, 0, width, height, 0, 0, width, height,
                         GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glNamedFramebufferTexture(readFbo_, GL_COLOR_ATTACHMENT0, 0, 0);
  // ImGui blends by the texture's alpha; intermediates carry any alpha (often 0): show opaque.
  const float opaque[4] = {0, 0, 0, 1};
  glColorMaski(0, GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  glClearNamedFramebufferfv(drawFbo_, GL_COLOR, 0, opaque);
  glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  return display_;
}

Status saveScreenshot(const std::string& path, int width, int height) {
  std::vector<uint8_t> pixels(size_t(width) * size_t(height) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  for (size_t i = 3; i < pixels.size(); i += 4) pixels[i] = 255;  // the window is opaque
  return savePng(path, width, height, pixels.data(), true);
}

}  // namespace fx::viewer
