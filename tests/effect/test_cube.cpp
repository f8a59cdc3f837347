// .cube 3D LUTs: parsing the bundled LUTs, the trilinear CPU reference, and every error with
// its exact file:line:col.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>

#include "engine/effect/cube_lut.h"
#include "tests/test_files.h"

using fx::effect::CubeLut;
using fx::effect::loadCube;
using fx::effect::parseCube;
using fx::effect::sampleCube;

using fx::test::kRepo;

namespace {

// A LUT of size n holding f at every lattice point, over [lo, hi]^3.
template <class F>
CubeLut makeLut(int n, F f, float lo = 0, float hi = 1) {
  CubeLut lut;
  lut.size = n;
  for (int c = 0; c < 3; ++c) {
    lut.domainMin[c] = lo;
    lut.domainMax[c] = hi;
  }
  for (int b = 0; b < n; ++b)
    for (int g = 0; g < n; ++g)
      for (int r = 0; r < n; ++r) {
        const auto v = f(lo + (hi - lo) * r / double(n - 1), lo + (hi - lo) * g / double(n - 1),
                         lo + (hi - lo) * b / double(n - 1));
        for (double x : v) lut.rgb.push_back(float(x));
      }
  return lut;
}

// What a GL 3D texture with GL_LINEAR and CLAMP_TO_EDGE returns at normalised coordinate u
// (per axis, texel centres at (i + 0.5) / N), in exact arithmetic.
std::array<double, 3> glSample(const CubeLut& lut, const double u[3]) {
  const int n = lut.size;
  int i0[3], i1[3];
  double f[3];
  for (int c = 0; c < 3; ++c) {
    const double x = u[c] * n - 0.5;
    const double fl = std::floor(x);
    f[c] = x - fl;
    i0[c] = std::clamp(int(fl), 0, n - 1);
    i1[c] = std::clamp(int(fl) + 1, 0, n - 1);
  }
  std::array<double, 3> out = {0, 0, 0};
  for (int k = 0; k < 8; ++k) {
    const int r = k & 1 ? i1[0] : i0[0], g = k & 2 ? i1[1] : i0[1], b = k & 4 ? i1[2] : i0[2];
    const double w =
        (k & 1 ? f[0] : 1 - f[0]) * (k & 2 ? f[1] : 1 - f[1]) * (k & 4 ? f[2] : 1 - f[2]);
    for (int c = 0; c < 3; ++c) out[size_t(c)] += w * lut.at(r, g, b)[c];
  }
  return out;
}

std::string errorOf(const std::string& text) {
  auto r = parseCube(text, "t.cube");
  REQUIRE_FALSE(r.ok());
  return r.error().str();
}

}  // namespace

TEST_CASE("cube: the bundled identity LUT parses exactly") {
  auto r = loadCube(kRepo + "/assets/luts/identity_17.cube");
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  const CubeLut& lut = r.value();
  CHECK(lut.title == "identity 17");
  CHECK(lut.size == 17);
  CHECK(lut.rgb.size() == size_t(17 * 17 * 17 * 3));
  for (int c = 0; c < 3; ++c) {
    CHECK(lut.domainMin[c] == 0.0f);
    CHECK(lut.domainMax[c] == 1.0f);
  }
  for (int b = 0; b < 17; ++b)
    for (int g = 0; g < 17; ++g)
      for (int rr = 0; rr < 17; ++rr) {
        REQUIRE(lut.at(rr, g, b)[0] == rr / 16.0f);  // red varies fastest in the file
        REQUIRE(lut.at(rr, g, b)[1] == g / 16.0f);
        REQUIRE(lut.at(rr, g, b)[2] == b / 16.0f);
      }
  // Trilinear interpolation of a linear function is that function (to rounding).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 1000; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng);
    const auto s = sampleCube(lut, x, y, z);
    REQUIRE(s[0] == doctest::Approx(x).epsilon(1e-12));
    REQUIRE(s[1] == doctest::Approx(y).epsilon(1e-12));
    REQUIRE(s[2] == doctest::Approx(z).epsilon(1e-12));
  }
}

