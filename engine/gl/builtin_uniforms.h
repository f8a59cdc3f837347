// The built-in uniforms (engine/effect/builtins.h) of one program: their locations, looked up
// once at prepare, and their values, set every frame.
#pragma once

#include "engine/core/screen_rect.h"
#include "engine/effect/builtins.h"
#include "engine/gl/program_cache.h"

namespace fx::gl {

struct FrameInputs;

// What a frame gives every pass, besides the camera and time in FrameInputs.
struct BuiltinFrame {
  const FrameInputs* inputs = nullptr;
  int frame = 0;
  bool historyValid = false;
};

// What differs per pass: its output's size, its instance of a repeated pass and, for compute,
// the rectangle it dispatches over.
struct BuiltinPass {
  int width = 0, height = 0;
  int iteration = 0, iterations = 1;
  PixelRect dispatch;
};

class BuiltinLocations {
 public:
  void lookUp(const CachedProgram& program);
  [[nodiscard]] int operator[](effect::Builtin b) const { return loc_[size_t(b)]; }
  // Sets every built-in the program uses.
  void set(uint32_t program, const BuiltinFrame& frame, const BuiltinPass& pass) const;

 private:
  int loc_[effect::kBuiltinCount] = {};
};

}  // namespace fx::gl
