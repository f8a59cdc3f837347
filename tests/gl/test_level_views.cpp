// Mip levels on real GL (docs/compiler.md, "Subresources"): bloom's two pyramids as the two
// textures of levels its effect declares (effect::packLevels), each level bound as a view of
// itself alone, render exactly the pixels of the nine separate textures of --no-levels, and every
// level holds what the shader computes from the levels it reads, checked against the
// double-precision CPU reference of tests/reference/bloom.h one step at a time.
#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_load.h"
#include "engine/gl/executor.h"
#include "engine/graph/plan.h"
#include "tests/expanded_lookup.h"
#include "tests/gl/gl_test_context.h"
#include "tests/gl/gl_test_frames.h"
#include "tests/gl/gl_test_image.h"
#include "tests/reference/bloom.h"

namespace {

// Bloom of 4 levels with the plain 2x2 mean downsample (quality box), its pyramids as the
// textures of levels its effect declares ("level") or, with `levels` off, as a texture each.
fx::effect::ExpandedChain bloom(fx::effect::PassMode mode, bool levels, int count = 4) {
  const std::string root = FXGRAPH_SOURCE_DIR;
  fx::effect::ExpandOptions options;
  options.mode = mode;
  options.levels = levels;
  auto expanded = fx::effect::loadAndExpandChain(
      fx::effect::ChainSource::text(
          R"({"effects": [{"effect": "bloom", "params": {"levels": )" + std::to_string(count) +
              R"(, "quality": "box", "threshold": 0.5, "intensity": 1.0}}]})",
          "chain.json"),
      {root + "/effects"}, options);
  REQUIRE_MESSAGE(expanded.ok(), fx::errorText(expanded));
  return std::move(expanded.value());
}

// Bright, varied values so the threshold passes part of the picture.
fx::Image brightPattern(int w, int h) {
  return fx::test::generatedImage(w, h, [&](int x, int y, float* p) {
    p[0] = 1.5f * std::sin(0.37f * float(x) + 0.11f * float(y)) + 1.0f;
    p[1] = float(x) / float(w - 1) * 2.0f;
    p[2] = float((x / 5 + y / 3) % 4);
    p[3] = 1.0f;
  });
}

// A level read back, in GL row order (bottom row first): the pyramid is anchored at GL texel
// (0, 0), so with an odd height the 2x2 blocks of image order would pair the wrong rows.
fx::ref::ImageD level(const fx::gl::Executor& ex, const std::string& name) {
  auto img = ex.readImage(name);
  REQUIRE_MESSAGE(img.ok(), name);
  return fx::ref::flipY(fx::ref::toDouble(img.value()));
}

// The largest difference between `got` and `want`, in fp16 steps at `want`'s magnitude.
double stepsOff(const fx::ref::ImageD& got, const fx::ref::ImageD& want) {
  REQUIRE(got.width == want.width);
  REQUIRE(got.height == want.height);
  double worst = 0.0;
  for (size_t k = 0; k < got.rgba.size(); ++k) {
    int e = 0;
    std::frexp(std::max(std::abs(want.rgba[k]), 1e-30), &e);
    const double step = std::ldexp(1.0, std::max(e - 11, -24));
    worst = std::max(worst, std::abs(got.rgba[k] - want.rgba[k]) / step);
  }
  return worst;
}

// Each level of the packed chain (4 levels, quality box) against the reference of its own pass,
// fed with the levels the GPU stored: down level k is the 2x2 mean of level k-1, up level j the
// tent of up level j+1 (the coarsest down level for the coarsest) plus down level j (nothing at
// level 0). Every store rounds toward zero to rgba16f (docs/gl-notes.md). The mean of four fp16
// values is exact in fp32, so the down levels must match exactly; the tent's 16 fp32 products
// may land on the other side of a step, so the up levels may be one step off (llvmpipe: none).
void checkLevels(const fx::gl::Executor& ex, int w, int h) {
  constexpr int kLevels = 4;
  std::vector<fx::ref::ImageD> down;
  for (int k = 0; k <= kLevels; ++k)
    down.push_back(level(ex, "bloom/down_levels.mip[" + std::to_string(k) + "]"));
  for (int k = 1; k <= kLevels; ++k) {
    CAPTURE(k);
    CHECK(down[size_t(k)].width == std::max(1, w >> k));
    CHECK(down[size_t(k)].height == std::max(1, h >> k));
    CHECK(fx::ref::maxAbs(down[size_t(k)]) > 0.05);  // the levels are not empty
    CHECK(stepsOff(down[size_t(k)],
                   fx::ref::store(fx::ref::bloomBoxDown(down[size_t(k - 1)]), true)) == 0.0);
  }
  for (int j = kLevels - 1; j >= 0; --j) {
    CAPTURE(j);
    const fx::ref::ImageD up = level(ex, "bloom/up_levels.mip[" + std::to_string(j) + "]");
    const fx::ref::ImageD coarse =
        j == kLevels - 1 ? down[kLevels]
                         : level(ex, "bloom/up_levels.mip[" + std::to_string(j + 1) + "]");
    CHECK(fx::ref::maxAbs(up) > 0.05);
    CHECK(stepsOff(up, fx::ref::store(fx::ref::bloomUp(coarse, down[size_t(j)], j > 0), true)) <=
          1.0);
  }
}

void renderOnPattern(fx::gl::Executor& ex, const fx::graph::Plan& plan,
                     const fx::effect::ExpandedChain& chain) {
  fx::test::runOnImage(ex, plan, chain, brightPattern(plan.width, plan.height));
}

// Renders the chain of separate textures on `exA` and the one of levels on `exB`: both write the
// same output.
void renderBoth(fx::gl::Executor& exA, const fx::graph::Plan& a,
                const fx::effect::ExpandedChain& separate, fx::gl::Executor& exB,
                const fx::graph::Plan& b, const fx::effect::ExpandedChain& levels) {
  renderOnPattern(exA, a, separate);
  renderOnPattern(exB, b, levels);
  auto outA = exA.readImage(fx::graph::kOutput), outB = exB.readImage(fx::graph::kOutput);
  REQUIRE(outA.ok());
  REQUIRE(outB.ok());
  CHECK(outA->rgba == outB->rgba);
}

}  // namespace

