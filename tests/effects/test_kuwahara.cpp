// kuwahara against tests/reference/kuwahara.h, on the GPU in compute and fragment modes: the
// classic, generalised and anisotropic filters, and the variance trap of bright flat regions.
#include "tests/reference/kuwahara.h"

#include "tests/effects/effect_harness.h"
#include "tests/effects/neighbourhood_test_util.h"
#include "tests/reference/blur_testing.h"

namespace {

using fx::effect::PassMode;
using fx::ref::ImageD;
using fx::ref::KuwaharaMethod;
using fx::ref::KuwaharaParams;

std::string kuwaharaChainJson(const KuwaharaParams& p) {
  return fx::test::oneEffectChain(
      "kuwahara", std::string("\"method\": \"") + fx::ref::kuwaharaMethodName(p.method) +
                      "\", \"radius\": " + std::to_string(p.radius) +
                      ", \"sectors\": " + std::to_string(p.sectors) +
                      ", \"sharpness\": " + std::to_string(p.sharpness) +
                      ", \"smoothing\": " + std::to_string(p.smoothing));
}

// fp32 chain in both modes: every pixel that is not fragile within the reference's own bound
// (tests/reference/kuwahara.h derives it), fragile ones few.
void checkKuwahara(const fx::Image& input, const KuwaharaParams& p, const std::string& what,
                   int fragileDivisor = 50) {
  auto chain = fx::test::chainFromText(kuwaharaChainJson(p), fx::test::fp32Options());
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  fx::test::renderEachMode(
      chain.value(), input, [&](PassMode mode, const fx::test::RenderResult& r) {
        const ImageD in = fx::ref::toDouble(r.input);
        const fx::ref::KuwaharaResult ref = fx::ref::kuwahara(in, p);
        const std::string w =
            what + " " + fx::ref::kuwaharaMethodName(p.method) + " " + fx::test::modeName(mode);
        auto tol = [&](int x, int y, int c, double) {
          const size_t id = size_t(y) * size_t(in.width) + size_t(x);
          if (ref.fragile[id]) return std::numeric_limits<double>::infinity();
          return c == 3 ? 0.0 : ref.tol[id];
        };
        CHECK_MESSAGE(fx::test::checkNearBy(r.output, ref.output, tol, w) == 0, w);
        // Images under 100 pixels have degenerate tensors by construction (clamp-to-edge makes the
        // derivative along a 1- or 2-pixel axis 0), so only larger ones bound the fragile count.
        if (in.width * in.height >= 100)
          CHECK_MESSAGE(ref.fragileCount <= in.width * in.height / fragileDivisor,
                        w << ": " << ref.fragileCount);
      });
}

// Noise of +-noise on a few flat patches (scale times colours in [0.1, 0.9]) with edges between
// them: what the filter is for.
fx::Image kuwaharaPatches(int w, int h, uint32_t seed, float noise, float scale = 1.0f) {
  fx::Image img = fx::test::noiseImage(w, h, seed, -noise, noise);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int patch = (x * 3 / w + (y + x / 3) * 2 / h) % 3;
      const float base[3][3] = {{0.8f, 0.2f, 0.1f}, {0.1f, 0.5f, 0.9f}, {0.4f, 0.4f, 0.4f}};
      float* px = img.pixel(x, y);
      for (int c = 0; c < 3; ++c) px[c] = scale * base[patch][c] + px[c];
      px[3] = 1.0f;
    }
  return img;
}

}  // namespace

TEST_CASE("kuwahara: all three methods match the reference in both modes (fp32)") {
  const fx::Image input = kuwaharaPatches(48, 40, 3, 0.15f);
  for (KuwaharaMethod m : fx::ref::kKuwaharaMethods) {
    KuwaharaParams p;
    p.method = m;
    p.radius = 3;
    checkKuwahara(input, p, "patches");
  }
}

TEST_CASE("kuwahara: sectors and radius are quality settings that all match the reference") {
  const fx::Image input = kuwaharaPatches(40, 32, 5, 0.1f);
  for (int sectors : {4, 5, 16})
    for (int radius : {1, 5}) {
      KuwaharaParams p;
      p.method = KuwaharaMethod::anisotropic;
      p.sectors = sectors;
      p.radius = radius;
      p.sharpness = sectors == 5 ? 3.0 : 8.0;
      checkKuwahara(input, p, "N " + std::to_string(sectors) + " r " + std::to_string(radius));
    }
  KuwaharaParams classic;
  classic.method = KuwaharaMethod::classic;
  classic.radius = 6;
  checkKuwahara(input, classic, "r 6");
}

TEST_CASE("kuwahara: bright flat regions (100 to 900 +- 0.01) keep their variance (shifted sums)") {
  // The trap of darktable issue 6444: in fp32, E[x^2] - E[x]^2 of values near 1000 is the
  // difference of two numbers near 1e6 whose spacing is 0.0625 (near 900: 0.0625; near 100:
  // 0.0005), while the true variance is ~3e-5. The variances would be noise, classic would pick a
  // random square and the sector weights would be random: errors of ~1e-3, against a bound here of
  // a few ulps of 1000 (6e-5 each). The shifted sums keep the deviations, ~0.01, and their squares
  // exact enough.
  const fx::Image input = kuwaharaPatches(40, 32, 7, 0.01f, 1000.0f);
  for (KuwaharaMethod m : fx::ref::kKuwaharaMethods) {
    KuwaharaParams p;
    p.method = m;
    p.radius = 3;
    // Anisotropic: v / (1 + v) near 100 to 900 flattens +-0.01 below fp32's spacing, so the
    // tensor of a flat patch is rounding noise and its orientation undefined in fp32 (the
    // reference marks those pixels fragile: ~5% here). Every other pixel is held to the bound.
    checkKuwahara(input, p, "bright +- 0.01", m == KuwaharaMethod::anisotropic ? 10 : 50);
  }
}

TEST_CASE("kuwahara: a flat image is unchanged; NaN, Inf, 1e6, negatives, alpha 0; small sizes") {
  fx::Image flat = fx::test::noiseImage(11, 9, 1);
  for (float& v : flat.rgba) v = 0.375f;  // every mean is 0.375 exactly, every variance 0
  for (KuwaharaMethod m : fx::ref::kKuwaharaMethods) {
    KuwaharaParams p;
    p.method = m;
    auto chain = fx::test::chainFromText(kuwaharaChainJson(p), fx::test::fp32Options());
    REQUIRE(chain.ok());
    fx::test::checkIdentity(chain.value(), flat);
  }
  // Non-finite pixels pass through and are left out of their neighbours' sums, so exactly they
  // stay non-finite; 1e6 and negatives are ordinary values (the tensor compresses them).
  const fx::Image hard = fx::test::withHardValues(kuwaharaPatches(48, 40, 9, 0.1f));
  for (KuwaharaMethod m : fx::ref::kKuwaharaMethods) {
    KuwaharaParams p;
    p.method = m;
    p.radius = 2;
    checkKuwahara(hard, p, "hard values");
  }
  for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {1, 11}, {23, 2}})
    for (KuwaharaMethod m : fx::ref::kKuwaharaMethods) {
      KuwaharaParams p;
      p.method = m;
      p.radius = 3;
      checkKuwahara(kuwaharaPatches(w, h, uint32_t(w + h), 0.2f), p,
                    std::to_string(w) + "x" + std::to_string(h));
    }
}
