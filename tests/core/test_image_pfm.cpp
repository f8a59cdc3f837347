// PFM: exact fp32 round trips, the bottom-to-top row order, both byte orders, grey, errors.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "engine/core/image.h"
#include "tests/core/test_image_util.h"

using fx::ColorSpace;
using fx::Image;
using fx::test::scratchPath;

namespace {

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

std::vector<unsigned char> header(const std::string& text) { return {text.begin(), text.end()}; }

void appendFloat(std::vector<unsigned char>& out, float f, bool little) {
  const uint32_t u = bits(f);
  for (int i = 0; i < 4; ++i) out.push_back(uint8_t(u >> (little ? 8 * i : 24 - 8 * i)));
}

}  // namespace

TEST_CASE("pfm: bit-exact round trip of arbitrary floats") {
  const float special[] = {0.0f,
                           -0.0f,
                           -1.5f,
                           1e-45f,  // the smallest denormal
                           -3.4e38f,
                           std::numeric_limits<float>::max(),
                           std::numeric_limits<float>::min(),
                           65504.0f,
                           65520.0f,  // past fp16
                           INFINITY,
                           -INFINITY,
                           std::numeric_limits<float>::quiet_NaN(),
                           0.1f,
                           3.14159265f,
                           -7e-39f};
  Image img;
  img.width = 5;
  img.height = 3;
  img.rgba.resize(5 * 3 * 4);
  uint32_t seed = 12345;
  for (size_t i = 0; i < img.rgba.size(); ++i) {
    seed = seed * 1664525u + 1013904223u;
    float f;
    std::memcpy(&f, &seed, 4);  // any bit pattern, NaN payloads included
    img.rgba[i] = i % 4 == 3 ? 1.0f : (i < 45 ? special[i % 15] : f);
  }
  const std::string path = scratchPath("exact.pfm");
  REQUIRE(fx::savePfm(path, img).ok());
  auto r = fx::loadImage(path, ColorSpace::srgb_to_linear);  // no effect: PFM is linear
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  REQUIRE(r->width == 5);
  REQUIRE(r->height == 3);
  for (size_t i = 0; i < img.rgba.size(); ++i) {
    CAPTURE(i);
    REQUIRE(bits(r->rgba[i]) == bits(i % 4 == 3 ? 1.0f : img.rgba[i]));
  }
}

TEST_CASE("pfm: the file is little-endian PF with the bottom row first") {
  Image img;
  img.width = 1;
  img.height = 2;
  img.rgba = {1, 2, 3, 1, 4, 5, 6, 1};  // top row (1,2,3), bottom row (4,5,6)
  const std::string path = scratchPath("layout.pfm");
  REQUIRE(fx::savePfm(path, img).ok());
  std::vector<unsigned char> expected = header("PF\n1 2\n-1.0\n");
  for (float f : {4.0f, 5.0f, 6.0f, 1.0f, 2.0f, 3.0f}) appendFloat(expected, f, true);
  CHECK(fx::test::readBytes(path) == expected);
}

TEST_CASE("pfm: big-endian colour and grey files read the right way up") {
  std::vector<unsigned char> be = header("PF\n2 1\n1.0\n");
  for (float f : {0.5f, -2.0f, 8.0f, 1e-3f, 7.0f, 9.0f}) appendFloat(be, f, false);
  auto a = fx::parsePfm(be, "be.pfm");
  REQUIRE_MESSAGE(a.ok(), fx::errorText(a));
  CHECK(a->rgba == std::vector<float>{0.5f, -2.0f, 8.0f, 1.0f, 1e-3f, 7.0f, 9.0f, 1.0f});

  // Grey, little-endian, scale magnitude ignored; header tokens split by any whitespace.
  std::vector<unsigned char> grey = header("Pf 1\t3\n-4.5\n");
  for (float f : {1.0f, 2.0f, 3.0f}) appendFloat(grey, f, true);  // bottom to top
  auto g = fx::parsePfm(grey, "grey.pfm");
  REQUIRE_MESSAGE(g.ok(), fx::errorText(g));
  CHECK(g->width == 1);
  CHECK(g->height == 3);
  CHECK(g->rgba == std::vector<float>{3, 3, 3, 1, 2, 2, 2, 1, 1, 1, 1, 1});
}

TEST_CASE("pfm: errors") {
  auto err = [](const std::string& text) {
    auto r = fx::parsePfm(header(text), "x.pfm");
    REQUIRE_FALSE(r.ok());
    return r.error().str();
  };
  CHECK(err("P6\n1 1\n255\n") ==
        "x.pfm: error: not a PFM file (expected 'PF' or 'Pf' at the start)");
  CHECK(err("") == "x.pfm: error: not a PFM file (expected 'PF' or 'Pf' at the start)");
  CHECK(err("PF\n12 abc\n-1\n") ==
        "x.pfm: error: corrupt PFM header: expected the width and height as integers");
  CHECK(err("PF\n-3 2\n-1\n") ==
        "x.pfm: error: corrupt PFM header: expected the width and height as integers");
  CHECK(err("PF\n20000 2\n-1\n") == "x.pfm: error: PFM image is 20000x2, outside 1..16384 a side");
  CHECK(err("PF\n0 2\n-1\n") == "x.pfm: error: PFM image is 0x2, outside 1..16384 a side");
  CHECK(err("PF\n1 1\n0.0\n") ==
        "x.pfm: error: corrupt PFM header: the scale must be a non-zero number, got '0.0'");
  CHECK(err("PF\n1 1\nnan\n") ==
        "x.pfm: error: corrupt PFM header: the scale must be a non-zero number, got 'nan'");
  CHECK(err("PF\n1 1\n") == "x.pfm: error: corrupt PFM header: missing the scale");
  CHECK(err("PF\n1 1\n-1") == "x.pfm: error: corrupt PFM header: no whitespace after the scale");
  CHECK(err("PF\n2 2\n-1\n0123456789") ==
        "x.pfm: error: truncated PFM data: expected 48 bytes of samples, found 10");
}
