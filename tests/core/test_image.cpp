// PNG and Radiance HDR: round trips, channel expansion, sRGB decoding, orientation, errors.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "engine/core/image.h"
#include "engine/core/srgb.h"
#include "tests/core/test_image_util.h"

using fx::ColorSpace;
using fx::Image;
using fx::loadImage;
using fx::test::makePng;
using fx::test::scratchPath;
using fx::test::writeBytes;

namespace {

Image makeImage(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(size_t(w) * size_t(h) * 4, 0.0f);
  return img;
}

}  // namespace

TEST_CASE("png: RGBA8 round trip is exact, values / 255") {
  const int w = 7, h = 5;
  std::vector<uint8_t> px(size_t(w) * h * 4);
  for (size_t i = 0; i < px.size(); ++i) px[i] = uint8_t((i * 37 + 11) % 256);
  const std::string path = scratchPath("rgba8.png");
  REQUIRE(fx::savePng(path, w, h, px.data(), false).ok());
  auto r = loadImage(path, ColorSpace::raw);
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  CHECK(r->width == w);
  CHECK(r->height == h);
  for (size_t i = 0; i < px.size(); ++i) REQUIRE(r->rgba[i] == float(px[i] / 255.0));
}

TEST_CASE("png: rows are top first, and flipY writes a bottom-first buffer upright") {
  // A 2x3 buffer whose rows have red 10, 20, 30 in memory order.
  std::vector<uint8_t> px(2 * 3 * 4, 255);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 2; ++x) px[size_t(y * 2 + x) * 4] = uint8_t(10 * (y + 1));
  const std::string plain = scratchPath("rows.png"), flipped = scratchPath("rows_flipped.png");
  REQUIRE(fx::savePng(plain, 2, 3, px.data(), false).ok());
  REQUIRE(fx::savePng(flipped, 2, 3, px.data(), true).ok());
  auto a = loadImage(plain, ColorSpace::raw), b = loadImage(flipped, ColorSpace::raw);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  for (int y = 0; y < 3; ++y) {
    CHECK(a->pixel(1, y)[0] == float(10 * (y + 1) / 255.0));
    CHECK(b->pixel(1, y)[0] == float(10 * (3 - y) / 255.0));
  }
}

TEST_CASE("png: grey, grey+alpha, RGB and RGBA at 8 and 16 bits become RGBA") {
  const std::vector<uint16_t> grey16 = {0, 1, 32768, 65535};  // 2x2
  auto checkFile = [](const std::string& name, const std::vector<unsigned char>& bytes,
                      const std::vector<float>& expected) {
    const std::string path = scratchPath(name);
    writeBytes(path, bytes);
    auto r = loadImage(path, ColorSpace::raw);
    REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
    REQUIRE(r->rgba.size() == expected.size());
    for (size_t i = 0; i < expected.size(); ++i) CHECK(r->rgba[i] == expected[i]);
  };
  auto f16 = [](int v) { return float(v / 65535.0); };
  auto f8 = [](int v) { return float(v / 255.0); };
  checkFile(
      "grey16.png", makePng(2, 2, 16, 0, grey16),
      {0, 0, 0, 1, f16(1), f16(1), f16(1), 1, f16(32768), f16(32768), f16(32768), 1, 1, 1, 1, 1});
  checkFile("greyalpha8.png", makePng(1, 2, 8, 4, {200, 100, 7, 255}),
            {f8(200), f8(200), f8(200), f8(100), f8(7), f8(7), f8(7), 1});
  checkFile("rgb16.png", makePng(1, 1, 16, 2, {1000, 40000, 65535}), {f16(1000), f16(40000), 1, 1});
  checkFile("rgb8.png", makePng(2, 1, 8, 2, {1, 2, 3, 250, 251, 252}),
            {f8(1), f8(2), f8(3), 1, f8(250), f8(251), f8(252), 1});
  checkFile("rgba16.png", makePng(1, 1, 16, 6, {1, 2, 3, 4}), {f16(1), f16(2), f16(3), f16(4)});
}

TEST_CASE("png: srgb_to_linear applies the exact EOTF to colour, not to alpha") {
  const std::string p16 = scratchPath("srgb16.png"), p8 = scratchPath("srgb8.png");
  writeBytes(p16, makePng(1, 1, 16, 6, {12345, 2000, 65535, 30000}));
  writeBytes(p8, makePng(1, 1, 8, 6, {128, 10, 255, 128}));
  auto a = loadImage(p16, ColorSpace::srgb_to_linear);
  auto b = loadImage(p8, ColorSpace::srgb_to_linear);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(a->rgba[0] == float(fx::srgbToLinear(12345 / 65535.0)));
  CHECK(a->rgba[1] == float(fx::srgbToLinear(2000 / 65535.0)));
  CHECK(a->rgba[2] == 1.0f);
  CHECK(a->rgba[3] == float(30000 / 65535.0));
  CHECK(b->rgba[0] == float(fx::srgbToLinear(128 / 255.0)));
  CHECK(b->rgba[1] == float(10 / 255.0 / 12.92));
  CHECK(b->rgba[3] == float(128 / 255.0));
}