TEST_CASE("levels: bloom's pyramids as textures of levels render the pixels of separate ones") {
  fx::test::glContext();
  for (fx::effect::PassMode mode :
       {fx::effect::PassMode::compute, fx::effect::PassMode::fragment}) {
    for (const std::pair<int, int>& size : {std::pair{64, 48}, std::pair{70, 42}}) {
      const int w = size.first, h = size.second;
      CAPTURE(fx::graph::passModeName(mode));
      CAPTURE(w);
      const fx::effect::ExpandedChain separate = bloom(mode, false);
      const fx::effect::ExpandedChain levels = bloom(mode, true);
      const fx::graph::Plan a = fx::test::compiledPlan(separate, {w, h}),
                            b = fx::test::compiledPlan(levels, {w, h});
      CHECK(a.physical.size() == 9);  // bright, 4 down, 4 up
      REQUIRE(b.physical.size() == 2);
      CHECK(b.physical[0].levels == 5);
      CHECK(b.physical[1].levels == 4);
      CHECK(b.physicalBytes == a.unaliasedBytes);  // the same texels, each level counted once

      fx::gl::Executor exA, exB;
      renderBoth(exA, a, separate, exB, b, levels);
      // Each level is the one the separate texture held.
      const char* pairs[][2] = {{"bloom/bright", "bloom/down_levels.mip[0]"},
                                {"bloom/down[2]", "bloom/down_levels.mip[3]"},
                                {"bloom/up[1]", "bloom/up_levels.mip[2]"}};
      for (const auto& pair : pairs) {
        const char* name = pair[0];
        const char* level = pair[1];
        CAPTURE(level);
        auto x = exA.readImage(name), y = exB.readImage(level);
        REQUIRE(x.ok());
        REQUIRE(y.ok());
        CHECK(y->width == x->width);
        CHECK(y->rgba == x->rgba);
      }

      checkLevels(exB, w, h);
    }
  }
}

TEST_CASE("levels: each level is a one-level view of the storage, made once") {
  fx::test::glContext();
  const fx::effect::ExpandedChain levels = bloom(fx::effect::PassMode::compute, true);
  const fx::graph::Plan plan = fx::test::compiledPlan(levels, {64, 48});
  fx::gl::Executor ex;
  renderOnPattern(ex, plan, levels);
  for (int k = 0; k < 5; ++k) {
    CAPTURE(k);
    const uint32_t view = ex.texture("bloom/down_levels.mip[" + std::to_string(k) + "]");
    GLint minLevel = -1, numLevels = -1, width = 0;
    glGetTextureParameteriv(view, GL_TEXTURE_VIEW_MIN_LEVEL, &minLevel);
    glGetTextureParameteriv(view, GL_TEXTURE_VIEW_NUM_LEVELS, &numLevels);
    glGetTextureLevelParameteriv(view, 0, GL_TEXTURE_WIDTH, &width);
    CHECK(minLevel == k);
    CHECK(numLevels == 1);
    CHECK(width == std::max(1, 64 >> k));
  }
  // The whole pyramid is one storage of 5 levels; preparing again makes no new views.
  const size_t textures = ex.stats().textures;
  REQUIRE(ex.prepare(plan, levels).ok());
  CHECK(ex.stats().textures == textures);
  CHECK(ex.stats().textureAllocations == 2 + 1);  // the two pyramids and `output`
}

TEST_CASE("levels: past a small viewport's mip chain, the levels are textures of their own") {
  // 8 levels at 20x12: the chain of 20x12 has 5 levels (20, 10, 5, 2, 1), so each texture keeps
  // 5 and its last 4 (down) or 3 (up) levels are 1x1 textures, as the separate ones were.
  fx::test::glContext();
  const fx::effect::ExpandedChain separate = bloom(fx::effect::PassMode::compute, false, 8);
  const fx::effect::ExpandedChain levels = bloom(fx::effect::PassMode::compute, true, 8);
  const fx::graph::Plan a = fx::test::compiledPlan(separate, {20, 12}),
                        b = fx::test::compiledPlan(levels, {20, 12});
  const int tex = b.findResource("bloom/down_levels");
  REQUIRE(tex >= 0);
  CHECK(b.resources[size_t(tex)].levels == 5);
  CHECK(b.resources[size_t(b.findResource("bloom/down_levels.mip[6]"))].parent < 0);
  fx::gl::Executor exA, exB;
  renderBoth(exA, a, separate, exB, b, levels);
  auto x = exA.readImage("bloom/down[6]"), y = exB.readImage("bloom/down_levels.mip[7]");
  REQUIRE(x.ok());
  REQUIRE(y.ok());
  CHECK(y->width == 1);
  CHECK(y->rgba == x->rgba);
}
