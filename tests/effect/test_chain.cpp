// Chains: loading every key, instance and resource naming, parameter overrides reaching the
// programs, the last pass writing `output` or a `present` copy, and the compiled plan.
#include <doctest/doctest.h>

#include <algorithm>

#include "engine/effect/gaussian.h"
#include "engine/graph/plan.h"
#include "engine/graph/plan_text.h"
#include "tests/effect/effect_test_util.h"
#include "tests/expanded_lookup.h"

using namespace fx;
using namespace fx::effect;
using namespace fx::effect::test;

namespace {

using fx::test::pass;
using fx::test::passNames;
using fx::test::program;

const graph::ResourceDesc& resource(const ExpandedChain& c, const std::string& name) {
  for (const graph::ResourceDesc& r : c.graph.resources)
    if (r.name == name) return r;
  FAIL("no resource " << name);
  return c.graph.resources.front();
}

bool hasResource(const ExpandedChain& c, const std::string& name) {
  return std::any_of(c.graph.resources.begin(), c.graph.resources.end(),
                     [&](const graph::ResourceDesc& r) { return r.name == name; });
}

const UniformValue& uniform(const PassProgram& p, const std::string& name) {
  for (const UniformValue& u : p.uniforms)
    if (u.name == name) return u;
  FAIL("no uniform " << name << " in " << p.pass);
  return p.uniforms.front();
}

const SamplerBinding& sampler(const PassProgram& p, const std::string& name) {
  for (const SamplerBinding& s : p.samplers)
    if (s.sampler == name) return s;
  FAIL("no sampler " << name << " in " << p.pass);
  return p.samplers.front();
}

std::vector<float> v4(const UniformValue& u) { return {u.v[0], u.v[1], u.v[2], u.v[3]}; }

using Names = std::vector<std::string>;

}  // namespace

TEST_CASE("chain: every top-level key is read, paths relative to the chain") {
  auto chain = readChain(ChainSource::file(fixture("chains/everything.chain.json")));
  REQUIRE_MESSAGE(chain.ok(), errorText(chain));
  const std::string root = FXGRAPH_SOURCE_DIR;
  CHECK(chain->file == fixture("chains/everything.chain.json"));
  CHECK(chain->scene == root + "/assets/scenes/default.gltf");
  CHECK(chain->input == root + "/assets/images/input_small.png");
  CHECK(chain->outputFormat == graph::Format::rgba16f);
  CHECK(chain->effectPath == Names{fixture("effects")});
  REQUIRE(chain->entries.size() == 6);
  CHECK(chain->entries[1].effect == "allparams");
  CHECK(chain->entries[1].name == "knobs");
  CHECK(chain->entries[2].enabled == false);
  CHECK(chain->entries[0].enabled == true);
  CHECK(chain->entries[0].mask.empty());
  CHECK(chain->entries[0].loc.line == 9);
}

TEST_CASE("chain: defaults of the optional keys") {
  auto doc = json::Document::parse(R"({"effects": []})", "dir/c.json");
  REQUIRE(doc.ok());
  auto chain = parseChain(doc.value());
  REQUIRE(chain.ok());
  CHECK(chain->scene.empty());
  CHECK(chain->input.empty());
  CHECK(chain->outputFormat == graph::Format::rgba8);
  CHECK(chain->effectPath.empty());
  CHECK(chain->entries.empty());
}

TEST_CASE("chain: an empty chain presents scene.color") {
  auto doc = json::Document::parse(R"({"effects": []})", "dir/c.json");
  REQUIRE(doc.ok());
  auto chain = parseChain(doc.value());
  REQUIRE(chain.ok());
  EffectLibrary lib(fixtureSearchPath());
  REQUIRE(resolveChain(chain.value(), lib, nullptr).ok());
  auto out = expandChain(chain.value(), lib);
  REQUIRE(out.ok());
  CHECK(passNames(out.value()) == Names{"present"});
  CHECK(pass(out.value(), "present").reads == Names{"scene.color"});
  CHECK(pass(out.value(), "present").writes == Names{"output"});
}

