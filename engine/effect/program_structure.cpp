#include "engine/effect/program_structure.h"

#include <algorithm>

namespace fx::effect {
namespace {

bool sameSize(const graph::SizeSpec& a, const graph::SizeSpec& b) {
  return a.mode == b.mode && a.scaleX == b.scaleX && a.scaleY == b.scaleY && a.width == b.width &&
         a.height == b.height && a.relativeTo == b.relativeTo;
}

bool sameResource(const graph::ResourceDesc& a, const graph::ResourceDesc& b) {
  return a.name == b.name && a.format == b.format && sameSize(a.size, b.size) &&
         a.history == b.history && a.imported == b.imported;
}

bool samePass(const graph::PassDesc& a, const graph::PassDesc& b) {
  return a.name == b.name && a.kind == b.kind && a.effect == b.effect && a.reads == b.reads &&
         a.writes == b.writes && a.sideEffect == b.sideEffect && a.mode == b.mode;
}

bool sameGraph(const graph::Graph& a, const graph::Graph& b) {
  return a.outputs == b.outputs &&
         std::equal(a.resources.begin(), a.resources.end(), b.resources.begin(), b.resources.end(),
                    sameResource) &&
         std::equal(a.passes.begin(), a.passes.end(), b.passes.begin(), b.passes.end(), samePass);
}

bool sameSampler(const SamplerBinding& a, const SamplerBinding& b) {
  return a.sampler == b.sampler && a.resource == b.resource && a.texture == b.texture &&
         a.history == b.history && a.is3d == b.is3d && a.filter == b.filter && a.wrap == b.wrap;
}

// The uniform's slot, not its value: a computed array of another length is another program.
bool sameUniformSlot(const UniformValue& a, const UniformValue& b) {
  return a.name == b.name && a.type == b.type && a.array.size() == b.array.size();
}

bool sameProgram(const PassProgram& a, const PassProgram& b) {
  return a.pass == b.pass && a.instance == b.instance && a.effect == b.effect &&
         a.source.text == b.source.text && a.source.files == b.source.files &&
         a.defines == b.defines && a.enumConstants == b.enumConstants &&
         a.iteration == b.iteration && a.iterations == b.iterations && a.mode == b.mode &&
         a.output == b.output && a.format == b.format &&
         std::equal(a.samplers.begin(), a.samplers.end(), b.samplers.begin(), b.samplers.end(),
                    sameSampler) &&
         std::equal(a.uniforms.begin(), a.uniforms.end(), b.uniforms.begin(), b.uniforms.end(),
                    sameUniformSlot);
}

// Footprints and areas are values (the executor's updateUniforms takes them, and chain masks'
// geometry); which passes a region bounds and which stencil value it tests are structure.
bool sameRegion(const ExpandedChain::Region& a, const ExpandedChain::Region& b) {
  return a.instance == b.instance && a.mask == b.mask && a.area.has_value() == b.area.has_value() &&
         a.stencil == b.stencil && a.passes == b.passes && a.composite == b.composite;
}

bool sameMaskNames(const std::vector<ChainMask>& a, const std::vector<ChainMask>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const ChainMask& x, const ChainMask& y) { return x.name == y.name; });
}

}  // namespace

bool sameStructure(const ExpandedChain& a, const ExpandedChain& b) {
  return std::equal(a.regions.begin(), a.regions.end(), b.regions.begin(), b.regions.end(),
                    sameRegion) &&
         a.maskPass == b.maskPass && a.stencilMasks == b.stencilMasks &&
         sameMaskNames(a.chainMasks, b.chainMasks) && a.textures == b.textures &&
         a.files == b.files && a.inputImage == b.inputImage && a.scenePath == b.scenePath &&
         sameGraph(a.graph, b.graph) &&
         std::equal(a.programs.begin(), a.programs.end(), b.programs.begin(), b.programs.end(),
                    sameProgram);
}

}  // namespace fx::effect
