// View-class aliasing on real GL (docs/compiler.md, "View classes"): resources of different
// formats in one view class share an immutable storage, each through a texture view of its own
// format, and a frame rendered that way has exactly the pixels of one rendered with a texture
// per descriptor.
#include <glad/gl.h>

#include <cmath>
#include <memory>
#include <string>

#include "engine/effect/chain_annotate.h"
#include "engine/effect/chain_load.h"
#include "engine/gl/executor.h"
#include "engine/graph/plan.h"
#include "tests/expanded_lookup.h"
#include "tests/gl/gl_test_context.h"
#include "tests/gl/gl_test_frames.h"
#include "tests/gl/gl_test_image.h"

namespace {

using fx::graph::AliasStrategy;

// tests/effect/fixtures/effects/format_hops: r32f -> srgb8_alpha8 -> rg16f -> rgba8 -> output,
// each intermediate read only by the next pass.
fx::effect::ExpandedChain formatHops(fx::effect::PassMode mode) {
  const std::string root = FXGRAPH_SOURCE_DIR;
  auto expanded = fx::effect::loadAndExpandChain(
      fx::effect::ChainSource::text(R"({"effects": [{"effect": "format_hops"}]})", "chain.json"),
      {root + "/tests/effect/fixtures/effects", root + "/effects"});
  REQUIRE_MESSAGE(expanded.ok(), fx::errorText(expanded));
  return fx::effect::withMode(std::move(expanded.value()), mode);
}

fx::graph::Plan compiledWithAlias(const fx::effect::ExpandedChain& chain, AliasStrategy alias) {
  fx::graph::CompileOptions options{64, 48};
  options.alias = alias;
  return fx::test::compiledPlan(chain, options);
}

// Values from -1 to 2 that differ in every channel of every pixel, so each format's rounding
// and clamping shows.
fx::Image formatPattern(int w, int h) {
  return fx::test::generatedImage(w, h, [&](int x, int y, float* p) {
    p[0] = 1.5f * std::sin(0.37f * float(x) + 0.11f * float(y)) + 0.5f;
    p[1] = float(x) / float(w - 1) * 2.0f;
    p[2] = float(y) / float(h - 1) * 3.0f - 1.0f;
    p[3] = 1.0f;
  });
}

struct Rendered {
  fx::gl::Executor ex;
  fx::graph::Plan plan;
};

void renderFrames(Rendered& r, const fx::effect::ExpandedChain& chain, int frames) {
  fx::test::runOnImage(r.ex, r.plan, chain, formatPattern(r.plan.width, r.plan.height), frames);
}

// The resources that still hold their value after the frame: the last resident of each storage.
std::vector<std::string> lastResidents(const fx::graph::Plan& plan) {
  std::vector<std::string> names;
  for (const fx::graph::PhysicalTexture& t : plan.physical)
    names.push_back(plan.resources[size_t(t.resources.back())].name);
  return names;
}

}  // namespace

TEST_CASE("view-class aliasing renders the pixels of descriptor aliasing, in both modes") {
  fx::test::glContext();
  for (fx::effect::PassMode mode :
       {fx::effect::PassMode::compute, fx::effect::PassMode::fragment}) {
    CAPTURE(fx::graph::passModeName(mode));
    const fx::effect::ExpandedChain chain = formatHops(mode);
    Rendered byView, byDescriptor;
    byView.plan = compiledWithAlias(chain, AliasStrategy::viewClass);
    byDescriptor.plan = compiledWithAlias(chain, AliasStrategy::descriptor);

    // Four intermediates of four 32-bit formats: two storages with two views each, against four
    // textures.
    REQUIRE(byDescriptor.plan.physical.size() == 4);
    REQUIRE(byView.plan.physical.size() == 2);
    for (const fx::graph::PhysicalTexture& t : byView.plan.physical) CHECK(t.views.size() == 1);
    CHECK(byView.plan.physicalBytes * 2 == byDescriptor.plan.physicalBytes);

    // Two frames: the second runs on storages the first left full of other formats' bits.
    renderFrames(byView, chain, 2);
    renderFrames(byDescriptor, chain, 2);
    std::vector<std::string> compared = lastResidents(byView.plan);
    compared.push_back(fx::graph::kOutput);
    for (const std::string& name : compared) {
      CAPTURE(name);
      auto a = byView.ex.readImage(name);
      auto b = byDescriptor.ex.readImage(name);
      REQUIRE(a.ok());
      REQUIRE(b.ok());
      CHECK(a->rgba == b->rgba);
    }
    // The output is not a constant: the formats' rounding made it out of the chain.
    auto out = byView.ex.readImage(fx::graph::kOutput);
    REQUIRE(out.ok());
    CHECK(out->pixel(0, 0)[0] != out->pixel(40, 30)[0]);
    CHECK(out->pixel(0, 0)[2] != out->pixel(40, 30)[2]);
  }
}

TEST_CASE("views are made once per storage and format and deleted with their storage") {
  fx::test::glContext();
  const fx::effect::ExpandedChain chain = formatHops(fx::effect::PassMode::compute);
  auto r = std::make_unique<Rendered>();
  r->plan = compiledWithAlias(chain, AliasStrategy::viewClass);
  renderFrames(*r, chain, 1);
  // Two storages, the views of the two residents of other formats and `output` (not provided,
  // so taken from the pool) are pool textures; scene.color is the executor's own upload. Only
  // the storages and `output` allocate memory.
  const fx::gl::ExecutorStats first = r->ex.stats();
  CHECK(first.textures == 2 + 2 + 1 + 1);
  CHECK(first.textureAllocations == 2 + 1);

  // The residents of the second format of each storage see a view: a texture of their own.
  std::vector<uint32_t> views;
  for (const fx::graph::PhysicalTexture& t : r->plan.physical) {
    const uint32_t storage = r->ex.texture(r->plan.resources[size_t(t.resources[0])].name);
    const uint32_t view = r->ex.texture(r->plan.resources[size_t(t.resources[1])].name);
    CHECK(view != storage);
    GLint immutable = 0, format = 0;
    glGetTextureParameteriv(view, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    glGetTextureLevelParameteriv(view, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
    CHECK(immutable == GL_TRUE);
    CHECK(format != 0);
    GLint storageFormat = 0;
    glGetTextureLevelParameteriv(storage, 0, GL_TEXTURE_INTERNAL_FORMAT, &storageFormat);
    CHECK(format != storageFormat);
    views.push_back(view);
  }

  // An unchanged re-prepare makes no new view and allocates nothing.
  REQUIRE(r->ex.prepare(r->plan, chain).ok());
  r->ex.runFrame({});
  CHECK(r->ex.stats().textureAllocations == first.textureAllocations);
  CHECK(r->ex.stats().textures == first.textures);

  r.reset();
  for (uint32_t view : views) CHECK(glIsTexture(view) == GL_FALSE);
  CHECK(glGetError() == GL_NO_ERROR);
}