TEST_CASE("chain: instances are named after the effect, then #2, #3, and passes INSTANCE/PASS") {
  const ExpandedChain c = expandFixture("chains/glow.chain.json");
  CHECK(passNames(c) == Names{"glow/bright", "glow/combine", "glow#2/bright", "glow#2/combine"});
  CHECK(pass(c, "glow/bright").effect == "glow");
  CHECK(pass(c, "glow#2/bright").effect == "glow#2");
  CHECK(program(c, "glow#2/bright").instance == "glow#2");
  CHECK(program(c, "glow#2/bright").effect == "glow");

  // The first effect reads the scene, each next one its predecessor's result.
  CHECK(pass(c, "glow/bright").reads == Names{"scene.color"});
  CHECK(pass(c, "glow/combine").reads == Names{"scene.color", "glow/bright"});
  CHECK(pass(c, "glow#2/bright").reads == Names{"glow/combine"});
  CHECK(pass(c, "glow#2/combine").reads == Names{"glow/combine", "glow#2/bright"});

  // The last pass writes `output` directly, in the chain's output format.
  CHECK(pass(c, "glow#2/combine").writes == Names{"output"});
  CHECK(program(c, "glow#2/combine").output == "output");
  CHECK(program(c, "glow#2/combine").format == graph::Format::rgba8);
  CHECK_FALSE(hasResource(c, "glow#2/combine"));
  CHECK(resource(c, "glow/combine").format == graph::Format::rgba16f);
  CHECK(resource(c, "glow/bright").size.scaleX == 0.5);
  CHECK(resource(c, "output").format == graph::Format::rgba8);
  CHECK(resource(c, "output").imported);
  CHECK(c.graph.outputs == Names{"output"});
  CHECK(c.inputImage == std::string(FXGRAPH_SOURCE_DIR) + "/assets/images/input.hdr");
  CHECK(c.scenePath.empty());
}

TEST_CASE("chain: overrides reach the uniforms and the rest keep their defaults") {
  const ExpandedChain c = expandFixture("chains/glow.chain.json");
  const PassProgram& a = program(c, "glow/combine");
  const PassProgram& b = program(c, "glow#2/combine");
  CHECK(uniform(a, "threshold").v[0] == doctest::Approx(0.8));
  CHECK(uniform(b, "threshold").v[0] == 1.0f);
  CHECK(v4(uniform(a, "tint")) == std::vector<float>{1.0f, 0.8f, 0.6f, 0.0f});
  CHECK(v4(uniform(b, "tint")) == std::vector<float>{1.0f, 0.9f, 0.8f, 0.0f});
  CHECK(uniform(a, "intensity").v[0] == 0.5f);
  CHECK(uniform(b, "intensity").v[0] == doctest::Approx(0.2));
  CHECK(uniform(a, "tint").type == ParamType::color3);

  // Computed: NAME_weights[64] (zero past the radius) and NAME_radius, from sigma.
  const UniformValue& wa = uniform(a, "kernel_weights");
  REQUIRE(wa.array.size() == size_t(kMaxGaussianRadius) + 1);
  const std::vector<double> expected = gaussianWeights(2.0);
  for (size_t k = 0; k < wa.array.size(); ++k)
    CHECK(wa.array[k] == float(k < expected.size() ? expected[k] : 0.0));
  CHECK(uniform(a, "kernel_radius").v[0] == 6);
  CHECK(uniform(a, "kernel_radius").type == ParamType::int_);
  CHECK(uniform(b, "kernel_radius").v[0] == 3);
  CHECK(uniform(b, "kernel_weights").array[0] == float(gaussianWeights(1.0)[0]));
}

TEST_CASE("chain: every file read is listed once, for the file watcher") {
  const ExpandedChain c = expandFixture("chains/glow.chain.json");
  const std::string fx = fixture("effects");
  CHECK(c.files == Names{fixture("chains/glow.chain.json"), fx + "/glow/effect.json",
                         fx + "/glow/bright.glsl", fx + "/common/luma.glsl",
                         fx + "/glow/combine.glsl"});
}

