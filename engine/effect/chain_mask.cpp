#include "engine/effect/chain_mask.h"

#include <algorithm>

#include "engine/core/names.h"
#include "engine/effect/glsl_source.h"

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

void addResource(graph::Graph& g, const std::string& name, graph::Format format, SourceLoc loc) {
  graph::ResourceDesc r;
  r.name = name;
  r.format = format;
  r.loc = loc;
  g.resources.push_back(r);
}

}  // namespace

Status checkMaskName(const ChainEntry& entry, const std::vector<std::string>& masks) {
  if (masks.empty())
    return makeError(entry.loc, "unknown mask '" + entry.mask + "': this input has no scene masks");
  if (std::find(masks.begin(), masks.end(), entry.mask) != masks.end()) return Ok{};
  std::vector<std::string_view> names(masks.begin(), masks.end());
  return makeError(entry.loc, "unknown mask '" + entry.mask + "'" + didYouMean(entry.mask, names) +
                                  " (the scene's masks: " + quotedList(names) + ")");
}

std::string addMaskedComposite(ExpandedChain& out, const ChainEntry& entry,
                               const std::string& instance, const std::string& previous,
                               const std::string& result, graph::Format format) {
  graph::Graph& g = out.graph;
  if (std::none_of(g.resources.begin(), g.resources.end(),
                   [](const graph::ResourceDesc& r) { return r.name == graph::kSceneDepth; }))
    for (const graph::ResourceDesc& r : graph::importedDefaults())
      if (r.name == graph::kSceneDepth) g.resources.push_back(r);

  const std::string stencil = instance + "/stencil";
  addResource(g, stencil, graph::Format::depth24_stencil8, entry.loc);
  graph::PassDesc mask;
  mask.name = instance + "/mask";
  mask.kind = graph::PassKind::mask;
  mask.effect = instance;
  mask.reads = {graph::kSceneDepth};
  mask.writes = {stencil};
  mask.mode = "fragment";
  mask.modeReason = "rasterises the mask '" + entry.mask + "' into the stencil";
  mask.loc = entry.loc;
  g.passes.push_back(mask);
  out.masks.push_back({mask.name, entry.mask});

  const std::string masked = instance + "/masked";
  addResource(g, masked, format, entry.loc);
  graph::PassDesc comp;
  comp.name = instance + "/composite";
  comp.kind = graph::PassKind::masked;
  comp.effect = instance;
  comp.reads = {previous, result, stencil};
  comp.writes = {masked};
  comp.loc = entry.loc;
  g.passes.push_back(comp);

  PassProgram prog;
  prog.pass = comp.name;
  prog.instance = instance;
  prog.effect = "masked";
  prog.mode = PassMode::fragment;
  prog.format = format;
  prog.output = masked;
  prog.source.files = {kPreludeName, "<fxgraph masked composite>"};
  prog.source.text = lineDirective(1, 1) + kCompositeSource;
  for (const auto& [sampler, resource] :
       {std::pair{kMaskedPrevious, previous}, std::pair{kMaskedResult, result}}) {
    SamplerBinding b;
    b.sampler = sampler;
    b.resource = resource;
    prog.samplers.push_back(b);
  }
  out.programs.push_back(std::move(prog));
  return masked;
}

}  // namespace fx::effect
