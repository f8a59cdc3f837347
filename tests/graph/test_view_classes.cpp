// View-class aliasing (docs/compiler.md, "View classes"): formats of one GL view class and one
// size share a storage when their lifetimes are disjoint; depth and stencil formats, sizes, mip
// chains and history stay apart; the plan's writers show storage against views.
#include <doctest/doctest.h>

#include "engine/graph/plan_dot.h"
#include "engine/graph/plan_json.h"
#include "engine/graph/plan_text.h"
#include "engine/graph/plan_why.h"
#include "tests/graph/graph_builder.h"

using namespace fx::graph;
using fx::graph::test::GraphBuilder;
using fx::graph::test::hasText;

namespace {

const PlanResource& requireResource(const Plan& plan, const std::string& name) {
  const int r = plan.findResource(name);
  REQUIRE(r >= 0);
  return plan.resources[size_t(r)];
}

// a (rgba8) -> b (rgba16f) -> c (r32f) -> output: a and c are 32-bit and disjoint.
GraphBuilder threeFormats() {
  GraphBuilder b;
  b.res("a", Format::rgba8).res("b", Format::rgba16f).res("c", Format::r32f);
  b.pass("pa", {}, {"a"}).pass("pb", {"a"}, {"b"}).pass("pc", {"b"}, {"c"});
  b.pass("final", {"c"}, {kOutput}).output(kOutput);
  return b;
}

}  // namespace

TEST_CASE("view classes: GL's table, by bits per texel") {
  for (Format f : {Format::rgba8, Format::srgb8_alpha8, Format::rg16f, Format::r32f,
                   Format::r11g11b10f, Format::rgb10a2})
    CHECK(viewClassBits(f) == 32);
  for (Format f : {Format::rgba16f, Format::rg32f}) CHECK(viewClassBits(f) == 64);
  CHECK(viewClassBits(Format::rgba32f) == 128);
  CHECK(viewClassBits(Format::r16f) == 16);
  CHECK(viewClassBits(Format::rg8) == 16);
  CHECK(viewClassBits(Format::r8) == 8);
  for (Format f : {Format::depth32f, Format::depth24_stencil8, Format::stencil8}) {
    CHECK(viewClassBits(f) == 0);
    CHECK(sameViewClass(f, f));
  }
  CHECK(sameViewClass(Format::rgba8, Format::r11g11b10f));
  CHECK_FALSE(sameViewClass(Format::rgba8, Format::rgba16f));
  // A 32-bit depth format is in no class: it never shares with r32f.
  CHECK_FALSE(sameViewClass(Format::depth32f, Format::r32f));
  CHECK_FALSE(sameViewClass(Format::depth32f, Format::depth24_stencil8));
}

TEST_CASE("view classes: a storage serves two formats; by descriptor they do not share") {
  const GraphBuilder b = threeFormats();
  auto view = b.compile(64, 32);
  REQUIRE(view.ok());
  CHECK(view->alias == AliasStrategy::viewClass);
  REQUIRE(view->physical.size() == 2);
  CHECK(requireResource(view.value(), "c").physical == requireResource(view.value(), "a").physical);
  const PhysicalTexture& shared =
      view->physical[size_t(requireResource(view.value(), "a").physical)];
  CHECK(shared.format == Format::rgba8);  // the first resident's
  CHECK(shared.views == std::vector<Format>{Format::r32f});
  CHECK(shared.bytes == 64 * 32 * 4);
  CHECK(view->physical[size_t(requireResource(view.value(), "b").physical)].views.empty());

  auto desc = b.compile(64, 32, AliasStrategy::descriptor);
  REQUIRE(desc.ok());
  CHECK(desc->alias == AliasStrategy::descriptor);
  CHECK(desc->physical.size() == 3);
  for (const PhysicalTexture& t : desc->physical) CHECK(t.views.empty());
  CHECK(view->physicalBytes + 64 * 32 * 4 == desc->physicalBytes);
  CHECK(view->unaliasedBytes == desc->unaliasedBytes);
}