TEST_CASE("chain: repeated passes, index expressions and fallbacks") {
  const ExpandedChain c = expandFixture("chains/everything.chain.json");
  // pyramid with levels 2: down[0..1], up[0..1], combine writing `result`.
  CHECK(pass(c, "pyramid/down[0]").reads == Names{"scene.color"});  // fallback: input
  CHECK(pass(c, "pyramid/down[1]").reads == Names{"pyramid/down[0]"});
  CHECK(pass(c, "pyramid/up[0]").reads == Names{"pyramid/down[1]", "pyramid/down[0]"});
  CHECK(pass(c, "pyramid/up[1]").reads == Names{"pyramid/up[0]", "scene.color"});
  CHECK(pass(c, "pyramid/combine").reads == Names{"scene.color", "pyramid/up[1]"});
  CHECK(pass(c, "pyramid/combine").writes == Names{"pyramid/result"});
  CHECK(program(c, "pyramid/down[1]").iteration == 1);
  CHECK(program(c, "pyramid/down[1]").iterations == 2);
  CHECK(program(c, "pyramid/combine").iterations == 1);

  // The second pyramid keeps its default of 3 levels.
  CHECK(pass(c, "pyramid#2/up[0]").reads == Names{"pyramid#2/down[2]", "pyramid#2/down[1]"});
  CHECK(pass(c, "pyramid#2/up[2]").reads == Names{"pyramid#2/up[1]", "feedback/resolve"});

  // Sizes relative to a sampler name the resource bound to it.
  const graph::ResourceDesc& down0 = resource(c, "pyramid/down[0]");
  CHECK(down0.size.mode == graph::SizeSpec::Mode::relative);
  CHECK(down0.size.relativeTo == "scene.color");
  CHECK(down0.size.scaleX == 0.5);
  CHECK(resource(c, "pyramid/down[1]").size.relativeTo == "pyramid/down[0]");
  CHECK(resource(c, "pyramid/up[0]").size.relativeTo == "pyramid/down[0]");
  CHECK(resource(c, "pyramid/up[0]").size.scaleX == 1.0);

  // Filter and wrap travel with the binding.
  CHECK(sampler(program(c, "pyramid/down[0]"), "src").filter == Filter::mipmap);
  CHECK(sampler(program(c, "pyramid/down[0]"), "src").wrap == Wrap::mirror);
  CHECK(sampler(program(c, "pyramid/combine"), "bloom").wrap == Wrap::repeat);
  CHECK(sampler(program(c, "pyramid/combine"), "bloom").filter == Filter::linear);
}

TEST_CASE("chain: names, disabled entries and every parameter type") {
  const ExpandedChain c = expandFixture("chains/everything.chain.json");
  // The disabled glow leaves no trace; the allparams entry is named "knobs".
  for (const std::string& n : passNames(c)) CHECK(n.rfind("glow", 0) != 0);
  CHECK(pass(c, "knobs/show").reads == Names{"pyramid/result"});
  const PassProgram& p = program(c, "knobs/show");
  CHECK(uniform(p, "f").v[0] == 0.25f);
  CHECK(uniform(p, "n").v[0] == 3);
  CHECK(uniform(p, "n").type == ParamType::int_);
  CHECK(uniform(p, "on").v[0] == 0);
  CHECK(uniform(p, "on").type == ParamType::bool_);
  CHECK(uniform(p, "look").v[0] == 2);
  CHECK(uniform(p, "look").type == ParamType::enum_);
  CHECK(v4(uniform(p, "offset")) == std::vector<float>{0.5f, -0.5f, 0, 0});
  CHECK(v4(uniform(p, "axis")) == std::vector<float>{1, 0, 0, 0});
  CHECK(v4(uniform(p, "plane")) == std::vector<float>{1, 0, 0, 0.5f});
  CHECK(v4(uniform(p, "tint")) == std::vector<float>{2, 1, 0, 0});
  CHECK(v4(uniform(p, "fill")) == std::vector<float>{1, 0, 0, 1});
  CHECK(p.enumConstants ==
        Names{"#define LOOK_NEUTRAL 0", "#define LOOK_WARM 1", "#define LOOK_COLD_BLUE 2"});
  // A file parameter is no uniform; its texture is the chain's file, relative to the chain.
  for (const UniformValue& u : p.uniforms) CHECK(u.name != "image");
  const SamplerBinding& img = sampler(p, "img");
  REQUIRE(img.texture >= 0);
  CHECK(img.resource.empty());
  CHECK(c.textures[size_t(img.texture)].path == fixture("effects/feedback/noise.png"));
  CHECK_FALSE(img.is3d);
}

