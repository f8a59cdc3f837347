#include "engine/effect/chain_levels.h"

#include <algorithm>
#include <map>

#include "engine/effect/chain_annotate.h"
#include "engine/graph/subresource.h"

namespace fx::effect {
namespace {

// Why `names` cannot be packed, or "" when they can.
std::string unpackable(const ExpandedChain& chain, const graph::Plan& plan,
                       const std::vector<std::string>& names, const std::string& texture) {
  if (names.size() < 2 || names.size() > size_t(graph::kMaxTextureLevels))
    return "a texture of levels has 2 to " + std::to_string(graph::kMaxTextureLevels);
  for (const graph::ResourceDesc& r : chain.graph.resources)
    if (r.name == texture) return "'" + texture + "' is already a resource";
  const int first = plan.findResource(names[0]);
  if (first < 0) return "'" + names[0] + "' is not a resource of the plan";
  const graph::PlanResource& base = plan.resources[size_t(first)];
  for (size_t k = 0; k < names.size(); ++k) {
    const int r = plan.findResource(names[k]);
    if (r < 0) return "'" + names[k] + "' is not a resource of the plan";
    const graph::PlanResource& res = plan.resources[size_t(r)];
    if (res.imported || res.history || res.mips || res.parent >= 0 || res.childCount() > 0)
      return "'" + names[k] + "' is imported, history, mipmapped or a texture of levels";
    if (res.format != base.format) return "'" + names[k] + "' has another format";
    if (res.width != std::max(1, base.width >> k) || res.height != std::max(1, base.height >> k))
      return "'" + names[k] + "' is not level " + std::to_string(k) + " of '" + names[0] + "'";
  }
  return "";
}

}  // namespace

Status packLevels(ExpandedChain& chain, const graph::Plan& plan,
                  const std::vector<std::string>& names, const std::string& texture) {
  if (std::string why = unpackable(chain, plan, names, texture); !why.empty())
    return makeError(ErrorId::expand_link_internal, {chain.graph.file, 0, 0},
                     "cannot pack " + std::to_string(names.size()) + " resources into '" + texture +
                         "': " + why);
  const int levels = int(names.size());
  std::map<std::string, std::string> rename;
  for (int k = 0; k < levels; ++k)
    rename[names[size_t(k)]] = graph::subresourceName(texture, levels, 1, 0, k);
  auto renamed = [&](std::string& name) {
    if (auto it = rename.find(name); it != rename.end()) name = it->second;
  };

  graph::Graph& g = chain.graph;
  std::vector<graph::ResourceDesc> resources;
  for (graph::ResourceDesc& r : g.resources) {
    if (r.name == names[0]) {
      graph::ResourceDesc tex = r;
      tex.name = texture;
      tex.levels = levels;
      resources.push_back(std::move(tex));
    } else if (!rename.count(r.name)) {
      resources.push_back(std::move(r));
    }
  }
  g.resources = std::move(resources);
  for (graph::ResourceDesc& r : g.resources)
    if (r.size.mode == graph::SizeSpec::Mode::relative) renamed(r.size.relativeTo);
  for (graph::PassDesc& p : g.passes)
    for (auto* list : {&p.reads, &p.writes, &p.modifies})
      for (std::string& name : *list) renamed(name);
  for (std::string& name : g.outputs) renamed(name);
  for (PassProgram& prog : chain.programs) {
    renamed(prog.output);
    for (SamplerBinding& b : prog.samplers) renamed(b.resource);
  }
  return linkChain(chain);
}

}  // namespace fx::effect
