// Plan look-ups by name and version helpers. Linear: plans are small, and names are not unique
// keys in the hot path.
#include "engine/graph/plan.h"

#include <algorithm>

namespace fx::graph {

std::string_view versionHowName(PlanVersion::How how) {
  switch (how) {
    case PlanVersion::How::incoming: return "incoming";
    case PlanVersion::How::write: return "write";
    case PlanVersion::How::modify: return "modify";
  }
  return "?";
}

std::string_view aliasStrategyName(AliasStrategy s) {
  return s == AliasStrategy::descriptor ? "descriptor" : "view-class";
}

std::optional<AliasStrategy> parseAliasStrategy(std::string_view name) {
  if (name == "descriptor") return AliasStrategy::descriptor;
  if (name == "view-class") return AliasStrategy::viewClass;
  return std::nullopt;
}

std::string versionLabel(const std::string& name, size_t versions, int v) {
  return versions > 1 && v >= 0 ? name + "@" + std::to_string(v) : name;
}

int versionMadeBy(const Plan& plan, int r, int i) {
  const std::vector<PlanVersion>& versions = plan.resources[size_t(r)].versions;
  for (size_t v = 0; v < versions.size(); ++v)
    if (versions[v].writer == i) return int(v);
  return 0;
}

int Plan::findResource(const std::string& name) const {
  for (int i = 0; i < int(resources.size()); ++i)
    if (resources[i].name == name) return i;
  return -1;
}

int Plan::findPass(const std::string& name) const {
  for (int i = 0; i < int(passes.size()); ++i)
    if (passes[i].name == name) return i;
  return -1;
}

int Plan::versionReadBy(int r, int pass) const {
  if (r < 0 || r >= int(resources.size())) return -1;
  const std::vector<PlanVersion>& versions = resources[size_t(r)].versions;
  for (size_t v = 0; v < versions.size(); ++v) {
    const std::vector<int>& readers = versions[v].readers;
    if (std::binary_search(readers.begin(), readers.end(), pass)) return int(v);
    if (v > 0 && versions[v].writer == pass && versions[v].how == PlanVersion::How::modify)
      return int(v) - 1;
  }
  return -1;
}

}  // namespace fx::graph