TEST_CASE("view classes: depth, other sizes, mip chains and history stay apart") {
  // One chain, each resource read only by the next pass, so every 32-bit resource below is
  // disjoint from r: only its class keeps it apart.
  GraphBuilder b;
  b.res("d", Format::depth32f).res("q").res("r", Format::r32f).res("s");
  b.res("half", Format::rg16f, 0.5).res("t").res("m", Format::rgba8).res("u");
  b.res("x", Format::rg16f).res("h", Format::rgba8);
  for (ResourceDesc& res : b.graph().resources) {
    res.mips = res.name == "m";
    res.history = res.name == "h";
  }
  b.pass("pd", {}, {"d"}).pass("pq", {"d"}, {"q"}).pass("pr", {"q"}, {"r"});
  b.pass("ps", {"r"}, {"s"}).pass("phalf", {"s"}, {"half"}).pass("pt", {"half"}, {"t"});
  b.pass("pm", {"t"}, {"m"}).pass("pu", {"m", "h"}, {"u", "h"}).pass("px", {"u"}, {"x"});
  b.pass("final", {"x"}, {kOutput}).output(kOutput);
  auto r = b.compile(64, 64);
  REQUIRE(r.ok());
  const int storage = requireResource(r.value(), "r").physical;
  // 32 bits per texel, but a depth format is viewed only as itself.
  CHECK(requireResource(r.value(), "d").physical != storage);
  // 32-bit, at another size.
  CHECK(requireResource(r.value(), "half").physical != storage);
  // 32-bit and full size, but a mip chain shares only with mip chains.
  CHECK(requireResource(r.value(), "m").physical != storage);
  // rg16f, full size, no mips: the one that takes r's storage.
  CHECK(requireResource(r.value(), "x").physical == storage);
  CHECK(r->physical[size_t(storage)].views == std::vector<Format>{Format::rg16f});
  // The history texture is its own, though rgba8 is 32-bit too.
  const PhysicalTexture& h = r->physical[size_t(requireResource(r.value(), "h").physical)];
  CHECK(h.history);
  CHECK(h.resources.size() == 1);
}

TEST_CASE("view classes: peak live bytes is the floor of any aliasing") {
  const GraphBuilder b = threeFormats();
  auto r = b.compile(64, 32);
  REQUIRE(r.ok());
  // a (0..1) and b (1..2) are alive at pass 1: 4 + 8 bytes per texel; b and c at pass 2 too.
  CHECK(r->peakLiveBytes == 64 * 32 * (4 + 8));
  CHECK(r->peakLiveBytes <= r->physicalBytes);
}

TEST_CASE("view classes: the writers show storage against views") {
  const GraphBuilder b = threeFormats();
  auto r = b.compile(64, 32);
  REQUIRE(r.ok());
  const std::string json = planToJsonText(r.value());
  CHECK(hasText(json, "\"alias\": \"view-class\""));
  CHECK(hasText(json, "\"views\": [\"r32f\"]"));
  const std::string text = planToText(r.value());
  CHECK(hasText(text, "physical textures (aliasing by view-class)"));
  CHECK(hasText(text, "#0  rgba8 (32-bit; views r32f)"));
  const std::string dot = planToDot(r.value());
  CHECK(hasText(dot, "aliasing by view-class"));
  CHECK(hasText(dot, "physical #0 (r32f view)"));
  // The storage's own format needs no view.
  CHECK_FALSE(hasText(dot, "(rgba8 view)"));
  auto why = explainInPlan(r.value(), "c");
  REQUIRE(why.ok());
  CHECK(hasText(why.value(),
                "'a' (0..1) shares it: their lifetimes are disjoint, and rgba8 and r32f are both "
                "in the 32-bit view class, so one storage serves both through texture views"));

  auto d = b.compile(64, 32, AliasStrategy::descriptor);
  REQUIRE(d.ok());
  CHECK(hasText(planToJsonText(d.value()), "\"alias\": \"descriptor\""));
  CHECK_FALSE(hasText(planToJsonText(d.value()), "\"views\""));
  CHECK(hasText(planToText(d.value()), "physical textures (aliasing by descriptor)"));
  auto whyD = explainInPlan(d.value(), "c");
  REQUIRE(whyD.ok());
  CHECK(hasText(whyD.value(), "another format, size or history"));
}