TEST_CASE("png: saving floats clamps, rounds to nearest and optionally sRGB-encodes") {
  Image img = makeImage(4, 1);
  const float in[16] = {
      0.5f,   -1.0f, 2.0f,  NAN,  0.0019f, 0.002f, 0.18f, 0.25f, 1.0f / 255 * 10.5f,
      0.999f, 1e30f, -0.0f, 0.7f, 0.3f,    0.1f,   1.0f};
  img.rgba.assign(in, in + 16);
  const std::string raw = scratchPath("floats.png"), srgb = scratchPath("floats_srgb.png");
  REQUIRE(fx::savePng(raw, img, false).ok());
  REQUIRE(fx::savePng(srgb, img, true).ok());
  auto r = loadImage(raw, ColorSpace::raw), s = loadImage(srgb, ColorSpace::raw);
  REQUIRE(r.ok());
  REQUIRE(s.ok());
  for (int i = 0; i < 16; ++i) {
    const double v = std::isnan(in[i]) ? 0.0 : std::fmin(std::fmax(double(in[i]), 0.0), 1.0);
    const double e = i % 4 == 3 ? v : fx::linearToSrgb(v);
    CAPTURE(i);
    CHECK(r->rgba[size_t(i)] == float(std::floor(v * 255 + 0.5) / 255.0));
    CHECK(s->rgba[size_t(i)] == float(std::floor(e * 255 + 0.5) / 255.0));
  }
  CHECK(r->rgba[0] == float(128 / 255.0));  // 127.5 rounds up
  CHECK(r->rgba[8] == float(11 / 255.0));   // 10.5 rounds up
}

TEST_CASE("hdr: round trip within RGBE precision: |out - in| < max(r,g,b) / 128") {
  const int w = 37, h = 11;  // odd width: RLE and flat scanlines both exercised by stb
  Image img = makeImage(w, h);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> mant(0.0f, 1.0f);
  std::uniform_int_distribution<int> expo(-20, 20);
  for (size_t i = 0; i < img.rgba.size(); ++i)
    img.rgba[i] = i % 4 == 3 ? 0.25f : std::ldexp(mant(rng), expo(rng));
  const std::string path = scratchPath("round.hdr");
  REQUIRE(fx::saveHdr(path, img).ok());
  auto r = loadImage(path, ColorSpace::srgb_to_linear);  // no effect on HDR: linear already
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  REQUIRE(r->width == w);
  REQUIRE(r->height == h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float* a = img.pixel(x, y);
      const float* b = r->pixel(x, y);
      const float m = std::fmax(a[0], std::fmax(a[1], a[2]));
      for (int c = 0; c < 3; ++c) REQUIRE(std::fabs(b[c] - a[c]) <= m / 128);
      REQUIRE(b[3] == 1.0f);  // alpha is not stored
    }
}

TEST_CASE("hdr: orientation, negatives and NaN become 0, huge values stay finite") {
  Image img = makeImage(1, 3);
  const float in[12] = {1, 2, 4, 1, -3, NAN, 0.5f, 1, INFINITY, 3e38f, 1, 1};
  img.rgba.assign(in, in + 12);
  const std::string path = scratchPath("edge.hdr");
  REQUIRE(fx::saveHdr(path, img).ok());
  auto r = loadImage(path, ColorSpace::raw);
  REQUIRE(r.ok());
  CHECK(r->pixel(0, 0)[0] == 1.0f);  // powers of two are exact in RGBE
  CHECK(r->pixel(0, 0)[2] == 4.0f);
  CHECK(r->pixel(0, 1)[0] == 0.0f);
  CHECK(r->pixel(0, 1)[1] == 0.0f);
  CHECK(r->pixel(0, 1)[2] == 0.5f);
  CHECK(std::isfinite(r->pixel(0, 2)[0]));
  CHECK(r->pixel(0, 2)[0] == doctest::Approx(1e38).epsilon(1.0 / 128));
}