TEST_CASE("cube: the bundled warm LUT is a plausible grade") {
  auto r = loadCube(kRepo + "/assets/luts/warm_33.cube");
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  const CubeLut& lut = r.value();
  CHECK(lut.title == "warm 33");
  REQUIRE(lut.size == 33);
  double prev = -1;
  for (int i = 0; i < 33; ++i) {
    const float* v = lut.at(i, i, i);
    for (int c = 0; c < 3; ++c) REQUIRE((v[c] >= 0.0f && v[c] <= 1.0f));
    CHECK(v[0] >= v[2]);  // warm: red at or above blue along the grey axis
    const double y = 0.2126 * v[0] + 0.7152 * v[1] + 0.0722 * v[2];
    CHECK(y > prev);  // grey luminance increases
    prev = y;
  }
  CHECK(std::abs(lut.at(16, 16, 16)[1] - 0.5) < 0.05);  // mid grey stays near mid grey
}

TEST_CASE("cube: sampleCube is exact at lattice points and trilinear between them") {
  auto r = loadCube(kRepo + "/assets/luts/warm_33.cube");
  REQUIRE(r.ok());
  const CubeLut& lut = r.value();
  for (int b = 0; b < 33; b += 4)
    for (int g = 0; g < 33; g += 3)
      for (int rr = 0; rr < 33; rr += 5) {
        const auto s = sampleCube(lut, rr / 32.0, g / 32.0, b / 32.0);  // k/32: exact coordinates
        for (int c = 0; c < 3; ++c) REQUIRE(s[size_t(c)] == double(lut.at(rr, g, b)[c]));
      }
  // The centre of a cell is the mean of its 8 corners.
  const auto mid = sampleCube(lut, 10.5 / 32, 20.5 / 32, 30.5 / 32);
  for (int c = 0; c < 3; ++c) {
    double sum = 0;
    for (int k = 0; k < 8; ++k) sum += lut.at(10 + (k & 1), 20 + (k >> 1 & 1), 30 + (k >> 2))[c];
    CHECK(mid[size_t(c)] == doctest::Approx(sum / 8).epsilon(1e-12));
  }
  // Multilinear functions are reproduced exactly by trilinear interpolation, on any domain.
  auto f = [](double x, double y, double z) {
    return std::array<double, 3>{x * y - z, y * z + 0.25, x * y * z};
  };
  const CubeLut ml = makeLut(5, f, -1.0f, 3.0f);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 3);
  for (int i = 0; i < 1000; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng);
    const auto s = sampleCube(ml, x, y, z), e = f(x, y, z);
    for (int c = 0; c < 3; ++c)
      REQUIRE(s[size_t(c)] == doctest::Approx(e[size_t(c)]).epsilon(1e-6));
  }
}

TEST_CASE("cube: sampleCube clamps to the domain, and NaN counts as the minimum") {
  const CubeLut lut = makeLut(
      3,
      [](double x, double y, double z) {
        return std::array<double, 3>{x * x, y + 10, z * 2};
      },
      0.5f, 2.5f);
  const auto lo = sampleCube(lut, -100, 0.5, NAN);
  const auto hi = sampleCube(lut, 2.5, 1e30, INFINITY);
  CHECK(lo[0] == 0.25);
  CHECK(lo[1] == 10.5);
  CHECK(lo[2] == 1.0);
  CHECK(hi[0] == 6.25);
  CHECK(hi[1] == 12.5);
  CHECK(hi[2] == 5.0);
}

