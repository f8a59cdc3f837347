// Test-side helpers shared by the gaussian_blur, box_blur, bloom, frost and pixelate GPU tests:
// chain text for one effect, comparing with an ImageD reference, and the checks several of them
// make in both modes (identity, rgba8 output, the native rgba16f pipeline).
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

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

// In each mode, the output must be the input exactly: an effect's identity setting.
inline void checkIdentity(const effect::ExpandedChain& chain, const Image& input) {
  renderEachMode(chain, input, [&](effect::PassMode, const RenderResult& r) {
    const Diff d =
        compare(r.output, [&](int x, int y, int c) { return double(r.input.pixel(x, y)[c]); });
    CHECK(d.maxAbs == 0.0);
  });
}

// An rgba8 output (fp32 intermediates) in each mode against `reference(input)`, the input as
// the GPU holds it: quantising to k / 255 is off by at most half a step when rounding to
// nearest, one step whatever rounding the driver uses, so within 1 LSB.
template <class Reference>
void checkRgba8(const effect::ExpandedChain& chain, const Image& input, const std::string& what,
                Reference&& reference) {
  renderEachMode(chain, input, [&](effect::PassMode mode, const RenderResult& r) {
    const Diff d = compareRef(r.output, reference(ref::toDouble(r.input)));
    reportDiff(what + " rgba8 " + modeName(mode), d);
    CHECK_MESSAGE(d.maxAbs <= 1.0 / 255.0, d.maxAbs * 255 << " LSB");
  });
}

// The native rgba16f pipeline in each mode: an rgba16f input, and `stores` truncating rgba16f
// stores on the way to the output. `reference(in)` truncates at the same stores (`in` is the
// input as the GPU holds it); fp32 and double may still fall on different sides of an fp16
// step, 1 ulp <= 2^-10 |v| per store, which the effects' means pass on undamped. Bound:
// stores * 2^-10 * max |input|. `more(r, in)` adds a test's own checks of the same render.
template <class Reference, class More>
void checkFp16Pipeline(const effect::ExpandedChain& chain, const Image& input,
                       const std::string& what, int stores, Reference&& reference, More&& more) {
  renderEachMode(chain, input, {1, graph::Format::rgba16f},
                 [&](effect::PassMode mode, const RenderResult& r) {
                   const ref::ImageD in = ref::toDouble(r.input);
                   const double tol = stores * std::ldexp(1.0, -10) * ref::maxAbs(in);
                   const Diff d = compareRef(r.output, reference(in));
                   reportDiff(what + " fp16 " + modeName(mode), d);
                   CHECK_MESSAGE(d.maxAbs <= tol, d.maxAbs << " > " << tol);
                   more(r, in);
                 });
}

template <class Reference>
void checkFp16Pipeline(const effect::ExpandedChain& chain, const Image& input,
                       const std::string& what, int stores, Reference&& reference) {
  checkFp16Pipeline(chain, input, what, stores, std::forward<Reference>(reference),
                    [](const RenderResult&, const ref::ImageD&) {});
}

}  // namespace fx::test