TEST_CASE("image errors name the file") {
  SUBCASE("missing file") {
    const std::string path = scratchPath("does_not_exist.png");
    auto r = loadImage(path, ColorSpace::raw);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().str() == path + ": error: cannot open image file: No such file or directory");
  }
  SUBCASE("unsupported extension") {
    auto r = loadImage("photo.JPG", ColorSpace::raw);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().str() ==
          "photo.JPG: error: unsupported image format '.jpg' (expected .png, .hdr or .pfm)");
    auto n = loadImage("dir.v2/noext", ColorSpace::raw);
    REQUIRE_FALSE(n.ok());
    CHECK(n.error().str() ==
          "dir.v2/noext: error: image file has no extension (expected .png, .hdr or .pfm)");
  }
  SUBCASE("a PNG that is not one") {
    const std::string path = scratchPath("text.png");
    fx::test::writeText(path, "hello, I am text");
    auto r = loadImage(path, ColorSpace::raw);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().str() == path + ": error: not a PNG file (bad signature)");
  }
  SUBCASE("corrupt PNG data") {
    auto bytes = makePng(4, 4, 8, 6, std::vector<uint16_t>(64, 9));
    bytes.resize(bytes.size() - 30);  // cut into IDAT
    const std::string path = scratchPath("cut.png");
    writeBytes(path, bytes);
    auto r = loadImage(path, ColorSpace::raw);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().str().rfind(path + ": error: corrupt PNG file: ", 0) == 0);
  }
  SUBCASE("absurd PNG size, refused from the header") {
    auto bytes = makePng(1, 1, 8, 0, {0});
    bytes[16] = 0;  // IHDR width = 0x00004E84 = 20100 (the CRC is not checked by stb)
    bytes[17] = 0;
    bytes[18] = 0x4E;
    bytes[19] = 0x84;
    const std::string path = scratchPath("huge.png");
    writeBytes(path, bytes);
    auto r = loadImage(path, ColorSpace::raw);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().str() == path + ": error: PNG image is 20100x1, outside 1..16384 a side");
  }
  SUBCASE("corrupt HDR") {
    const std::string bad = scratchPath("bad.hdr"), cut = scratchPath("cut.hdr");
    fx::test::writeText(bad, "P6\n1 1\n255\nxyz");
    auto r = loadImage(bad, ColorSpace::raw);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().str() ==
          bad + ": error: not a Radiance HDR file (expected a #?RADIANCE header)");
    auto hdrErr = [](const std::string& name, const std::string& text) {
      const std::string p = scratchPath(name);
      fx::test::writeText(p, text);
      auto e = loadImage(p, ColorSpace::raw);
      REQUIRE_FALSE(e.ok());
      return e.error().message;
    };
    const std::string head = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n";
    CHECK(hdrErr("flat.hdr", head + "-Y 4 +X 4\n\x80\x80") == "truncated HDR data");
    CHECK(hdrErr("noformat.hdr", "#?RADIANCE\n\n-Y 1 +X 1\nabcd") ==
          "unsupported HDR format (expected FORMAT=32-bit_rle_rgbe)");
    CHECK(hdrErr("nohead.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n") == "truncated HDR header");
    CHECK(hdrErr("layout.hdr", head + "+Y 1 +X 1\nabcd") ==
          "unsupported HDR resolution line '+Y 1 +X 1' (expected '-Y height +X width')");
    CHECK(hdrErr("huge.hdr", head + "-Y 1 +X 16385\n") ==
          "HDR image is 16385x1, outside 1..16384 a side");
    // RLE scanlines (width 8..32767): a bad length and a zero run count are refused.
    CHECK(hdrErr("len.hdr", head + "-Y 1 +X 16\n" + std::string{2, 2, 0, 15}) ==
          "corrupt HDR data: a scanline's length is not the image width");
    CHECK(hdrErr("zero.hdr", head + "-Y 1 +X 16\n" + std::string{2, 2, 0, 16, 0}) ==
          "corrupt HDR data: bad run length");
    CHECK(hdrErr("long.hdr", head + "-Y 1 +X 16\n" + std::string{2, 2, 0, 16, char(145), 1}) ==
          "corrupt HDR data: bad run length");
  }
  SUBCASE("a truncated RLE HDR is an error, not a hang in stb") {
    Image img = makeImage(64, 8);
    for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = float(i % 13) * 0.37f;
    const std::string full = scratchPath("full.hdr"), cut = scratchPath("cut_rle.hdr");
    REQUIRE(fx::saveHdr(full, img).ok());
    auto bytes = fx::test::readBytes(full);
    REQUIRE(loadImage(full, ColorSpace::raw).ok());
    const std::string res = "-Y 8 +X 64\n";
    const size_t data =
        size_t(std::search(bytes.begin(), bytes.end(), res.begin(), res.end()) - bytes.begin()) +
        res.size();
    REQUIRE(data < bytes.size());
    for (size_t keep : {bytes.size() - 1, bytes.size() / 2, data + 10, data}) {
      writeBytes(cut, std::vector<unsigned char>(bytes.begin(), bytes.begin() + long(keep)));
      auto r = loadImage(cut, ColorSpace::raw);
      REQUIRE_FALSE(r.ok());
      CHECK(r.error().str() == cut + ": error: truncated HDR data");
    }
  }
  SUBCASE("writers") {
    Image empty;
    CHECK(fx::savePng(scratchPath("e.png"), empty, false).error().message ==
          "cannot write a 0x0 image (each side must be 1..16384)");
    Image wrong = makeImage(2, 2);
    wrong.rgba.pop_back();
    CHECK(fx::saveHdr(scratchPath("w.hdr"), wrong).error().message ==
          "image has 15 floats, expected width * height * 4");
    const std::string nodir = scratchPath("no/such/dir/x.png");
    auto s = fx::savePng(nodir, makeImage(1, 1), false);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().str() == nodir + ": error: cannot create file: No such file or directory");
  }
}
