// The bundled images (tools/make-assets.py) load and have the properties effects rely on.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/image.h"

using fx::ColorSpace;
using fx::loadImage;

namespace {
const std::string kAssets = std::string(FXGRAPH_SOURCE_DIR) + "/assets/";
}

TEST_CASE("assets: input.hdr is 640x360 linear HDR with emitters for bloom") {
  auto r = loadImage(kAssets + "images/input.hdr", ColorSpace::raw);
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  CHECK(r->width == 640);
  CHECK(r->height == 360);
  float maxV = 0;
  size_t above4 = 0, finite = 0;
  for (size_t i = 0; i < r->rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const float v = r->rgba[i];
    finite += std::isfinite(v) && v >= 0;
    maxV = std::max(maxV, v);
    above4 += v > 4.0f;
  }
  CHECK(finite == r->rgba.size() / 4 * 3);
  CHECK(maxV >= 40.0f);  // the sun's core
  CHECK(maxV <= 51.0f);
  CHECK(above4 > 200);  // sun, lamps and neon: enough bright pixels to bloom
  // The sky is above the ground: the top row is bluer than it is red.
  const float* top = r->pixel(320, 0);
  CHECK(top[2] > top[0]);
}

TEST_CASE("assets: input_small.png is 128x72 sRGB, opaque") {
  auto r = loadImage(kAssets + "images/input_small.png", ColorSpace::srgb_to_linear);
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  CHECK(r->width == 128);
  CHECK(r->height == 72);
  for (size_t i = 3; i < r->rgba.size(); i += 4) REQUIRE(r->rgba[i] == 1.0f);
}

TEST_CASE("assets: noise.png is 256x256 and tiles seamlessly") {
  auto r = loadImage(kAssets + "textures/noise.png", ColorSpace::raw);
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  REQUIRE(r->width == 256);
  REQUIRE(r->height == 256);
  // Smooth RGB: the step across the wrap-around seam is no larger than steps inside.
  auto step = [&](int x0, int y0, int x1, int y1) {
    double s = 0;
    for (int c = 0; c < 3; ++c)
      s = std::max(s, double(std::fabs(r->pixel(x0, y0)[c] - r->pixel(x1, y1)[c])));
    return s;
  };
  double inner = 0, seam = 0;
  for (int i = 0; i < 256; ++i) {
    inner = std::max({inner, step(127, i, 128, i), step(i, 127, i, 128)});
    seam = std::max({seam, step(255, i, 0, i), step(i, 255, i, 0)});
  }
  CHECK(seam <= std::max(inner, 4.0 / 255) * 1.5);
  CHECK(inner < 0.1);
  // White-noise alpha covers the whole range.
  float lo = 1, hi = 0;
  for (size_t i = 3; i < r->rgba.size(); i += 4) {
    lo = std::min(lo, r->rgba[i]);
    hi = std::max(hi, r->rgba[i]);
  }
  CHECK(lo == 0.0f);
  CHECK(hi == 1.0f);
}
