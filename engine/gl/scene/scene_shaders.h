// GLSL of the scene pass (docs/shading.md): a vertex shader with rigid or skinned transforms and
// a metallic-roughness GGX fragment shader. The velocity and normal outputs are compiled in only
// when the plan renders those buffers.
#pragma once

#include <string>

namespace fx::gl {

struct SceneShaderOptions {
  bool velocity = false;  // out vec2 at location velocityLocation()
  bool normal = false;    // out vec4 at location normalLocation()

  [[nodiscard]] int velocityLocation() const { return 1; }
  [[nodiscard]] int normalLocation() const { return velocity ? 2 : 1; }
};

// Buffer binding points shared with the renderer: the material UBO, the joint and light SSBOs.
inline constexpr int kMaterialBinding = 0;
inline constexpr int kJointsBinding = 1;
inline constexpr int kLightsBinding = 2;

[[nodiscard]] std::string sceneVertexSource(const SceneShaderOptions& options);
[[nodiscard]] std::string sceneFragmentSource(const SceneShaderOptions& options);
// The BRDF functions the fragment shader is built on (fx_alpha, fx_brdf, environmentBrdf), no
// #version line: tests compile them into a compute shader of their own.
[[nodiscard]] const char* sceneBrdfSource();

}  // namespace fx::gl
