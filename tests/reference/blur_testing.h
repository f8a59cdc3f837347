// Test-side helpers shared by the gaussian_blur, box_blur, bloom, frost and pixelate GPU tests:
// chain text for one effect, rendering in both modes, and comparing with an ImageD reference.
#pragma once

#include <cstdlib>
#include <string>

#include "tests/effects/effect_harness.h"
#include "tests/reference/blur.h"

namespace fx::test {

// A one-effect chain; `params` is the JSON object's inside, e.g. "\"sigma\": 2".
inline std::string oneEffectChain(const std::string& effect, const std::string& params,
                                  const std::string& outputFormat = "rgba32f") {
  return R"({"effects": [{"effect": ")" + effect + R"(", "params": {)" + params +
         R"(}}], "output_format": ")" + outputFormat + R"("})";
}

// Every 16-bit float intermediate promoted to rgba32f: accuracy tests.
inline effect::ExpandOptions fp32Options() {
  effect::ExpandOptions o;
  o.fp32 = true;
  return o;
}

inline Diff compareRef(const Image& gpu, const ref::ImageD& ref, int channels = 4) {
  return compare(
      gpu, [&](int x, int y, int c) { return ref.at(x, y, c); }, channels);
}

// Measured errors are printed when FX_EFFECT_ERRORS is set (for reports), silent otherwise.
inline void reportDiff(const std::string& what, const Diff& d) {
  if (std::getenv("FX_EFFECT_ERRORS"))
    MESSAGE(what << ": max abs " << d.maxAbs << " at " << d.x << "," << d.y << " c" << d.c
                 << ", max rel " << d.maxRel);
}

inline std::string modeName(effect::PassMode m) {
  return m == effect::PassMode::compute ? "compute" : "fragment";
}

}  // namespace fx::test
