// Phase 6, alias: place live virtual resources on physical textures.
//
// Two resources may share a texture when their descriptors are equal (format, resolved width and
// height, mip chain or not) and their lifetimes are disjoint: last_a < first_b, strictly, because a
// pass never reads and writes one texture. Within each descriptor class this is interval-graph
// colouring, and the greedy sweep by first use is optimal: walk the resources in order of `first`,
// free every texture whose resident ended before this one starts, and reuse the free texture with
// the lowest id, or create one. The number of textures equals the largest number of lifetimes that
// overlap at one pass, so a chain of full-screen effects ping-pongs between 2 textures.
//
// Imported resources are never allocated. History resources get a texture each, never shared,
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

uint64_t descriptorKey(const PlanResource& r) {
  return uint64_t(r.mips) << 62 | uint64_t(r.format) << 40 | uint64_t(uint32_t(r.width)) << 20 |
         uint64_t(uint32_t(r.height));
}

uint64_t textureBytes(const PlanResource& r) {
  uint64_t bytes = 0;
  for (int w = r.width, h = r.height;; w = std::max(1, w / 2), h = std::max(1, h / 2)) {
    bytes += uint64_t(w) * uint64_t(h) * bytesPerPixel(r.format);
    if (!r.mips || (w == 1 && h == 1)) break;
  }
  return r.history ? 2 * bytes : bytes;
}

}  // namespace

void allocatePhysical(Plan& plan) {
  std::vector<int> sweep;
  sweep.reserve(plan.resources.size());
  for (int r = 0; r < int(plan.resources.size()); ++r) {
    const PlanResource& res = plan.resources[r];
    if (!res.culled && !res.imported) sweep.push_back(r);
  }
  std::sort(sweep.begin(), sweep.end(), [&](int a, int b) {
    const PlanResource &ra = plan.resources[a], &rb = plan.resources[b];
    return ra.first != rb.first ? ra.first < rb.first : a < b;
  });

  std::unordered_map<uint64_t, DescriptorClass> classes;
  auto create = [&](const PlanResource& res) {
    PhysicalTexture tex;
    tex.id = int(plan.physical.size());
    tex.format = res.format;
    tex.width = res.width;
    tex.height = res.height;
    tex.history = res.history;
    tex.mips = res.mips;
    tex.bytes = textureBytes(res);
    plan.physical.push_back(std::move(tex));
    return plan.physical.back().id;
  };

  for (int r : sweep) {
    PlanResource& res = plan.resources[r];
    plan.unaliasedBytes += textureBytes(res);
    int id;
    if (res.history) {
      id = create(res);
    } else {
      DescriptorClass& cls = classes[descriptorKey(res)];
      while (!cls.busy.empty() && cls.busy.top().first < res.first) {
        cls.idle.push(cls.busy.top().second);
        cls.busy.pop();
      }
      if (cls.idle.empty()) {
        id = create(res);
      } else {
        id = cls.idle.top();
        cls.idle.pop();
      }
      cls.busy.emplace(res.last, id);
    }
    res.physical = id;
    plan.physical[id].resources.push_back(r);
  }
  for (const PhysicalTexture& tex : plan.physical) plan.physicalBytes += tex.bytes;
}

}  // namespace fx::graph::detail
