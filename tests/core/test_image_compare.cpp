// The error metrics of fxgraph frontier (docs/speed-vs-error.md, "Metrics") on images whose
// errors are known by construction, and SSIM against scikit-image's implementation.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "engine/core/image_compare.h"
#include "engine/core/srgb.h"

namespace {

fx::Image constant(int w, int h, float r, float g, float b) {
  fx::Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(size_t(w) * size_t(h) * 4);
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i] = r;
    img.rgba[i + 1] = g;
    img.rgba[i + 2] = b;
    img.rgba[i + 3] = 1;
  }
  return img;
}

}  // namespace

TEST_CASE("compareImages: an image against itself has no error") {
  const fx::Image a = constant(7, 5, 0.25f, 2.0f, -1.0f);
  const auto e = fx::compareImages(a, a, fx::DisplayEncoding::srgb);
  REQUIRE(e);
  CHECK(e->maxAbs == 0);
  CHECK(e->rmse == 0);
  CHECK(std::isinf(e->psnr));
  CHECK(e->maxSteps == 0);
  CHECK(e->overOneStep == 0);
  CHECK(e->ssim == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("compareImages: linear metrics of a known offset") {
  const fx::Image ref = constant(8, 8, 0.5f, 0.5f, 0.5f);
  fx::Image test = ref;
  test.pixel(3, 4)[1] = 0.5f + 0.125f;  // one channel of one pixel off by 1/8
  const auto e = fx::compareImages(test, ref, fx::DisplayEncoding::encoded);
  REQUIRE(e);
  CHECK(e->maxAbs == 0.125);
  const double rmse = std::sqrt(0.125 * 0.125 / (8.0 * 8.0 * 3.0));
  CHECK(e->rmse == doctest::Approx(rmse).epsilon(1e-12));
  CHECK(e->psnr == doctest::Approx(20 * std::log10(1.0 / rmse)).epsilon(1e-12));
  // Display-referred values: 0.5 and 0.625 are codes 128 and 159 (lround of 127.5 and 159.375).
  CHECK(e->maxSteps == 31);
  CHECK(e->overOneStep == doctest::Approx(1.0 / 64.0));
}

TEST_CASE("compareImages: the PSNR peak follows an HDR reference") {
  const fx::Image ref = constant(4, 4, 4.0f, 0.0f, 0.0f);
  const fx::Image test = constant(4, 4, 4.0f, 0.0f, 0.04f);
  const auto e = fx::compareImages(test, ref, fx::DisplayEncoding::srgb);
  REQUIRE(e);
  const double rmse = std::sqrt(0.04f * 0.04f / 3.0);
  CHECK(e->psnr == doctest::Approx(20 * std::log10(4.0 / rmse)).epsilon(1e-6));
}

TEST_CASE("compareImages: display steps go through the sRGB encoding") {
  // Linear 0.2 and 0.21 encode to 0.4845 and 0.4956 in sRGB: codes 124 and 126, two steps.
  const fx::Image ref = constant(3, 3, 0.2f, 0.2f, 0.2f);
  const fx::Image test = constant(3, 3, 0.21f, 0.2f, 0.2f);
  const auto e = fx::compareImages(test, ref, fx::DisplayEncoding::srgb);
  REQUIRE(e);
  const int expected = int(std::lround(fx::linearToSrgb(0.21f) * 255)) -
                       int(std::lround(fx::linearToSrgb(0.2f) * 255));
  CHECK(expected == 2);
  CHECK(e->maxSteps == expected);
  CHECK(e->overOneStep == 1.0);
  // Values above 1 clamp: 1.5 and 3.0 both show as white.
  const auto clipped = fx::compareImages(constant(2, 2, 3, 3, 3), constant(2, 2, 1.5f, 1.5f, 1.5f),
                                         fx::DisplayEncoding::srgb);
  REQUIRE(clipped);
  CHECK(clipped->maxSteps == 0);
  CHECK(clipped->maxAbs == 1.5);
}

TEST_CASE("compareImages: NaN and Inf in the output are counted and make the error infinite") {
  const fx::Image ref = constant(4, 2, 0.5f, 0.5f, 0.5f);
  fx::Image test = ref;
  test.pixel(1, 1)[0] = std::nanf("");
  test.pixel(2, 0)[2] = INFINITY;
  const auto e = fx::compareImages(test, ref, fx::DisplayEncoding::srgb);
  REQUIRE(e);
  CHECK(e->nonFinite == 2);
  CHECK(std::isinf(e->maxAbs));
  CHECK(std::isinf(e->rmse));
  CHECK(e->maxSteps == 255);
  CHECK(e->overOneStep == doctest::Approx(2.0 / 8.0));
  // Where the reference itself is not finite the pixel is left out, not held against the test.
  fx::Image badRef = ref;
  badRef.pixel(0, 0)[1] = std::nanf("");
  const auto r = fx::compareImages(ref, badRef, fx::DisplayEncoding::srgb);
  REQUIRE(r);
  CHECK(r->referenceNonFinite == 1);
  CHECK(r->maxAbs == 0);
}

TEST_CASE("compareImages: images of different sizes are not compared") {
  CHECK_FALSE(fx::compareImages(constant(2, 3, 0, 0, 0), constant(3, 2, 0, 0, 0),
                                fx::DisplayEncoding::srgb));
}

TEST_CASE("ssim matches scikit-image on a noise pattern") {
  // The expected value is skimage.metrics.structural_similarity(a, b, gaussian_weights=True,
  // sigma=1.5, use_sample_covariance=False, data_range=1.0) on these arrays (scikit-image
  // 0.19.3, Debian 12), computed once offline.
  const int w = 16, h = 12;
  std::vector<double> a(size_t(w) * h), b(a.size());
  uint64_t s = 1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      s = (s * 1103515245 + 12345) % (uint64_t(1) << 31);
      const size_t i = size_t(y) * w + x;
      a[i] = double(s) / double(uint64_t(1) << 31);
      b[i] = 0.8 * a[i] + 0.1 + 0.05 * ((x * 7 + y * 3) % 5) / 5.0;
    }
  CHECK(fx::ssim(a, b, w, h) == doctest::Approx(0.9739874660597626).epsilon(1e-9));
  CHECK(fx::ssim(a, a, w, h) == doctest::Approx(1.0).epsilon(1e-12));
}