TEST_CASE("chain: history, scene buffers, textures, absolute sizes, defines and modes") {
  const ExpandedChain c = expandFixture("chains/everything.chain.json");
  CHECK(pass(c, "feedback/stats").reads == Names{"scene.depth"});
  CHECK(pass(c, "feedback/accumulate").reads ==
        Names{"knobs/show", "feedback/accum", "feedback/stats"});
  CHECK(pass(c, "feedback/accumulate").writes == Names{"feedback/accum"});
  CHECK(pass(c, "feedback/resolve").reads ==
        Names{"feedback/accum", "scene.velocity", "scene.normal", "scene.color"});
  for (const char* b : {"scene.depth", "scene.velocity", "scene.normal"}) {
    CAPTURE(b);
    CHECK(resource(c, b).imported);
  }
  CHECK(resource(c, "feedback/accum").history);
  CHECK_FALSE(resource(c, "feedback/stats").history);
  CHECK(sampler(program(c, "feedback/accumulate"), "prev").history);
  CHECK(sampler(program(c, "feedback/accumulate"), "prev").resource == "feedback/accum");
  CHECK_FALSE(sampler(program(c, "feedback/accumulate"), "src").history);

  const graph::ResourceDesc& stats = resource(c, "feedback/stats");
  CHECK(stats.size.mode == graph::SizeSpec::Mode::absolute);
  CHECK(stats.size.width == 16);
  CHECK(stats.size.height == 1);
  CHECK(stats.format == graph::Format::r32f);
  CHECK(resource(c, "feedback/accum").format == graph::Format::rgba32f);
  CHECK(resource(c, "feedback/resolve").size.scaleX == 1.0);
  CHECK(resource(c, "feedback/resolve").size.scaleY == 0.5);

  CHECK(program(c, "feedback/stats").mode == PassMode::compute);
  CHECK(program(c, "feedback/resolve").mode == PassMode::fragment);
  CHECK(program(c, "feedback/accumulate").mode == PassMode::auto_);
  using Defines = std::vector<std::pair<std::string, std::string>>;
  CHECK(program(c, "feedback/accumulate").defines == Defines{{"TAPS", "4"}, {"WEIGHT", "0.5"}});

  // Textures: one asset per distinct (path, lut3d, filter, wrap, srgb).
  const PassProgram& acc = program(c, "feedback/accumulate");
  const TextureAsset& noise = c.textures[size_t(sampler(acc, "noise").texture)];
  CHECK(noise.path == fixture("effects/feedback/noise.png"));
  CHECK(noise.filter == Filter::nearest);
  CHECK(noise.wrap == Wrap::repeat);
  CHECK_FALSE(noise.srgb);
  const TextureAsset& lut = c.textures[size_t(sampler(acc, "lut").texture)];
  CHECK(lut.path == fixture("effects/feedback/identity.cube"));
  CHECK(lut.lut3d);
  CHECK(sampler(acc, "lut").is3d);
  const TextureAsset& overlay = c.textures[size_t(sampler(acc, "overlay").texture)];
  CHECK(overlay.path == fixture("effects/feedback/noise.png"));
  CHECK(overlay.srgb);
  // knobs' image is the same file decoded differently (no srgb): a separate asset.
  CHECK(sampler(program(c, "knobs/show"), "img").texture != sampler(acc, "overlay").texture);
  CHECK(c.textures.size() == 4);
}

