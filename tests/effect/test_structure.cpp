// effect::sameStructure compares structureKey()s: every field a prepare builds from is in the
// key, and only the values updateUniforms refreshes are left out. Each structural field is
// changed on its own here and must be seen; each value must not.
#include <doctest/doctest.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "engine/effect/program_structure.h"
#include "tests/effect/effect_test_util.h"

using namespace fx;
using namespace fx::effect;

namespace {

using Edit = std::pair<const char*, std::function<void(ExpandedChain&)>>;

// everything.chain.json, plus a region, a chain mask, a texture and a tile so that every list
// and optional has an element to change.
ExpandedChain base() {
  ExpandedChain c = effect::test::expandFixture("chains/everything.chain.json");
  c.regions.push_back({"knobs", "window", ChainArea{}, 1, 4});
  c.chainMasks.push_back({"window", {}, {0, 0, 0, 1, 0, 0, 0, 1, 0}, {}});
  c.stencilMasks.push_back("window");
  if (c.textures.empty()) c.textures.push_back({"a.png"});
  REQUIRE(!c.programs.empty());
  c.programs[0].tile.emplace().sampler = "src";
  REQUIRE(!c.programs[0].samplers.empty());
  REQUIRE(!c.programs[0].uniforms.empty());
  REQUIRE(!c.graph.passes.empty());
  REQUIRE(!c.graph.resources.empty());
  return c;
}

// Sets `v` to `a`, or to `b` where it is `a` already: a change either way.
template <class T>
void flip(T& v, T a, T b) {
  v = v == a ? b : a;
}

PassProgram& prog(ExpandedChain& c) { return c.programs[0]; }
SamplerBinding& firstSampler(ExpandedChain& c) { return c.programs[0].samplers[0]; }
UniformValue& firstUniform(ExpandedChain& c) { return c.programs[0].uniforms[0]; }
ProgramTile& tile(ExpandedChain& c) { return *c.programs[0].tile; }
graph::PassDesc& pass(ExpandedChain& c) { return c.graph.passes.back(); }
graph::ResourceDesc& lastResource(ExpandedChain& c) { return c.graph.resources.back(); }

const std::vector<Edit> kStructural = {
    {"graph outputs", [](ExpandedChain& c) { c.graph.outputs.push_back("x"); }},
    {"resource name", [](ExpandedChain& c) { lastResource(c).name += "x"; }},
    {"resource format",
     [](ExpandedChain& c) {
       flip(lastResource(c).format, graph::Format::r8, graph::Format::rgba8);
     }},
    {"resource size mode",
     [](ExpandedChain& c) {
       flip(lastResource(c).size.mode, graph::SizeSpec::Mode::absolute,
            graph::SizeSpec::Mode::viewport);
     }},
    {"resource scale x", [](ExpandedChain& c) { lastResource(c).size.scaleX += 0.125; }},
    {"resource scale y", [](ExpandedChain& c) { lastResource(c).size.scaleY += 0.125; }},
    {"resource width", [](ExpandedChain& c) { lastResource(c).size.width += 1; }},
    {"resource height", [](ExpandedChain& c) { lastResource(c).size.height += 1; }},
    {"resource relative to", [](ExpandedChain& c) { lastResource(c).size.relativeTo += "x"; }},
    {"resource history",
     [](ExpandedChain& c) { lastResource(c).history = !lastResource(c).history; }},
    {"resource imported",
     [](ExpandedChain& c) { lastResource(c).imported = !lastResource(c).imported; }},
    {"resource mips", [](ExpandedChain& c) { lastResource(c).mips = !lastResource(c).mips; }},
    {"pass name", [](ExpandedChain& c) { pass(c).name += "x"; }},
    {"pass kind",
     [](ExpandedChain& c) {
       flip(pass(c).kind, graph::PassKind::mask, graph::PassKind::fullscreen);
     }},
    {"pass effect", [](ExpandedChain& c) { pass(c).effect += "x"; }},
    {"pass reads", [](ExpandedChain& c) { pass(c).reads.push_back("x"); }},
    {"pass writes", [](ExpandedChain& c) { pass(c).writes.push_back("x"); }},
    {"pass side effect", [](ExpandedChain& c) { pass(c).sideEffect = !pass(c).sideEffect; }},
    {"pass mode",
     [](ExpandedChain& c) {
       flip(pass(c).mode, graph::PassMode::auto_, graph::PassMode::compute);
     }},
    {"pass mode reason", [](ExpandedChain& c) { pass(c).modeReason += "x"; }},
    {"program pass", [](ExpandedChain& c) { prog(c).pass += "x"; }},
    {"program instance", [](ExpandedChain& c) { prog(c).instance += "x"; }},
    {"program effect", [](ExpandedChain& c) { prog(c).effect += "x"; }},
    {"program source", [](ExpandedChain& c) { prog(c).source.text += "\n"; }},
    {"program files", [](ExpandedChain& c) { prog(c).source.files.push_back("x"); }},
    {"program defines",
     [](ExpandedChain& c) {
       prog(c).defines.push_back({"X", "1"});
     }},
    {"program enum constants",
     [](ExpandedChain& c) { prog(c).enumConstants.push_back("#define X 1"); }},
    {"program iteration", [](ExpandedChain& c) { prog(c).iteration += 1; }},
    {"program iterations", [](ExpandedChain& c) { prog(c).iterations += 1; }},
    {"program mode",
     [](ExpandedChain& c) {
       flip(prog(c).mode, graph::PassMode::fragment, graph::PassMode::compute);
     }},
    {"program output", [](ExpandedChain& c) { prog(c).output += "x"; }},
    {"program output id", [](ExpandedChain& c) { prog(c).outputId.index += 1; }},
    {"program format",
     [](ExpandedChain& c) { flip(prog(c).format, graph::Format::r8, graph::Format::rgba8); }},
    {"program region", [](ExpandedChain& c) { prog(c).region.index += 1; }},
    {"program composite", [](ExpandedChain& c) { prog(c).composite = !prog(c).composite; }},
    {"program shape", [](ExpandedChain& c) { prog(c).shape.pixelsX += 1; }},
    {"pass fused", [](ExpandedChain& c) { pass(c).fused.push_back("x"); }},
    {"pass fuse note", [](ExpandedChain& c) { pass(c).fuseNote += "x"; }},
    {"pass tile note", [](ExpandedChain& c) { pass(c).tileNote += "x"; }},
    {"program tile", [](ExpandedChain& c) { prog(c).tile.reset(); }},
    {"tile sampler", [](ExpandedChain& c) { tile(c).sampler += "x"; }},
    {"tile radius uniform", [](ExpandedChain& c) { tile(c).radiusUniform += "x"; }},
    {"tile along x", [](ExpandedChain& c) { tile(c).alongX = !tile(c).alongX; }},
    {"tile along y", [](ExpandedChain& c) { tile(c).alongY = !tile(c).alongY; }},
    {"tile max radius", [](ExpandedChain& c) { tile(c).maxRadius += 1; }},
    {"tile allowed", [](ExpandedChain& c) { tile(c).allowed = !tile(c).allowed; }},
    {"tile shape forced", [](ExpandedChain& c) { tile(c).shapeForced = !tile(c).shapeForced; }},
    {"tile active", [](ExpandedChain& c) { tile(c).active = !tile(c).active; }},
    {"tile packed halves", [](ExpandedChain& c) { tile(c).packedHalves = !tile(c).packedHalves; }},
    {"tile blocker", [](ExpandedChain& c) { tile(c).blocker += "x"; }},
    {"uniform name", [](ExpandedChain& c) { firstUniform(c).name += "x"; }},
    {"uniform type",
     [](ExpandedChain& c) { flip(firstUniform(c).type, ParamType::vec4, ParamType::float_); }},
    {"uniform array length", [](ExpandedChain& c) { firstUniform(c).array.push_back(1); }},
    {"sampler name", [](ExpandedChain& c) { firstSampler(c).sampler += "x"; }},
    {"sampler resource", [](ExpandedChain& c) { firstSampler(c).resource += "x"; }},
    {"sampler id", [](ExpandedChain& c) { firstSampler(c).id.index += 1; }},
    {"sampler texture", [](ExpandedChain& c) { firstSampler(c).texture += 1; }},
    {"sampler history",
     [](ExpandedChain& c) { firstSampler(c).history = !firstSampler(c).history; }},
    {"sampler 3D", [](ExpandedChain& c) { firstSampler(c).is3d = !firstSampler(c).is3d; }},
    {"sampler filter",
     [](ExpandedChain& c) { flip(firstSampler(c).filter, Filter::mipmap, Filter::linear); }},
    {"sampler wrap",
     [](ExpandedChain& c) { flip(firstSampler(c).wrap, Wrap::mirror, Wrap::clamp); }},
    {"texture path", [](ExpandedChain& c) { c.textures[0].path += "x"; }},
    {"texture 3D", [](ExpandedChain& c) { c.textures[0].lut3d = !c.textures[0].lut3d; }},
    {"texture filter",
     [](ExpandedChain& c) { flip(c.textures[0].filter, Filter::mipmap, Filter::linear); }},
    {"texture wrap", [](ExpandedChain& c) { flip(c.textures[0].wrap, Wrap::mirror, Wrap::clamp); }},
    {"texture sRGB", [](ExpandedChain& c) { c.textures[0].srgb = !c.textures[0].srgb; }},
    {"files", [](ExpandedChain& c) { c.files.push_back("x"); }},
    {"input image", [](ExpandedChain& c) { c.inputImage += "x"; }},
    {"scene path", [](ExpandedChain& c) { c.scenePath += "x"; }},
    {"region instance", [](ExpandedChain& c) { c.regions[0].instance += "x"; }},
    {"region mask", [](ExpandedChain& c) { c.regions[0].mask += "x"; }},
    {"region is an area", [](ExpandedChain& c) { c.regions[0].area.reset(); }},
    {"region stencil", [](ExpandedChain& c) { c.regions[0].stencil += 1; }},
    {"stencil masks", [](ExpandedChain& c) { c.stencilMasks.push_back("x"); }},
    {"chain mask name", [](ExpandedChain& c) { c.chainMasks[0].name += "x"; }},
    {"pass programs", [](ExpandedChain& c) { c.passPrograms.push_back({}); }},
};

const std::vector<Edit> kValues = {
    {"uniform value", [](ExpandedChain& c) { firstUniform(c).v[0] += 1; }},
    {"region footprint", [](ExpandedChain& c) { c.regions[0].footprint += 3; }},
    {"area centre", [](ExpandedChain& c) { c.regions[0].area->center[0] += 1; }},
    {"area size", [](ExpandedChain& c) { c.regions[0].area->size[1] += 1; }},
    {"chain mask triangles", [](ExpandedChain& c) { c.chainMasks[0].triangles[0] += 1; }},
    {"warnings",
     [](ExpandedChain& c) {
       c.warnings.push_back({{}, "x"});
     }},
};

}  // namespace

TEST_CASE("structure: every structural field is seen") {
  const ExpandedChain a = base();
  CHECK(sameStructure(a, a));
  for (const auto& item : kStructural) {
    const auto& what = std::get<0>(item);
    const auto& edit = std::get<1>(item);
    ExpandedChain b = a;
    edit(b);
    CHECK_MESSAGE(!sameStructure(a, b), what);
  }
}

TEST_CASE("structure: values are not structure") {
  const ExpandedChain a = base();
  for (const auto& item : kValues) {
    const auto& what = std::get<0>(item);
    const auto& edit = std::get<1>(item);
    ExpandedChain b = a;
    edit(b);
    CHECK_MESSAGE(sameStructure(a, b), what);
  }
}

TEST_CASE("structure: a uniform array's contents are a value, its length is not") {
  ExpandedChain a = base();
  firstUniform(a).array = {1, 2, 3};
  ExpandedChain b = a;
  firstUniform(b).array = {4, 5, 6};
  CHECK(sameStructure(a, b));
  firstUniform(b).array.push_back(7);
  CHECK_FALSE(sameStructure(a, b));
}
