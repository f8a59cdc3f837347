// The built-in uniforms every effect pass can read, in one table: the wrapper declares them
// (glsl_wrap.cpp) and the executor looks them up and sets them (engine/gl/builtin_uniforms.h),
// both from this list. A new built-in is one line here plus its value in the executor.
#pragma once

#include <cstddef>

namespace fx::effect {

// X(id, GLSL type, GLSL name, scope, what it holds). Scope `all` is declared in every pass;
// `compute` only in the compute wrapper, which dispatches over a sub-rectangle.
#define FX_BUILTIN_UNIFORMS(X)                                                               \
  X(resolution, "vec2", "fx_resolution", all, "output size in pixels")                       \
  X(texel, "vec2", "fx_texel", all, "1 / fx_resolution")                                     \
  X(time, "float", "fx_time", all, "seconds since the start")                                \
  X(deltaTime, "float", "fx_delta_time", all, "seconds since the previous frame")            \
  X(frame, "int", "fx_frame", all, "frame index, 0 first")                                   \
  X(iteration, "int", "fx_iteration", all, "this instance of a repeated pass, 0-based")      \
  X(iterations, "int", "fx_iterations", all, "how many instances the pass has")              \
  X(historyValid, "bool", "fx_history_valid", all,                                           \
    "false while history textures hold no previous frame yet")                               \
  X(nearPlane, "float", "fx_near", all, "the camera's near plane")                           \
  X(farPlane, "float", "fx_far", all, "the camera's far plane")                              \
  X(viewProj, "mat4", "fx_view_proj", all, "this frame's view-projection")                   \
  X(prevViewProj, "mat4", "fx_prev_view_proj", all, "the previous frame's")                  \
  X(invViewProj, "mat4", "fx_inv_view_proj", all, "inverse of fx_view_proj")                 \
  X(view, "mat4", "fx_view", all, "this frame's view (world to view space)")                 \
  X(proj, "mat4", "fx_proj", all, "this frame's projection (view to clip space)")            \
  X(invView, "mat4", "fx_inv_view", all, "inverse of fx_view (the camera's world matrix)")   \
  X(invProj, "mat4", "fx_inv_proj", all, "inverse of fx_proj")                               \
  X(origin, "ivec2", "fx_origin", compute, "first pixel of the region this dispatch covers") \
  X(extent, "ivec2", "fx_extent", compute, "size of that region")

enum class Builtin : unsigned char {
#define FX_BUILTIN_ENUM(id, type, name, scope, doc) id,
  FX_BUILTIN_UNIFORMS(FX_BUILTIN_ENUM)
#undef FX_BUILTIN_ENUM
};

enum class BuiltinScope : unsigned char { all, compute };

struct BuiltinInfo {
  const char* type;
  const char* name;
  BuiltinScope scope;
  const char* doc;
};

inline constexpr BuiltinInfo kBuiltinInfo[] = {
#define FX_BUILTIN_INFO(id, type, name, scope, doc) {type, name, BuiltinScope::scope, doc},
    FX_BUILTIN_UNIFORMS(FX_BUILTIN_INFO)
#undef FX_BUILTIN_INFO
};

inline constexpr size_t kBuiltinCount = sizeof(kBuiltinInfo) / sizeof(kBuiltinInfo[0]);

}  // namespace fx::effect
