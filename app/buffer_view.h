// The scene buffers that are not colours, made viewable for the Texture window: scene.depth as
// linear distance, scene.normal and scene.velocity as colours. Each mapping is said in the
// caption, so a user reading the picture knows what a grey level means.
#pragma once

#include <cstdint>
#include <string>

#include "engine/gl/executor.h"

namespace fx::viewer {

enum class BufferKind { color, depth, normal, velocity };

// The kind of a plan resource by its name and format: the three scene buffers, else colour.
[[nodiscard]] BufferKind bufferKind(const std::string& name, bool depthFormat);

// What the display of `kind` shows, for the window's caption; "" for colour.
[[nodiscard]] std::string bufferCaption(BufferKind kind, const gl::FrameInputs& camera);

// Linear depth on a log scale from near (black) to far (white), the sky white; normals as
// 0.5 + 0.5 n; velocity as 0.5 + v / kVelocitySpan per axis. The result is RGBA8, opaque.
class BufferView {
 public:
  static constexpr float kVelocitySpan = 32.0f;  // pixels per frame across the whole range

  BufferView() = default;
  ~BufferView();
  BufferView(const BufferView&) = delete;
  BufferView& operator=(const BufferView&) = delete;

  // 0 when the program failed to build (the caption then says so through error()).
  [[nodiscard]] uint32_t toDisplay(uint32_t texture, int width, int height, BufferKind kind,
                                   const gl::FrameInputs& camera);
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  uint32_t program_ = 0, sampler_ = 0, display_ = 0;
  int displayW_ = 0, displayH_ = 0;
  bool tried_ = false;
  std::string error_;
};

}  // namespace fx::viewer
