#include "engine/effect/program_structure.h"

#include <cstdio>
#include <string>
#include <type_traits>

#include "engine/effect/glsl_wrap.h"

namespace fx::effect {
namespace {

// A field added to one of these types must be added to structureKey() below or named as a value
// there; these sizes make the build say so (x86-64 libstdc++, where CI builds). Update them with
// the key.
#if defined(__x86_64__) && defined(__GLIBCXX__)
static_assert(sizeof(PassProgram) == 440, "PassProgram changed: update structureKey()");
static_assert(sizeof(SamplerBinding) == 80, "SamplerBinding changed: update structureKey()");
static_assert(sizeof(UniformValue) == 80, "UniformValue changed: update structureKey()");
static_assert(sizeof(ExpandedChain::Region) == 104, "Region changed: update structureKey()");
static_assert(sizeof(ExpandedChain) == 368, "ExpandedChain changed: update structureKey()");
static_assert(sizeof(graph::PassDesc) == 312, "PassDesc changed: update structureKey()");
static_assert(sizeof(graph::ResourceDesc) == 200, "ResourceDesc changed: update structureKey()");
#endif

// Length-prefixed fields, so that no two different structures write the same key.
class Key {
 public:
  Key& operator<<(const std::string& s) {
    text_ += std::to_string(s.size());
    text_ += ':';
    text_ += s;
    return *this;
  }
  Key& operator<<(const char* s) { return *this << std::string(s); }
  Key& operator<<(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g,", v);
    text_ += buf;
    return *this;
  }
  template <class T, class = std::enable_if_t<std::is_integral_v<T> || std::is_enum_v<T>>>
  Key& operator<<(T v) {
    text_ += std::to_string(static_cast<long long>(v));
    text_ += ',';
    return *this;
  }
  Key& operator<<(const std::vector<std::string>& list) {
    *this << list.size();
    for (const std::string& s : list) *this << s;
    return *this;
  }
  [[nodiscard]] std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

void writeGraph(Key& k, const graph::Graph& g) {
  k << g.outputs << g.resources.size();
  for (const graph::ResourceDesc& r : g.resources)
    k << r.name << r.format << r.size.mode << r.size.scaleX << r.size.scaleY << r.size.width
      << r.size.height << r.size.relativeTo << r.history << r.imported << r.mips << r.levels
      << r.layers;
  k << g.passes.size();
  for (const graph::PassDesc& p : g.passes)
    k << p.name << p.kind << p.effect << p.reads << p.writes << p.modifies << p.sideEffect << p.mode
      << p.modeReason << p.fused << p.fuseNote << p.tileNote;
}

// The wrapped source covers defines, enum constants, the uniforms' names, types and array
// lengths, the samplers' names and kinds, the output format and the user's GLSL: everything the
// compiled program is made of. Uniform values are not in it.
void writeProgram(Key& k, const PassProgram& p) {
  k << p.pass << p.instance << p.effect << p.source.files << wrapShader(p, PassMode::compute)
    << wrapShader(p, PassMode::fragment) << p.iteration << p.iterations << p.mode << p.shape.groupX
    << p.shape.groupY << p.shape.pixelsX << p.output << p.outputId.index << p.format
    << p.region.index << p.composite << p.samplers.size();
  for (const SamplerBinding& b : p.samplers)
    k << b.sampler << b.resource << b.id.index << b.texture << b.history << b.is3d << b.filter
      << b.wrap;
  k << p.tile.has_value();
  if (const std::optional<ProgramTile>& t = p.tile)
    k << t->sampler << t->radiusUniform << t->alongX << t->alongY << t->maxRadius << t->allowed
      << t->shapeForced << t->active << t->packedHalves << t->blocker;
}

}  // namespace

// Values, left out: UniformValue::v and ::array contents, Region::footprint and ::area's centre
// and size, ChainMask geometry, warnings. Everything else is structure.
std::string structureKey(const ExpandedChain& c) {
  Key k;
  writeGraph(k, c.graph);
  k << c.programs.size();
  for (const PassProgram& p : c.programs) writeProgram(k, p);
  k << c.textures.size();
  for (const TextureAsset& t : c.textures) k << t.path << t.lut3d << t.filter << t.wrap << t.srgb;
  k << c.files << c.inputImage << c.scenePath << c.regions.size();
  for (const ExpandedChain::Region& r : c.regions)
    k << r.instance << r.mask << r.area.has_value() << r.stencil;
  k << c.stencilMasks << c.chainMasks.size();
  for (const ChainMask& m : c.chainMasks) k << m.name;
  k << c.passPrograms.size();
  for (ProgramId id : c.passPrograms) k << id.index;
  return k.take();
}

bool sameStructure(const ExpandedChain& a, const ExpandedChain& b) {
  return structureKey(a) == structureKey(b);
}

}  // namespace fx::effect
