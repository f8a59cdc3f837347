// Helpers for the colour-effect tests (tonemap, color_grade, motion_blur_feedback,
// tint_gradient, chains): per-frame input sequences, tolerance checks that report the worst
// pixel, test images and .cube files.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "engine/effect/cube_lut.h"
#include "tests/effects/effect_harness.h"

namespace fx::test {

// Values that break careless arithmetic: signed zeros, negatives, tiny and huge magnitudes,
// fp16's largest value and beyond, the infinities and NaN.
inline constexpr float kHardValues[] = {0.0f, -0.0f, -1.0f, -1e30f, -kInf, 1e-8f, 1e-4f, 0.18f,
                                        1.0f, 1e4f,  65504, 7e4f,   1e6f,  3e38f, kInf,  kNaN};

// A .cube file that must load: the test stops with the loader's errors otherwise.
inline effect::CubeLut loadLut(const std::string& path) {
  auto lut = effect::loadCube(path);
  REQUIRE_MESSAGE(lut.ok(), errorText(lut));
  return std::move(lut.value());
}

// Renders one frame per entry of `inputs` (all of one size), re-uploading scene.color before
// each frame, and reads `output` after every frame. Frame f runs at fx_time = f / 60.
inline Result<std::vector<Image>> renderSequence(
    const effect::ExpandedChain& expanded, const std::vector<Image>& inputs, effect::PassMode mode,
    graph::Format inputFormat = graph::Format::rgba32f) {
  glContext();
  const effect::ExpandedChain chain = effect::withMode(expanded, mode);
  auto plan = graph::compile(chain.graph, {inputs[0].width, inputs[0].height});
  if (!plan) return plan.errors();
  gl::Executor ex;
  ex.setImportImage(graph::kSceneColor, inputs[0], inputFormat);
  if (Status st = ex.prepare(plan.value(), chain); !st) return st.errors();
  std::vector<Image> outputs;
  for (size_t f = 0; f < inputs.size(); ++f) {
    ex.setImportImage(graph::kSceneColor, inputs[f], inputFormat);
    gl::FrameInputs in;
    in.time = double(f) / 60.0;
    ex.runFrame(in);
    auto out = ex.readImage(graph::kOutput);
    if (!out) return out.errors();
    outputs.push_back(std::move(out.value()));
  }
  return outputs;
}

// renderSequence in each mode (forEachMode), handing the outputs to `check(mode, outputs)`. A
// render that fails ends the test case, with its errors.
template <class Check>
void sequenceEachMode(const effect::ExpandedChain& chain, const std::vector<Image>& inputs,
                      Check&& check) {
  forEachMode([&](effect::PassMode mode) {
    const Result<std::vector<Image>> out = renderSequence(chain, inputs, mode);
    REQUIRE_MESSAGE(out.ok(), errorText(out));
    check(mode, out.value());
  });
}

// A double with all its digits, for parameter values written into chain JSON.
inline std::string jsonNumber(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// Mesa's software rasteriser (CI) rather than a hardware GPU.
inline bool isLlvmpipe() {
  return glContext().info().renderer.find("llvmpipe") != std::string::npos;
}

// The worst error of a comparison and where it happened.
struct Worst {
  double err = 0;  // in the unit of the check (relative, LSB, ...)
  double gpu = 0, ref = 0;
  int x = -1, y = -1, c = -1;
  bool nonFinite = false;
  [[nodiscard]] std::string str() const {
    std::ostringstream s;
    s.precision(9);
    s << err << " at (" << x << ", " << y << ") channel " << c << ": gpu " << gpu << " ref " << ref
      << (nonFinite ? " [non-finite output]" : "");
    return s.str();
  }
};

// error(x, y, c, gpu) -> the error in the check's unit; NaN/Inf on the GPU is flagged.
inline Worst worstOf(const Image& gpu, int channels,
                     const std::function<double(int, int, int, double, double*)>& error) {
  Worst w;
  for (int y = 0; y < gpu.height; ++y)
    for (int x = 0; x < gpu.width; ++x)
      for (int c = 0; c < channels; ++c) {
        const double g = gpu.pixel(x, y)[c];
        double ref = 0;
        const double e = error(x, y, c, g, &ref);
        if (!std::isfinite(g)) w.nonFinite = true;
        if (e > w.err || !std::isfinite(e))
          w = {std::isfinite(e) ? e : 1e300, g, ref, x, y, c, w.nonFinite || !std::isfinite(g)};
      }
  return w;
}

// |gpu - ref| / max(|ref|, floor): relative error with an absolute floor near 0.
inline Worst relativeError(const Image& gpu, const std::function<double(int, int, int)>& ref,
                           double floor, int channels = 4) {
  return worstOf(gpu, channels, [&](int x, int y, int c, double g, double* r) {
    *r = ref(x, y, c);
    return std::abs(g - *r) / std::max(std::abs(*r), floor);
  });
}

// 8-bit output: |round(gpu * 255) - round(ref * 255)| in LSB (the readback holds k / 255), ref
// in [0, 1] before quantisation.
inline Worst lsbError(const Image& gpu, const std::function<double(int, int, int)>& ref,
                      int channels = 4) {
  return worstOf(gpu, channels, [&](int x, int y, int c, double g, double* r) {
    *r = ref(x, y, c);
    return std::abs(std::round(g * 255.0) - std::round(std::clamp(*r, 0.0, 1.0) * 255.0));
  });
}

inline Image blankImage(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(size_t(w) * size_t(h) * 4, 0.0f);
  return img;
}

// The colour grade's hard inputs, one column each (NaN, +-Inf, 1e6, fp16 overflow 7e4, 65504,
// -1e6, 1e-8, 0, 1, -0.3), in three rows: grey, one channel of a colour, and blue and alpha.
inline Image gradeHardInputs() {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float hard[] = {nan, inf, -inf, 1e6f, 7e4f, 65504.0f, -1e6f, 1e-8f, 0.0f, 1.0f, -0.3f};
  const int n = int(std::size(hard));
  Image input = blankImage(n, 3);
  for (int x = 0; x < n; ++x) {
    const float v = hard[x];
    const float rows[3][4] = {{v, v, v, 1}, {v, 0.4f, 0.1f, 1}, {0.7f, 2.0f, v, v}};
    for (int y = 0; y < 3; ++y) std::copy(rows[y], rows[y] + 4, input.pixel(x, y));
  }
  return input;
}

// Every RGB value of `out` is finite and within fp16's range (|v| <= 65504).
inline void checkFiniteWithinHalf(const Image& out) {
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const float g = out.pixel(x, y)[c];
        CHECK_MESSAGE((std::isfinite(g) && std::abs(g) <= 65504.0f), x << "," << y << ": " << g);
      }
}

// Log-uniform magnitudes in [lo, hi] per channel, alpha uniform in [0, 1].
inline Image logNoiseImage(int w, int h, uint32_t seed, double lo, double hi) {
  Image img = blankImage(w, h);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(std::log(lo), std::log(hi)), a(0.0, 1.0);
  for (size_t k = 0; k < img.rgba.size(); ++k)
    img.rgba[k] = float(k % 4 == 3 ? a(rng) : std::exp(u(rng)));
  return img;
}

// A .cube file of size n from f(r, g, b) -> rgb on the lattice point's domain coordinates.
inline std::string writeCube(
    const std::string& name, int n, const float domainMin[3], const float domainMax[3],
    const std::function<std::array<double, 3>(double, double, double)>& f) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("fxgraph-test-" + name + ".cube")).string();
  std::ofstream out(path);
  out.precision(9);
  out << "TITLE \"" << name << "\"\nLUT_3D_SIZE " << n << "\n";
  out << "DOMAIN_MIN " << domainMin[0] << " " << domainMin[1] << " " << domainMin[2] << "\n";
  out << "DOMAIN_MAX " << domainMax[0] << " " << domainMax[1] << " " << domainMax[2] << "\n";
  for (int b = 0; b < n; ++b)
    for (int g = 0; g < n; ++g)
      for (int r = 0; r < n; ++r) {
        const int idx[3] = {r, g, b};
        double in[3];
        for (int c = 0; c < 3; ++c)
          in[c] = domainMin[c] + (domainMax[c] - domainMin[c]) * idx[c] / double(n - 1);
        const auto v = f(in[0], in[1], in[2]);
        out << float(v[0]) << " " << float(v[1]) << " " << float(v[2]) << "\n";
      }
  return path;
}

}  // namespace fx::test
