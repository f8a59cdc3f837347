// bloom's dual_kawase and box qualities in the CPU reference (tests/reference/bloom.h); the GPU
// runs them in every test of test_bloom.cpp, which loops over all qualities.
#include <algorithm>
#include <cmath>

#include "tests/effects/effect_harness.h"
#include "tests/reference/bloom.h"

namespace {

using fx::ref::BloomParams;
using fx::ref::BloomPath;
using fx::ref::ImageD;

ImageD hdr(int w, int h, uint32_t seed) {
  ImageD img = fx::ref::toDouble(fx::test::noiseImage(w, h, seed, 0.0f, 1.0f));
  for (size_t k = 0; k < img.rgba.size(); ++k)
    if (k % 4 != 3) img.rgba[k] = 4.0 * img.rgba[k] * img.rgba[k] * img.rgba[k];
  return img;
}

}  // namespace

TEST_CASE("bloom dual_kawase: every tap's fraction is on the 8-bit filter grid") {
  // Down taps sit on texel corners (fraction 1/2), up taps at (p + 0.5) / 2 plus multiples of
  // 1/2 (fractions 1/4 and 3/4): a filter that rounds its weights to 1/256 gets them exactly,
  // so the rounded model is the exact one to double rounding, at odd sizes too. A tap placed a
  // quarter texel off would change the result by far more.
  BloomParams p{1.0, 0.5, 0.8, 6};
  p.path = BloomPath::dualKawase;
  for (const ImageD& in : {hdr(128, 96, 4), hdr(67, 45, 2), hdr(5, 3, 1)}) {
    const fx::ref::BloomResult exact = fx::ref::bloom(in, p);
    const fx::ref::BloomResult rounded = fx::ref::bloom(in, p, false, fx::ref::bloomRoundedFilter8);
    CHECK(fx::ref::maxAbsDiff(rounded.output, exact.output) <= 1e-12 * (1 + exact.largestStored));
  }
}

TEST_CASE("bloom dual_kawase and box: a constant image gives constant levels") {
  // Weights 4 + 4 * 1 = 8 (down) and 4 * 1 + 4 * 2 = 12 (up) sum to their divisors, and the box
  // is a mean, so a constant above the threshold (3 - 1 = 2 passes) stays 2 on every level, the
  // borders included (clamp-to-edge repeats the constant).
  for (BloomPath path : {BloomPath::dualKawase, BloomPath::box}) {
    BloomParams p{1.0, 0.0, 0.5, 4};
    p.path = path;
    ImageD in(40, 24);
    for (size_t k = 0; k < in.rgba.size(); ++k) in.rgba[k] = k % 4 == 3 ? 1.0 : 3.0;
    const fx::ref::BloomResult r = fx::ref::bloom(in, p);
    for (const ImageD& level : r.down)
      for (size_t k = 0; k < level.rgba.size(); ++k)
        if (k % 4 != 3) CHECK(level.rgba[k] == doctest::Approx(2.0).epsilon(1e-12));
  }
}
