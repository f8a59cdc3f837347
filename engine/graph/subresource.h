// Subresources: the mip levels and array layers of one texture, addressed as resources
// (docs/graph-format.md, "Mip levels and array layers").
//
// A resource that declares `levels` (mip levels) or `layers` (array layers) above 1 is one
// texture whose leaves are resources of their own: `pyramid.mip[2]`, `shadow.layer[1]`, and with
// both `atlas.layer[1].mip[2]`. Each leaf has its own versions, ordering and culling; the texture
// is allocated once and its lifetime spans all of its leaves.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "engine/core/error_ids.h"
#include "engine/graph/graph.h"

namespace fx::graph {

// A leaf's name split: `base.mip[2]` is {base, -1, 2}, `base.layer[1].mip[0]` is {base, 1, 0}.
struct SubresourceName {
  std::string_view base;
  int layer = -1;  // -1: not written (a texture without layers)
  int mip = -1;    // -1: not written (a texture without levels)
};

// Splits a name that ends in `.mip[k]`, `.layer[j]` or `.layer[j].mip[k]` (decimal indices,
// without sign or leading zeros); nullopt for any other name.
[[nodiscard]] std::optional<SubresourceName> parseSubresourceName(std::string_view name);

// The leaf's name for a texture of `levels` mip levels and `layers` array layers: the parts
// whose count is above 1 are written, layer first.
[[nodiscard]] std::string subresourceName(std::string_view base, int levels, int layers, int layer,
                                          int mip);

// Why a name split as `leaf` names no leaf of a texture that declares `levels` and `layers`
// (an error id and the end of a message, "'x' declares no mip levels; ..."); nullopt when it
// names one. `base` is the texture's name as quoted in messages.
struct LeafProblem {
  ErrorId id;
  std::string text;
};
[[nodiscard]] std::optional<LeafProblem> leafProblem(const SubresourceName& leaf, int levels,
                                                     int layers);

// Whether the compiler gives `r` leaves: levels or layers above 1, counts in range, and neither
// imported, history nor mipmapped (the compiler reports those).
[[nodiscard]] bool hasLeaves(const ResourceDesc& r);

// The ResourceId that compile() gives the leaf `name` of a texture of `g`, for those that join
// by id before compiling (effect::linkChain): the leaves follow Graph::resources, texture by
// texture in declaration order, each layer-major. Invalid when `name` is no leaf of `g`.
[[nodiscard]] ResourceId leafResourceId(const Graph& g, std::string_view name);

// Mip levels of a full chain for a width x height texture: down to 1x1, floor and at least 1.
[[nodiscard]] int fullMipLevels(int width, int height);

// The largest layer count a texture may declare: GL 4.5's minimum GL_MAX_ARRAY_TEXTURE_LAYERS.
inline constexpr int kMaxTextureLayers = 2048;
// The largest level count: a full chain of a 16384 side.
inline constexpr int kMaxTextureLevels = 15;

}  // namespace fx::graph