TEST_CASE("chain: a result that is a history resource is copied to output by `present`") {
  const ExpandedChain c = expandFixture("chains/everything.chain.json");
  CHECK(passNames(c).back() == "present");
  CHECK(pass(c, "present").reads == Names{"trail/trail"});
  CHECK(pass(c, "present").writes == Names{"output"});
  CHECK(resource(c, "trail/trail").history);
  const PassProgram& p = program(c, "present");
  CHECK(p.format == graph::Format::rgba16f);  // the chain's output_format
  CHECK(p.samplers.size() == 1);
  CHECK(sampler(p, "src").resource == "trail/trail");
  CHECK_FALSE(sampler(p, "src").history);  // this frame's value
}

TEST_CASE("chain: the glow example compiles to the plan docs/effect-format.md shows") {
  const ExpandedChain c = expandFixture("chains/glow.chain.json");
  auto plan = graph::compile(c.graph);
  REQUIRE_MESSAGE(plan.ok(), errorText(plan));
  CHECK(plan->width == 1920);
  CHECK(plan->height == 1080);
  Names order;
  for (const graph::PlanPass& p : plan->passes) order.push_back(p.name);
  CHECK(order == Names{"glow/bright", "glow/combine", "glow#2/bright", "glow#2/combine"});
  const graph::PlanResource& a = plan->resources[size_t(plan->findResource("glow/bright"))];
  const graph::PlanResource& b = plan->resources[size_t(plan->findResource("glow#2/bright"))];
  CHECK(a.width == 960);
  CHECK(a.height == 540);
  CHECK(a.physical == b.physical);  // disjoint lifetimes, same descriptor: aliased
  CHECK(plan->physical.size() == 2);
  CHECK(plan->physicalBytes == 960u * 540 * 8 + 1920u * 1080 * 8);
  CHECK(plan->unaliasedBytes == 2u * 960 * 540 * 8 + 1920u * 1080 * 8);
  CHECK(plan->sceneBuffers == Names{"scene.color"});
}

TEST_CASE("chain: a last result that is not viewport-sized is copied to output, not resized") {
  const ExpandedChain c = expandFixture("chains/thumbnail.chain.json");
  CHECK(passNames(c) == Names{"glow/bright", "glow/combine", "thumbnail/small", "present"});
  const graph::ResourceDesc& small = resource(c, "thumbnail/small");
  CHECK(small.size.mode == graph::SizeSpec::Mode::absolute);
  CHECK(small.size.width == 64);
  CHECK(pass(c, "present").reads == Names{"thumbnail/small"});
  CHECK(pass(c, "present").writes == Names{"output"});
  CHECK(sampler(program(c, "present"), "src").filter == Filter::linear);
}

TEST_CASE("chain: docs/effect-format.md shows the glow example's files verbatim") {
  auto md = json::readTextFile(std::string(FXGRAPH_SOURCE_DIR) + "/docs/effect-format.md");
  REQUIRE_MESSAGE(md.ok(), errorText(md));
  for (const char* rel :
       {"effects/glow/effect.json", "effects/glow/bright.glsl", "effects/common/luma.glsl",
        "effects/glow/combine.glsl", "chains/glow.chain.json"}) {
    CAPTURE(rel);
    auto text = json::readTextFile(fixture(rel));
    REQUIRE(text.ok());
    const std::string fence = rel[std::string(rel).size() - 1] == 'l' ? "```glsl\n" : "```json\n";
    CHECK(md->find(fence + text.value() + "```\n") != std::string::npos);
  }
}

TEST_CASE("chain: docs/effect-format.md shows the glow example's plan as fxgraph plan prints it") {
  auto md = json::readTextFile(std::string(FXGRAPH_SOURCE_DIR) + "/docs/effect-format.md");
  REQUIRE(md.ok());
  const std::string intro =
      "`fxgraph plan tests/effect/fixtures/chains/glow.chain.json` prints:\n\n```\n";
  const size_t start = md->find(intro);
  REQUIRE(start != std::string::npos);
  const size_t body = start + intro.size();
  const std::string shown = md->substr(body, md->find("```\n", body) - body);
  auto plan = graph::compile(expandFixture("chains/glow.chain.json").graph);
  REQUIRE_MESSAGE(plan.ok(), errorText(plan));
  CHECK(shown == graph::planToText(plan.value()));
}
