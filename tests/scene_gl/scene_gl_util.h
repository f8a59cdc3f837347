// Shared by the GPU scene tests: render a glTF file through a chain whose probe effects read the
// scene buffers a test wants back, then read them.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/gl/scene/scene_chain_renderer.h"
#include "tests/cli_runner.h"
#include "tests/gl/gl_test_context.h"
#include "tests/gltf_samples.h"

namespace fx::test {

inline std::string defaultScene() {
  return std::string(FXGRAPH_SOURCE_DIR) + "/assets/scenes/default.gltf";
}

// A chain with one probe per buffer ("depth", "velocity", "normal"): each reads scene.BUFFER,
// so the plan renders it. No probe: the plan renders scene.color alone.
inline std::string probeChain(const std::vector<std::string>& buffers) {
  std::string effects, name = "probe";
  for (const std::string& b : buffers) {
    effects += std::string(effects.empty() ? "" : ", ") + "{\"effect\": \"probe_" + b + "\"}";
    name += "_" + b;
  }
  return writeScratch(name + ".json", "{\"effect_path\": [\"" + std::string(FXGRAPH_SOURCE_DIR) +
                                          "/tests/scene_gl/effects\"], \"output_format\": "
                                          "\"rgba16f\", \"effects\": [" +
                                          effects + "]}");
}

struct SceneFrame {
  std::unique_ptr<gl::SceneChainRenderer> renderer;
  Image color, depth, velocity, normal;  // read back where rendered; top row first
};

// Settings that render at width x height without GPU timers (tests read pixels, not times).
inline gl::SceneRenderSettings untimedSettings(int width, int height) {
  gl::SceneRenderSettings s;
  s.render.width = width;
  s.render.height = height;
  s.render.timers = false;
  return s;
}

// Loads `scene` into a chain with probes for `buffers`, renders one frame at time t (the
// previous frame at t - dt) and reads back scene.color and every buffer rendered.
inline Result<SceneFrame> renderScene(const std::string& scene,
                                      const std::vector<std::string>& buffers, int width,
                                      int height, double t = 0.0, double dt = 1.0 / 60.0,
                                      const gl::SceneRendererOptions& options = {}) {
  glContext();
  SceneFrame f;
  f.renderer = std::make_unique<gl::SceneChainRenderer>();
  gl::SceneRenderSettings s = untimedSettings(width, height);
  s.scene = scene;
  s.renderer = options;
  if (Status st = f.renderer->load(probeChain(buffers), s); !st) return st.errors();
  f.renderer->renderFrame(t, dt);
  gl::Executor& ex = f.renderer->executor();
  auto read = [&](const char* name, Image& into) {
    if (ex.plan().findResource(name) < 0) return;
    if (auto img = ex.readImage(name)) into = std::move(img.value());
  };
  read(graph::kSceneColor, f.color);
  read(graph::kSceneDepth, f.depth);
  read(graph::kSceneVelocity, f.velocity);
  read(graph::kSceneNormal, f.normal);
  return f;
}

// Fraction of pixels with geometry (depth below the cleared 1).
inline double coverage(const Image& depth) {
  size_t n = 0;
  for (size_t k = 0; k < depth.rgba.size(); k += 4) n += depth.rgba[k] < 1.0f ? 1 : 0;
  return double(n) / double(depth.rgba.size() / 4);
}

inline double luminance(const float* px) {
  return 0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2];
}

// Variance of luminance over the whole image (linear HDR): 0 for a flat fill, so an empty frame
// (background only) or a model drawn in the background colour fails.
inline double colorVariance(const Image& color) {
  double sum = 0, sum2 = 0;
  const size_t n = color.rgba.size() / 4;
  for (size_t k = 0; k + 3 < color.rgba.size(); k += 4) {
    const double l = luminance(&color.rgba[k]);
    sum += l;
    sum2 += l * l;
  }
  if (n == 0) return 0.0;
  const double mean = sum / double(n);
  return sum2 / double(n) - mean * mean;
}

}  // namespace fx::test
