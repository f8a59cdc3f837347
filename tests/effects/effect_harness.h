// Runs chains for real on the headless context and compares against CPU references.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/image.h"
#include "engine/effect/chain_annotate.h"
#include "engine/effect/chain_load.h"
#include "engine/gl/executor.h"
#include "engine/graph/plan.h"
#include "tests/gl/gl_test_context.h"

namespace fx::test {

inline constexpr float kInf = std::numeric_limits<float>::infinity();
inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

inline std::string repoPath(const std::string& rel) {
  return std::string(FXGRAPH_SOURCE_DIR) + "/" + rel;
}

// A chain from JSON text, resolved against the repo's effects/.
inline Result<effect::ExpandedChain> chainFromText(const std::string& text,
                                                   const effect::ExpandOptions& options = {}) {
  return effect::loadAndExpandChain(effect::ChainSource::text(text, "test-chain.json"),
                                    {repoPath("effects")}, options);
}

// Uniform noise in [lo, hi), RGBA, from a fixed seed.
inline Image noiseImage(int w, int h, uint32_t seed, float lo = 0.0f, float hi = 1.0f) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(size_t(w) * size_t(h) * 4);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> dist(lo, hi);
  for (float& v : img.rgba) v = dist(rng);
  return img;
}

// Every pixel (r, g, b, a): constant images of colour, depth or velocity for the tests.
inline Image flatImage(int w, int h, float r, float g = 0.0f, float b = 0.0f, float a = 0.0f) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(size_t(w) * size_t(h) * 4);
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i] = r, img.rgba[i + 1] = g, img.rgba[i + 2] = b, img.rgba[i + 3] = a;
  }
  return img;
}

// Every pixel an opaque grey (v, v, v, 1).
inline Image greyImage(int w, int h, float v) { return flatImage(w, h, v, v, v, 1.0f); }

// Opaque greys with a vertical edge: `left` in the columns x < edge, `right` from there on.
inline Image greyStep(int w, int h, int edge, float left, float right) {
  Image img = greyImage(w, h, right);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < edge; ++x) {
      float* px = img.pixel(x, y);
      px[0] = px[1] = px[2] = left;
    }
  return img;
}

// How many channel values of `img` (an Image or a reference's ImageD) are NaN or infinite.
template <class Img>
int countNonFinite(const Img& img) {
  int n = 0;
  for (auto v : img.rgba) n += std::isfinite(v) ? 0 : 1;
  return n;
}

// A number as a chain's parameter value in JSON text (std::to_string's six decimals).
inline std::string paramText(double v) { return std::to_string(v); }

// A chain of one probe effect of tests/effects (blue_noise_probe, camera_probe, noise_probe),
// `params` its parameters as the text of a JSON object, writing rgba32f. A load error ends the
// test case.
inline effect::ExpandedChain probeChain(const std::string& probe, const std::string& params) {
  auto chain = chainFromText(R"({"effect_path": [")" + repoPath("tests/effects") +
                             R"("], "output_format": "rgba32f", "effects": [{"effect": ")" + probe +
                             R"(", "params": )" + params + "}]}");
  REQUIRE_MESSAGE(chain.ok(), errorText(chain));
  return std::move(chain.value());
}

struct RenderResult {
  Image output;
  Image input;  // scene.color as the GPU holds it (after its format's rounding)
  std::vector<gl::PassInfo> passes;
};

// Renders `frames` frames of the chain over `input` and reads `output` back as floats.
inline Result<RenderResult> renderChain(const effect::ExpandedChain& expanded, const Image& input,
                                        effect::PassMode mode, int frames = 1,
                                        graph::Format inputFormat = graph::Format::rgba32f) {
  glContext();
  const effect::ExpandedChain chain = effect::withMode(expanded, mode);
  auto plan = graph::compile(chain.graph, {input.width, input.height});
  if (!plan) return plan.errors();
  gl::Executor ex;
  ex.setImportImage(graph::kSceneColor, input, inputFormat);
  if (Status st = ex.prepare(plan.value(), chain); !st) return st.errors();
  gl::FrameInputs in;
  for (int f = 0; f < frames; ++f) {
    in.time = f / 60.0;
    ex.runFrame(in);
  }
  RenderResult r;
  auto out = ex.readImage(graph::kOutput);
  if (!out) return out.errors();
  r.output = std::move(out.value());
  auto sc = ex.readImage(graph::kSceneColor);
  if (!sc) return sc.errors();
  r.input = std::move(sc.value());
  r.passes = ex.passes();
  return r;
}

// Scene buffers given as imports, for effects that read them in tests without a scene: depth as
// r32f (window depth in channel 0), velocity and normal as rgba32f. Null ones are not set.
struct SceneImports {
  const Image* depth = nullptr;
  const Image* velocity = nullptr;
  const Image* normal = nullptr;
};