TEST_CASE("cube: sampleCube matches GL_LINEAR + CLAMP_TO_EDGE at u = t*(N-1)/N + 0.5/N") {
  auto r = loadCube(kRepo + "/assets/luts/warm_33.cube");
  REQUIRE(r.ok());
  const CubeLut& lut = r.value();
  const int n = lut.size;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> v(-0.2, 1.2);  // outside the domain too
  for (int i = 0; i < 2000; ++i) {
    const double in[3] = {v(rng), v(rng), v(rng)};
    double u[3];
    for (int c = 0; c < 3; ++c) {
      const double t =
          std::clamp((in[c] - lut.domainMin[c]) / (lut.domainMax[c] - lut.domainMin[c]), 0.0, 1.0);
      u[c] = t * (n - 1) / n + 0.5 / n;
    }
    const auto s = sampleCube(lut, in[0], in[1], in[2]), g = glSample(lut, u);
    for (int c = 0; c < 3; ++c)
      REQUIRE(s[size_t(c)] == doctest::Approx(g[size_t(c)]).epsilon(1e-9));
  }
}

TEST_CASE("cube: syntax accepted") {
  const std::string text =
      "\xEF\xBB\xBF# made by hand\r\n"
      "TITLE unquoted title words\r\n"
      "\r\n"
      "LUT_3D_INPUT_RANGE -0.5 +1.5\r\n"
      "LUT_3D_SIZE 2   # two per side\r\n"
      "0 0 0\r\n"
      "  1.0e0\t0   0\r\n"
      "0 +1 0\r\n"
      "1 1 0\n"
      "0 0 .5E1\n"
      "1 0 1\n"
      "\n"
      "0 1 1\n"
      "-1 1 1";  // no final line end
  auto r = parseCube(text, "t.cube");
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  CHECK(r->title == "unquoted title words");
  CHECK(r->size == 2);
  CHECK(r->domainMin[1] == -0.5f);
  CHECK(r->domainMax[2] == 1.5f);
  CHECK(r->at(1, 0, 0)[0] == 1.0f);
  CHECK(r->at(0, 1, 0)[1] == 1.0f);
  CHECK(r->at(0, 0, 1)[2] == 5.0f);
  CHECK(r->at(1, 1, 1)[0] == -1.0f);

  auto q = parseCube("TITLE \"with # hash\"\nLUT_3D_SIZE 2\n" + std::string(8 * 6, ' ') + "\n" +
                         "0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n",
                     "q.cube");
  REQUIRE_MESSAGE(q.ok(), fx::errorText(q));
  CHECK(q->title == "with # hash");
}

TEST_CASE("cube: errors from the bad files, with exact file:line:col") {
  auto check = [](const std::string& name, const std::string& where, const std::string& msg) {
    const std::string path = kRepo + "/tests/effect/bad/" + name;
    auto r = loadCube(path);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().str() == path + where + ": error: " + msg);
  };
  check("wrong_count.cube", ":3:1", "expected 8 entries for LUT_3D_SIZE 2, found 7");
  check("too_many.cube", ":11:1", "expected 8 entries for LUT_3D_SIZE 2, found 9");
  check("bad_size.cube", ":3:18", "LUT_3D_SIZE must be an integer from 2 to 256, found '1'");
  check("garbage.cube", ":8:3", "expected a number, found 'abc'");
  check("lut_1d.cube", ":3:1",
        "1D LUTs (LUT_1D_SIZE) are not supported: only 3D LUTs (LUT_3D_SIZE)");
  check("domain_inverted.cube", ":4:3",
        "DOMAIN_MIN must be less than DOMAIN_MAX in every channel (green: 1 >= 0.5)");
  check("data_before_size.cube", ":2:1", "table data before LUT_3D_SIZE");
  check("non_finite.cube", ":7:5", "'inf' is not a finite number");
  check("duplicate_size.cube", ":3:1", "duplicate LUT_3D_SIZE (first on line 2)");
  check("unknown_keyword.cube", ":3:1", "unknown keyword 'LUT_4D_SIZE'");
  check("missing_size.cube", "", "missing LUT_3D_SIZE");
  check("no_such_file.cube", "", "cannot open LUT file: No such file or directory");
}

