#include "engine/effect/region_bounds.h"

namespace fx::effect {
namespace {

void maskGeometry(const std::vector<ChainMask>& chainMasks, const std::string& name,
                  const SceneMaskTriangles& scene, std::vector<float>* xyz) {
  for (const ChainMask& m : chainMasks)
    if (m.name == name) {
      xyz->assign(m.triangles.begin(), m.triangles.end());
      return;
    }
  xyz->clear();
  if (scene) scene(name, xyz);
}

void stencilGeometry(const std::vector<std::string>& stencilMasks,
                     const std::vector<ChainMask>& chainMasks, const SceneMaskTriangles& scene,
                     std::vector<std::vector<float>>* xyz) {
  xyz->resize(stencilMasks.size());
  for (size_t i = 0; i < stencilMasks.size(); ++i)
    maskGeometry(chainMasks, stencilMasks[i], scene, &(*xyz)[i]);
}

void regionRects(const std::vector<ExpandedChain::Region>& regions,
                 const std::vector<std::vector<float>>& stencilXyz, const float* viewProj,
                 int width, int height, std::vector<PixelRect>* rects,
                 std::vector<float>* scratch) {
  rects->resize(regions.size());
  for (size_t i = 0; i < regions.size(); ++i) {
    const ExpandedChain::Region& r = regions[i];
    const std::vector<float>* xyz = scratch;
    if (r.area)
      boxTriangles(r.area->center.data(), r.area->size.data(), scratch);
    else if (r.stencil >= 1 && size_t(r.stencil) <= stencilXyz.size())
      xyz = &stencilXyz[size_t(r.stencil - 1)];
    else
      scratch->clear();
    (*rects)[i] = screenBounds(xyz->data(), xyz->size() / 3, viewProj, width, height);
  }
}

}  // namespace

void evaluateRegions(const std::vector<ExpandedChain::Region>& regions,
                     const std::vector<std::string>& stencilMasks,
                     const std::vector<ChainMask>& chainMasks, const SceneMaskTriangles& scene,
                     const float* viewProj, int width, int height,
                     std::vector<std::vector<float>>* stencilXyz, std::vector<PixelRect>* rects,
                     std::vector<float>* scratch) {
  stencilGeometry(stencilMasks, chainMasks, scene, stencilXyz);
  regionRects(regions, *stencilXyz, viewProj, width, height, rects, scratch);
}

PixelRect passRect(const PixelRect& region, int footprint, bool composite, int viewportW,
                   int viewportH, int texW, int texH) {
  if (!composite && footprint < 0) return fullRect(texW, texH);
  const PixelRect grown = composite ? region : growRect(region, footprint, viewportW, viewportH);
  return scaleRect(grown, viewportW, viewportH, texW, texH);
}

void annotateBounds(graph::Plan& plan, const ExpandedChain& chain,
                    const std::vector<PixelRect>& rects) {
  for (graph::PlanPass& pass : plan.passes) {
    const PassProgram* prog = chain.programOf(pass.declIndex);
    if (!prog || !prog->region.valid() || size_t(prog->region.index) >= rects.size()) continue;
    const graph::PlanResource& out = plan.resources[size_t(prog->outputId.index)];
    pass.bounds = passRect(rects[size_t(prog->region.index)],
                           chain.regions[size_t(prog->region.index)].footprint, prog->composite,
                           plan.width, plan.height, out.width, out.height);
  }
}

}  // namespace fx::effect
