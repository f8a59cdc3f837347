// Mip levels on real GL (docs/compiler.md, "Subresources"): bloom's two pyramids packed into two
// textures of levels (effect::packLevels), each level bound as a view of itself alone, render
// exactly the pixels of the nine separate textures, and every level holds what the shader
// computes from the levels it reads, checked against the double-precision CPU reference of
// tests/reference/bloom.h one step at a time.
#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/effect/chain_annotate.h"
#include "engine/effect/chain_levels.h"
#include "engine/effect/chain_load.h"
#include "engine/gl/executor.h"
#include "engine/graph/plan.h"
#include "tests/gl/gl_test_context.h"
#include "tests/gl/gl_test_image.h"
#include "tests/reference/bloom.h"

namespace {

// Bloom of 4 levels with the plain 2x2 mean downsample (quality box).
fx::effect::ExpandedChain bloom(fx::effect::PassMode mode) {
  const std::string root = FXGRAPH_SOURCE_DIR;
  auto expanded = fx::effect::loadAndExpandChain(
      fx::effect::ChainSource::text(
          R"({"effects": [{"effect": "bloom", "params": {"levels": 4, "quality": "box",
              "threshold": 0.5, "intensity": 1.0}}]})",
          "chain.json"),
      {root + "/effects"});
  REQUIRE_MESSAGE(expanded.ok(), fx::errorText(expanded));
  return fx::effect::withMode(std::move(expanded.value()), mode);
}

fx::graph::Plan compiled(const fx::effect::ExpandedChain& chain, int w, int h) {
  auto plan = fx::graph::compile(chain.graph, fx::graph::CompileOptions{w, h});
  REQUIRE_MESSAGE(plan.ok(), fx::errorText(plan));
  return std::move(plan.value());
}

// The down pyramid (bright, then each half-size step) and the up pyramid (its largest level
// last) as two textures of levels.
fx::effect::ExpandedChain packed(fx::effect::ExpandedChain chain, int w, int h) {
  REQUIRE(fx::effect::packLevels(
              chain, compiled(chain, w, h),
              {"bloom/bright", "bloom/down[0]", "bloom/down[1]", "bloom/down[2]", "bloom/down[3]"},
              "bloom/pyramid")
              .ok());
  REQUIRE(fx::effect::packLevels(chain, compiled(chain, w, h),
                                 {"bloom/up[3]", "bloom/up[2]", "bloom/up[1]", "bloom/up[0]"},
                                 "bloom/up")
              .ok());
  return chain;
}

// Bright, varied values so the threshold passes part of the picture.
fx::Image pattern(int w, int h) {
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
    down.push_back(level(ex, "bloom/pyramid.mip[" + std::to_string(k) + "]"));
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
    const fx::ref::ImageD up = level(ex, "bloom/up.mip[" + std::to_string(j) + "]");
    const fx::ref::ImageD coarse =
        j == kLevels - 1 ? down[kLevels] : level(ex, "bloom/up.mip[" + std::to_string(j + 1) + "]");
    CHECK(fx::ref::maxAbs(up) > 0.05);
    CHECK(stepsOff(up, fx::ref::store(fx::ref::bloomUp(coarse, down[size_t(j)], j > 0), true)) <=
          1.0);
  }
}

void render(fx::gl::Executor& ex, const fx::graph::Plan& plan,
            const fx::effect::ExpandedChain& chain) {
  ex.setImportImage(fx::graph::kSceneColor, pattern(plan.width, plan.height),
                    fx::graph::Format::rgba16f);
  REQUIRE(ex.prepare(plan, chain).ok());
  ex.runFrame({});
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
      const fx::effect::ExpandedChain separate = bloom(mode);
      const fx::effect::ExpandedChain levels = packed(separate, w, h);
      const fx::graph::Plan a = compiled(separate, w, h), b = compiled(levels, w, h);
      CHECK(a.physical.size() == 9);  // bright, 4 down, 4 up
      REQUIRE(b.physical.size() == 2);
      CHECK(b.physical[0].levels == 5);
      CHECK(b.physical[1].levels == 4);
      CHECK(b.physicalBytes == a.unaliasedBytes);  // the same texels, each level counted once

      fx::gl::Executor exA, exB;
      render(exA, a, separate);
      render(exB, b, levels);
      auto outA = exA.readImage(fx::graph::kOutput), outB = exB.readImage(fx::graph::kOutput);
      REQUIRE(outA.ok());
      REQUIRE(outB.ok());
      CHECK(outA->rgba == outB->rgba);
      // Each level is the one the separate texture held.
      const char* pairs[][2] = {{"bloom/bright", "bloom/pyramid.mip[0]"},
                                {"bloom/down[2]", "bloom/pyramid.mip[3]"},
                                {"bloom/up[1]", "bloom/up.mip[2]"}};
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
  const fx::effect::ExpandedChain levels = packed(bloom(fx::effect::PassMode::compute), 64, 48);
  const fx::graph::Plan plan = compiled(levels, 64, 48);
  fx::gl::Executor ex;
  render(ex, plan, levels);
  for (int k = 0; k < 5; ++k) {
    CAPTURE(k);
    const uint32_t view = ex.texture("bloom/pyramid.mip[" + std::to_string(k) + "]");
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
