// Resampling while decoding (loadImage's resampleTo): the same floats as decoding at the stored
// size and then resizeBilinear, for every format and bit depth, up and down, odd sizes included.
#include <doctest/doctest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "engine/core/image.h"
#include "engine/core/image_resize.h"
#include "tests/core/test_image_util.h"

using fx::ColorSpace;
using fx::Image;
using fx::ImageSize;
using fx::loadImage;

namespace {

std::vector<uint16_t> noise(size_t n, int depth, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint16_t> out(n);
  for (uint16_t& v : out) v = uint16_t(rng() % (1u << depth));
  return out;
}

Image noiseImage(int w, int h) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> d(0.0f, 4.0f);
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(size_t(w) * size_t(h) * 4);
  for (float& v : img.rgba) v = d(rng);
  return img;
}

void checkSameAsResize(const std::string& path, ColorSpace cs, ImageSize to) {
  CAPTURE(path);
  CAPTURE(to.width);
  CAPTURE(to.height);
  auto full = loadImage(path, cs);
  auto direct = loadImage(path, cs, to);
  REQUIRE_MESSAGE(full.ok(), fx::errorText(full));
  REQUIRE_MESSAGE(direct.ok(), fx::errorText(direct));
  const Image expected = fx::resizeBilinear(full.value(), to.width, to.height);
  REQUIRE(direct->width == to.width);
  REQUIRE(direct->height == to.height);
  REQUIRE(direct->rgba.size() == expected.rgba.size());
  size_t differ = 0;
  for (size_t i = 0; i < expected.rgba.size(); ++i) differ += direct->rgba[i] != expected.rgba[i];
  CHECK(differ == 0);
}

}  // namespace

TEST_CASE("images resampled at decode equal the stored size resampled after, bit for bit") {
  const int w = 37, h = 23;  // odd, and not a multiple of any target
  const std::string png8 = fx::test::scratchPath("resample8.png");
  const std::string png16 = fx::test::scratchPath("resample16.png");
  const std::string grey = fx::test::scratchPath("resample_grey.png");
  const std::string pfm = fx::test::scratchPath("resample.pfm");
  const std::string hdr = fx::test::scratchPath("resample.hdr");
  fx::test::writeBytes(png8, fx::test::makePng(w, h, 8, 6, noise(size_t(w) * h * 4, 8, 1)));
  fx::test::writeBytes(png16, fx::test::makePng(w, h, 16, 2, noise(size_t(w) * h * 3, 16, 2)));
  fx::test::writeBytes(grey, fx::test::makePng(w, h, 8, 0, noise(size_t(w) * h, 8, 3)));
  REQUIRE(fx::savePfm(pfm, noiseImage(w, h)).ok());
  REQUIRE(fx::saveHdr(hdr, noiseImage(w, h)).ok());
  const ImageSize sizes[] = {{16, 9}, {1, 1}, {w, 5}, {64, 64}, {w * 3, h * 2}};
  for (const std::string& path : {png8, png16, grey, pfm, hdr})
    for (ColorSpace cs : {ColorSpace::raw, ColorSpace::srgb_to_linear})
      for (ImageSize to : sizes) checkSameAsResize(path, cs, to);
}

TEST_CASE("an image asked for at its stored size, or with a side of 0, keeps its stored size") {
  const std::string png = fx::test::scratchPath("resample_keep.png");
  fx::test::writeBytes(png, fx::test::makePng(5, 3, 8, 2, noise(5 * 3 * 3, 8, 4)));
  auto full = loadImage(png, ColorSpace::raw);
  REQUIRE(full.ok());
  for (ImageSize to : {ImageSize{5, 3}, ImageSize{0, 0}, ImageSize{16, 0}, ImageSize{0, 9}}) {
    auto r = loadImage(png, ColorSpace::raw, to);
    REQUIRE(r.ok());
    CHECK(r->width == 5);
    CHECK(r->height == 3);
    CHECK(r->rgba == full->rgba);
  }
}
