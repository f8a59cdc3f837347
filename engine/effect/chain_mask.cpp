#include "engine/effect/chain_mask.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error_ids.h"
#include "engine/core/names.h"
#include "engine/effect/glsl_source.h"
#include "engine/effect/pass_uniforms.h"
#include "engine/graph/plan.h"
#include "engine/graph/subresource.h"

namespace fx::effect {
namespace {

// Both sources are fetched where they match the viewport (an exact texel copy) and sampled
// otherwise.
const char* kCompositeSource =
    "uniform int fx_masked_inside;\n"
    "vec4 fx_masked_read(sampler2D s, vec4 size, vec2 uv, ivec2 pixel) {\n"
    "  if (ivec2(size.xy) == ivec2(fx_resolution)) return fx_fetch(s, pixel);\n"
    "  return fx_sample(s, uv);\n"
    "}\n"
    "vec4 effect(vec2 uv, ivec2 pixel) {\n"
    "  if (fx_masked_inside != 0)\n"
    "    return fx_masked_read(fx_masked_result, fx_masked_result_size, uv, pixel);\n"
    "  return fx_masked_read(fx_masked_previous, fx_masked_previous_size, uv, pixel);\n"
    "}\n";

// In place the previous value is already in the output, and the stencil-tested draw writes only
// inside the region: the program reads the effect's result alone.
const char* kInPlaceSource =
    "vec4 effect(vec2 uv, ivec2 pixel) {\n"
    "  if (ivec2(fx_masked_result_size.xy) == ivec2(fx_resolution))\n"
    "    return fx_fetch(fx_masked_result, pixel);\n"
    "  return fx_sample(fx_masked_result, uv);\n"
    "}\n";

void addResource(graph::Graph& g, const std::string& name, graph::Format format, SourceLoc loc) {
  graph::ResourceDesc r;
  r.name = name;
  r.format = format;
  r.loc = loc;
  g.resources.push_back(r);
}

// Viewport pixels the effect may read outside the region; -1 when it does not say.
int footprintOf(const EffectDesc& effect, const ChainEntry& entry) {
  if (!effect.footprintBounded) return -1;
  double px = effect.footprint;
  if (!effect.footprintParam.empty())
    if (const ParamDesc* p = effect.findParam(effect.footprintParam))
      px += effect.footprintScale * double(paramValueOf(entry, *p).v[0]);
  return int(std::clamp(std::ceil(px), 0.0, double(graph::kMaxTextureSide)));
}

// Whether a resource is an image of the screen: sized by the viewport, directly or through
// relative sizes. One of an absolute size (a 1x1 average, a 16x1 histogram) has no rectangle to
// bound, so its pass runs whole.
bool imageOfScreen(const graph::Graph& g, std::string name) {
  for (size_t hops = 0; hops <= g.resources.size(); ++hops) {
    const auto r = std::find_if(g.resources.begin(), g.resources.end(),
                                [&](const graph::ResourceDesc& d) { return d.name == name; });
    if (r == g.resources.end()) {
      // A mip level (chain_levels.h) is sized from its texture: an image of the screen if that
      // is, only smaller.
      const auto leaf = graph::parseSubresourceName(name);
      if (!leaf) return false;
      name = std::string(leaf->base);
      continue;
    }
    if (r->size.mode == graph::SizeSpec::Mode::viewport) return true;
    if (r->size.mode == graph::SizeSpec::Mode::absolute) return false;
    name = r->size.relativeTo;
  }
  return false;  // a cycle of relative sizes; the compiler reports it
}

std::string maskReason(const std::vector<std::string>& masks) {
  std::string s = "rasterises ";
  for (size_t i = 0; i < masks.size(); ++i)
    s += (i ? ", '" : "'") + masks[i] + "' = " + std::to_string(i + 1);
  return s + " into the stencil";
}

// The one mask pass, created by the first masked entry; returns the mask's stencil value.
Result<int> useMask(ExpandedChain& out, const ChainEntry& entry) {
  graph::Graph& g = out.graph;
  auto it = std::find(out.stencilMasks.begin(), out.stencilMasks.end(), entry.mask);
  if (it != out.stencilMasks.end()) return int(it - out.stencilMasks.begin()) + 1;
  if (out.stencilMasks.size() == size_t(kMaxStencilMasks))
    return makeError(ErrorId::mask_too_many, entry.maskLoc,
                     "more than " + std::to_string(kMaxStencilMasks) +
                         " masks in one chain (the stencil has 8 bits)");
  out.stencilMasks.push_back(entry.mask);
  auto maskPass = std::find_if(g.passes.begin(), g.passes.end(), [](const graph::PassDesc& p) {
    return p.kind == graph::PassKind::mask;
  });
  if (maskPass == g.passes.end()) {
    if (std::none_of(g.resources.begin(), g.resources.end(),
                     [](const graph::ResourceDesc& r) { return r.name == graph::kSceneDepth; }))
      g.resources.push_back(*graph::importedDefault(graph::kSceneDepth));
    addResource(g, kMaskStencil, graph::Format::depth24_stencil8, entry.loc);
    graph::PassDesc mask;
    mask.name = kMaskPass;
    mask.kind = graph::PassKind::mask;
    mask.reads = {graph::kSceneDepth};
    mask.writes = {kMaskStencil};
    mask.mode = PassMode::fragment;
    mask.loc = entry.loc;
    // First in declaration order, so the plan runs it right after the scene (docs/masks.md).
    maskPass = g.passes.insert(g.passes.begin(), mask);
  }
  maskPass->modeReason = maskReason(out.stencilMasks);
  return int(out.stencilMasks.size());
}

}  // namespace

bool compositeInPlace(const graph::Graph& g, const std::string& previous, graph::Format format) {
  const auto r = std::find_if(g.resources.begin(), g.resources.end(),
                              [&](const graph::ResourceDesc& d) { return d.name == previous; });
  // An import's contents belong to its owner: scene.color may be the caller's input image,
  // uploaded once and read again next frame. A history resource is read next frame too.
  return r != g.resources.end() && !r->imported && !r->history && r->format == format &&
         r->size.mode == graph::SizeSpec::Mode::viewport && r->size.scaleX == 1.0 &&
         r->size.scaleY == 1.0;
}

Status checkMaskName(const ChainEntry& entry, const std::vector<std::string>& masks) {
  if (masks.empty())
    return makeError(
        ErrorId::mask_unknown, entry.maskLoc,
        "unknown mask '" + entry.mask + "': neither the chain nor the scene declares masks");
  if (std::find(masks.begin(), masks.end(), entry.mask) != masks.end()) return Ok{};
  std::vector<std::string_view> names(masks.begin(), masks.end());
  return makeError(ErrorId::mask_unknown, entry.maskLoc,
                   "unknown mask '" + entry.mask + "'" + didYouMean(entry.mask, names) +
                       " (the masks: " + quotedList(names) + ")");
}

Result<std::string> addRegionComposite(ExpandedChain& out, const ChainEntry& entry,
                                       const EffectDesc& effect, const std::string& instance,
                                       size_t firstProgram, const std::string& previous,
                                       const std::string& result, graph::Format format, bool last) {
  graph::Graph& g = out.graph;
  const bool inPlace = !last && compositeInPlace(g, previous, format);
  const RegionId id{int32_t(out.regions.size())};
  ExpandedChain::Region region;
  region.instance = instance;
  region.footprint = footprintOf(effect, entry);
  for (size_t k = firstProgram; k < out.programs.size(); ++k)
    if (imageOfScreen(g, out.programs[k].output)) out.programs[k].region = id;
  if (entry.area) {
    region.area = entry.area;
  } else {
    Result<int> value = useMask(out, entry);
    if (!value) return value.errors();
    region.mask = entry.mask;
    region.stencil = value.value();
  }

  // In place the composite is the next version of `previous`; else a new resource.
  const std::string masked = inPlace ? previous : instance + "/masked";
  if (!inPlace) addResource(g, masked, format, entry.loc);
  graph::PassDesc comp;
  comp.name = instance + "/composite";
  comp.kind = graph::PassKind::masked;
  comp.effect = instance;
  comp.reads =
      inPlace ? std::vector<std::string>{result} : std::vector<std::string>{previous, result};
  if (!entry.area) comp.reads.push_back(kMaskStencil);
  (inPlace ? comp.modifies : comp.writes) = {masked};
  comp.loc = entry.loc;
  g.passes.push_back(comp);
  out.regions.push_back(std::move(region));

  PassProgram prog;
  prog.pass = comp.name;
  prog.instance = instance;
  prog.effect = "masked";
  prog.mode = PassMode::fragment;
  prog.format = format;
  prog.output = masked;
  prog.region = id;
  prog.composite = true;
  prog.source.files = {kPreludeName, "<fxgraph masked composite>"};
  prog.source.text = lineDirective(1, 1) + (inPlace ? kInPlaceSource : kCompositeSource);
  for (const auto& [sampler, resource] :
       {std::pair{kMaskedPrevious, previous}, std::pair{kMaskedResult, result}}) {
    if (inPlace && resource == previous) continue;
    SamplerBinding b;
    b.sampler = sampler;
    b.resource = resource;
    prog.samplers.push_back(b);
  }
  out.programs.push_back(std::move(prog));
  return masked;
}

}  // namespace fx::effect