// Plans `chain` at scene.color's size and prepares `ex` with scene.color (rgba32f) and the scene
// imports that `scene` holds. A plan or prepare failure ends the test case.
inline void prepareWithScene(gl::Executor& ex, const effect::ExpandedChain& chain,
                             const Image& color, const SceneImports& scene) {
  auto plan = graph::compile(chain.graph, {color.width, color.height});
  REQUIRE_MESSAGE(plan.ok(), errorText(plan));
  ex.setImportImage(graph::kSceneColor, color, graph::Format::rgba32f);
  if (scene.depth) ex.setImportImage(graph::kSceneDepth, *scene.depth, graph::Format::r32f);
  if (scene.velocity)
    ex.setImportImage(graph::kSceneVelocity, *scene.velocity, graph::Format::rgba32f);
  if (scene.normal) ex.setImportImage(graph::kSceneNormal, *scene.normal, graph::Format::rgba32f);
  const Status st = ex.prepare(plan.value(), chain);
  REQUIRE_MESSAGE(st.ok(), errorText(st));
}

// Renders `frames` frames of `expanded` in `mode` over scene.color `color` with the scene
// imports, every frame with the frame inputs `in` (the camera's built-ins, planes and time), and
// reads back the output and scene.color. A plan, prepare or read-back failure ends the test case.
inline RenderResult renderWithScene(const effect::ExpandedChain& expanded, const Image& color,
                                    const SceneImports& scene, effect::PassMode mode,
                                    const gl::FrameInputs& in = {}, int frames = 1) {
  glContext();
  const effect::ExpandedChain chain = effect::withMode(expanded, mode);
  gl::Executor ex;
  prepareWithScene(ex, chain, color, scene);
  for (int f = 0; f < frames; ++f) ex.runFrame(in);
  RenderResult r;
  auto out = ex.readImage(graph::kOutput);
  REQUIRE(out.ok());
  r.output = std::move(out.value());
  auto sc = ex.readImage(graph::kSceneColor);
  REQUIRE(sc.ok());
  r.input = std::move(sc.value());
  r.passes = ex.passes();
  return r;
}

// Largest |a - b| over RGBA, and where.
struct Diff {
  double maxAbs = 0, maxRel = 0;
  int x = -1, y = -1, c = -1;
  bool nonFinite = false;
};

template <class Ref>
Diff compare(const Image& gpu, const Ref& ref, int channels = 4) {
  Diff d;
  for (int y = 0; y < gpu.height; ++y)
    for (int x = 0; x < gpu.width; ++x)
      for (int c = 0; c < channels; ++c) {
        const double g = gpu.pixel(x, y)[c], r = ref(x, y, c);
        if (!std::isfinite(g) && std::isfinite(r)) d.nonFinite = true;
        const double a = std::abs(g - r);
        const double rel = a / std::max(1e-6, std::abs(r));
        if (a > d.maxAbs) d = {a, std::max(d.maxRel, rel), x, y, c, d.nonFinite};
        d.maxRel = std::max(d.maxRel, rel);
      }
  return d;
}

// ---- Every test runs each effect in both execution modes --------------------------------------

inline std::string modeName(effect::PassMode m) {
  return m == effect::PassMode::compute ? "compute" : "fragment";
}

// Runs `body(mode)` once per execution mode, compute then fragment. Every check that fails
// inside says which mode it failed in ("mode: fragment").
template <class Body>
void forEachMode(Body&& body) {
  for (effect::PassMode mode : {effect::PassMode::compute, effect::PassMode::fragment}) {
    INFO("mode: " << modeName(mode));
    body(mode);
  }
}

// How renderEachMode renders: renderChain's frames and scene.color format.
struct RenderOptions {
  int frames = 1;
  graph::Format inputFormat = graph::Format::rgba32f;
};

// Renders `chain` over `input` in each mode (forEachMode) and hands the result to
// `check(mode, result)`. A render that fails ends the test case, with its errors.
template <class Check>
void renderEachMode(const effect::ExpandedChain& chain, const Image& input,
                    const RenderOptions& options, Check&& check) {
  forEachMode([&](effect::PassMode mode) {
    const Result<RenderResult> r =
        renderChain(chain, input, mode, options.frames, options.inputFormat);
    REQUIRE_MESSAGE(r.ok(), errorText(r));
    check(mode, r.value());
  });
}

template <class Check>
void renderEachMode(const effect::ExpandedChain& chain, const Image& input, Check&& check) {
  renderEachMode(chain, input, RenderOptions{}, std::forward<Check>(check));
}

}  // namespace fx::test