TEST_CASE("cube: more errors") {
  const std::string table8 = "0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n";
  CHECK(errorOf("LUT_3D_SIZE 17.5\n") ==
        "t.cube:1:13: error: LUT_3D_SIZE must be an integer from 2 to 256, found '17.5'");
  CHECK(errorOf("LUT_3D_SIZE 257\n") ==
        "t.cube:1:13: error: LUT_3D_SIZE must be an integer from 2 to 256, found '257'");
  CHECK(errorOf("LUT_3D_SIZE\n") ==
        "t.cube:1:1: error: LUT_3D_SIZE needs a value: an integer from 2 to 256");
  CHECK(errorOf("LUT_3D_SIZE 2 3\n") == "t.cube:1:15: error: unexpected '3' after LUT_3D_SIZE");
  CHECK(errorOf("TITLE \"open\n") == "t.cube:1:7: error: unterminated string");
  CHECK(errorOf("TITLE\n") == "t.cube:1:1: error: TITLE needs a quoted string");
  CHECK(errorOf("LUT_3D_SIZE 2\n0 0\n") ==
        "t.cube:2:1: error: expected 3 numbers on a table line, found 2");
  CHECK(errorOf("LUT_3D_SIZE 2\n0 0 0 0\n") ==
        "t.cube:2:7: error: expected 3 numbers on a table line, found 4");
  CHECK(errorOf("DOMAIN_MIN 0 0\n") == "t.cube:1:1: error: DOMAIN_MIN needs 3 numbers, found 2");
  CHECK(errorOf("DOMAIN_MAX 1 1 x\n") == "t.cube:1:16: error: expected a number, found 'x'");
  CHECK(errorOf("DOMAIN_MIN 0 0 0\nDOMAIN_MAX 1 1 1 1\n") ==
        "t.cube:2:18: error: DOMAIN_MAX needs 3 numbers, found 4");
  CHECK(errorOf("LUT_3D_SIZE 2\n" + table8 + "TITLE \"late\"\n") ==
        "t.cube:10:1: error: keyword 'TITLE' after the table data: keywords come first");
  CHECK(errorOf("LUT_3D_SIZE 2\n0 1e39 0\n") ==
        "t.cube:2:3: error: '1e39' is out of range for a 32-bit float");
  CHECK(errorOf("LUT_3D_SIZE 2\n0 0 -1e999\n") == "t.cube:2:5: error: '-1e999' is out of range");
  CHECK(errorOf("LUT_3D_SIZE 2\nnan 0 0\n") == "t.cube:2:1: error: 'nan' is not a finite number");
  CHECK(errorOf("LUT_3D_SIZE 2\nhello world\n") ==
        "t.cube:2:1: error: expected a keyword or 3 numbers, found 'hello'");
  CHECK(
      errorOf("DOMAIN_MIN 2 2 2\nLUT_3D_SIZE 2\n" + table8) ==
      "t.cube:1:1: error: DOMAIN_MIN must be less than DOMAIN_MAX in every channel (red: 2 >= 1)");
  CHECK(errorOf("LUT_3D_SIZE 2\nDOMAIN_MIN 0 0 0.5\nDOMAIN_MAX 1 1 0.5\n") ==
        "t.cube:3:1: error: DOMAIN_MIN must be less than DOMAIN_MAX in every channel "
        "(blue: 0.5 >= 0.5)");
  CHECK(errorOf("LUT_1D_INPUT_RANGE 0 1\n") ==
        "t.cube:1:1: error: 1D LUTs (LUT_1D_INPUT_RANGE) are not supported: only 3D LUTs "
        "(LUT_3D_SIZE)");
  CHECK(errorOf("") == "t.cube: error: missing LUT_3D_SIZE");
}
