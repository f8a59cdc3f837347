// Phase 6, alias: place live virtual resources on physical textures.
//
// Two resources may share a texture when they are in one class and their lifetimes are disjoint:
// last_a < first_b, strictly, because a pass never reads and writes one texture. A class is the
// resolved width and height, mip chain or not, declared level and layer counts, and the format
// (AliasStrategy::descriptor) or the
// format's view class (AliasStrategy::viewClass: rgba8, rg16f and r32f are all 32-bit, so one
// storage serves them through texture views; docs/compiler.md, "View classes"). Within each class
// this is interval-graph
// colouring, and the greedy sweep by first use is optimal: walk the resources in order of `first`,
// free every texture whose resident ended before this one starts, and reuse the free texture with
// the lowest id, or create one. The number of textures equals the largest number of lifetimes that
// overlap at one pass, so a chain of full-screen effects ping-pongs between 2 textures.
//
// Imported resources are never allocated, nor are the levels and layers of a texture: the texture
// is, and its leaves go with it (placeLeaves). History resources get a texture each, never shared,
// flagged history, counting its bytes twice (read last frame's, write this frame's). Physical ids
// are in order of creation from 0, and each texture lists its residents by first use.
#include <algorithm>
#include <functional>
#include <queue>
#include <unordered_map>

#include "engine/graph/compile_state.h"

namespace fx::graph::detail {
namespace {

struct DescriptorClass {
  using Busy = std::pair<int, int>;  // (last, texture id), soonest-ending on top
  std::priority_queue<Busy, std::vector<Busy>, std::greater<>> busy;
  std::priority_queue<int, std::vector<int>, std::greater<>> idle;  // lowest id on top
};

// Sides are at most 16384 (15 bits each), formats and view classes fit in 9 bits, declared
// levels in 4 (at most 15) and layers less one in 11 (at most 2048). A depth or stencil format
// is a class of its own under both strategies.
uint64_t classKey(const PlanResource& r, AliasStrategy alias) {
  const uint32_t bits = viewClassBits(r.format);
  const uint64_t format =
      alias == AliasStrategy::viewClass && bits != 0 ? bits : 0x100u | uint32_t(r.format);
  return uint64_t(r.mips) << 62 | uint64_t(r.layers - 1) << 43 | uint64_t(r.levels) << 39 |
         format << 30 | uint64_t(uint32_t(r.width)) << 15 | uint64_t(uint32_t(r.height));
}

// A full mip chain for `mips`, else the declared levels, times the layers: each level and layer
// counted once.
uint64_t textureBytes(const PlanResource& r) {
  const uint64_t history = r.history ? 2 : 1;
  if (!r.mips && r.levels == 1 && r.layers == 1)  // the common case
    return history * uint64_t(r.width) * uint64_t(r.height) * bytesPerPixel(r.format);
  uint64_t bytes = 0;
  int level = 0;
  for (int w = r.width, h = r.height;; w = std::max(1, w / 2), h = std::max(1, h / 2)) {
    bytes += uint64_t(w) * uint64_t(h) * bytesPerPixel(r.format);
    if (r.mips ? (w == 1 && h == 1) : ++level >= r.levels) break;
  }
  return history * bytes * uint64_t(r.layers);
}

// The live non-imported resources in order of first use, ties in index order: a counting sort
// on `first` (a pass index), which is stable.
std::vector<int> sweepOrder(const Plan& plan) {
  std::vector<int> start(plan.passes.size() + 1, 0);
  // A level or layer is placed with its texture (placeLeaves), not on its own.
  auto allocated = [](const PlanResource& res) {
    return !res.culled && !res.imported && res.parent < 0;
  };
  for (const PlanResource& res : plan.resources)
    if (allocated(res)) ++start[size_t(res.first) + 1];
  for (size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  std::vector<int> sweep(size_t(start.back()));
  for (int r = 0; r < int(plan.resources.size()); ++r)
    if (allocated(plan.resources[r])) sweep[size_t(start[size_t(plan.resources[r].first)]++)] = r;
  return sweep;
}

}  // namespace

void allocatePhysical(Plan& plan) {
  const std::vector<int> sweep = sweepOrder(plan);

  std::unordered_map<uint64_t, DescriptorClass> classes;
  auto create = [&](const PlanResource& res, uint64_t bytes) {
    PhysicalTexture& tex = plan.physical.emplace_back();
    tex.id = int(plan.physical.size()) - 1;
    tex.format = res.format;
    tex.width = res.width;
    tex.height = res.height;
    tex.history = res.history;
    tex.mips = res.mips;
    tex.levels = res.levels;
    tex.layers = res.layers;
    tex.bytes = bytes;
    return tex.id;
  };

  // Bytes alive at each pass, as a difference array over the inclusive lifetimes.
  std::vector<int64_t> live(plan.passes.size() + 1, 0);
  for (int r : sweep) {
    PlanResource& res = plan.resources[r];
    const uint64_t bytes = textureBytes(res);
    plan.unaliasedBytes += bytes;
    live[size_t(res.first)] += int64_t(bytes);
    live[size_t(res.last) + 1] -= int64_t(bytes);
    int id;
    if (res.history) {
      id = create(res, bytes);
    } else {
      DescriptorClass& cls = classes[classKey(res, plan.alias)];
      while (!cls.busy.empty() && cls.busy.top().first < res.first) {
        cls.idle.push(cls.busy.top().second);
        cls.busy.pop();
      }
      if (cls.idle.empty()) {
        id = create(res, bytes);
      } else {
        id = cls.idle.top();
        cls.idle.pop();
      }
      cls.busy.emplace(res.last, id);
    }
    res.physical = id;
  }

  int64_t alive = 0;
  for (int64_t delta : live) {
    alive += delta;
    plan.peakLiveBytes = std::max(plan.peakLiveBytes, uint64_t(alive));
  }

  // Each texture's residents, by first use: counted first so that each list is allocated once.
  std::vector<int> residents(plan.physical.size(), 0);
  for (int r : sweep) ++residents[size_t(plan.resources[r].physical)];
  for (PhysicalTexture& tex : plan.physical) {
    tex.resources.reserve(size_t(residents[size_t(tex.id)]));
    plan.physicalBytes += tex.bytes;
  }
  for (int r : sweep) {
    PhysicalTexture& tex = plan.physical[size_t(plan.resources[r].physical)];
    tex.resources.push_back(r);
    // A handful of formats per class at most, so a linear look-up; nothing is allocated for a
    // texture of one format, the common case.
    const Format f = plan.resources[r].format;
    if (f != tex.format && std::find(tex.views.begin(), tex.views.end(), f) == tex.views.end())
      tex.views.push_back(f);
  }
}

}  // namespace fx::graph::detail
