// The exact piecewise sRGB functions (IEC 61966-2-1).
#include <doctest/doctest.h>

#include <cmath>

#include "engine/core/srgb.h"

using fx::linearToSrgb;
using fx::srgbToLinear;

TEST_CASE("srgb: known values") {
  CHECK(srgbToLinear(0.0) == 0.0);
  CHECK(srgbToLinear(1.0) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(linearToSrgb(0.0) == 0.0);
  CHECK(linearToSrgb(1.0) == doctest::Approx(1.0).epsilon(1e-15));
  // Mid grey: 0.5 encoded is 0.21404 linear; 18% grey encodes to 0.46135.
  CHECK(srgbToLinear(0.5) == doctest::Approx(0.214041140482232).epsilon(1e-12));
  CHECK(linearToSrgb(0.18) == doctest::Approx(0.461356129500442).epsilon(1e-12));
  // The linear segment.
  CHECK(srgbToLinear(0.02) == doctest::Approx(0.02 / 12.92).epsilon(1e-15));
  CHECK(linearToSrgb(0.001) == doctest::Approx(0.01292).epsilon(1e-15));
  // 8-bit code 128.
  CHECK(srgbToLinear(128.0 / 255.0) == doctest::Approx(0.215860500113899).epsilon(1e-12));
}

TEST_CASE("srgb: round trip over [0, 1] and beyond") {
  for (int i = 0; i <= 10000; ++i) {
    const double v = i / 10000.0;
    CHECK(linearToSrgb(srgbToLinear(v)) == doctest::Approx(v).epsilon(1e-12));
    CHECK(srgbToLinear(linearToSrgb(v)) == doctest::Approx(v).epsilon(1e-12));
  }
  // Above 1 (HDR) the power segment continues.
  CHECK(srgbToLinear(linearToSrgb(4.0)) == doctest::Approx(4.0).epsilon(1e-12));
}

TEST_CASE("srgb: monotonic, and continuous at the knee up to the standard's own jump") {
  // The rounded constants leave steps of +2.3e-9 (EOTF) and -2.9e-8 (OETF) at the knees.
  const double kneeEnc = 0.04045, kneeLin = 0.0031308;
  const double eps = 1e-12;
  CHECK(std::abs(srgbToLinear(kneeEnc + eps) - srgbToLinear(kneeEnc)) < 3e-9);
  CHECK(std::abs(linearToSrgb(kneeLin + eps) - linearToSrgb(kneeLin)) < 3e-8);
  double prevL = srgbToLinear(0.0), prevE = linearToSrgb(0.0);
  for (int i = 1; i <= 100000; ++i) {
    const double v = i / 100000.0;
    REQUIRE(srgbToLinear(v) > prevL);
    REQUIRE(linearToSrgb(v) > prevE);
    prevL = srgbToLinear(v);
    prevE = linearToSrgb(v);
  }
}

TEST_CASE("srgb: negatives follow the linear segment, NaN propagates") {
  CHECK(srgbToLinear(-0.5) == doctest::Approx(-0.5 / 12.92));
  CHECK(linearToSrgb(-0.5) == doctest::Approx(-0.5 * 12.92));
  CHECK(std::isnan(srgbToLinear(std::nan(""))));
  CHECK(std::isnan(linearToSrgb(std::nan(""))));
}
