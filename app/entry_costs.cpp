#include "app/entry_costs.h"

#include <cstdio>

#include "engine/effect/pass_uniforms.h"

namespace fx::viewer {
namespace {

std::string valueText(const effect::ParamDesc& d, const effect::ParamValue& v) {
  if (d.type == effect::ParamType::enum_) {
    const int i = int(v.v[0]);
    return i >= 0 && i < int(d.choices.size()) ? d.choices[size_t(i)] : "?";
  }
  if (d.type == effect::ParamType::bool_) return v.v[0] != 0.0 ? "on" : "off";
  char buf[32];
  std::snprintf(buf, sizeof buf, d.type == effect::ParamType::int_ ? "%.0f" : "%g", v.v[0]);
  return buf;
}

// The instance a fused member pass belongs to: pass names are "INSTANCE/PASS".
std::string instanceOfPassName(const std::string& pass) { return pass.substr(0, pass.find('/')); }

// The instances one prepared pass runs for: a fused pass's members, else its program's.
std::vector<std::string> instancesOf(const effect::ExpandedChain& chain,
                                     const graph::PlanPass& pp) {
  std::vector<std::string> out;
  if (pp.fused.size() > 1) {
    for (const std::string& member : pp.fused) {
      const std::string i = instanceOfPassName(member);
      if (out.empty() || out.back() != i) out.push_back(i);
    }
  } else if (const effect::PassProgram* prog = chain.programOf(pp.declIndex)) {
    out.push_back(prog->instance);
  }
  return out;
}

std::string joined(const std::vector<std::string>& names, const char* sep) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : sep) + n;
  return s;
}

}  // namespace

std::string qualitySummary(ChainModel& model, int index) {
  const effect::EffectDesc* desc = model.effectOf(index);
  if (!desc) return "";
  std::vector<std::string> parts;
  for (const effect::ParamDesc& p : desc->params) {
    if (!p.quality) continue;
    if (const effect::ParamValue* v = model.param(index, p.name))
      parts.push_back(p.name + " " + valueText(p, *v));
  }
  return joined(parts, ", ");
}

std::vector<EntryCost> entryCosts(ChainModel& model, const effect::ExpandedChain& chain,
                                  const gl::Executor& executor, const TimingHistory& timing) {
  // The entry index of every instance name, as the expansion names them.
  std::map<std::string, int> entryOf;
  effect::InstanceNamer names;
  for (int i = 0; i < model.size(); ++i) {
    const effect::ChainEntry& e = model.chain().entries[size_t(i)];
    if (e.enabled) entryOf[names.next(e.name.empty() ? e.effect : e.name)] = i;
  }
  std::vector<EntryCost> rows;
  for (size_t k = 0; k < executor.passes().size(); ++k) {
    const graph::PlanPass& pp = executor.planPass(k);
    std::vector<std::string> instances = instancesOf(chain, pp);
    // Consecutive passes of the same entry (or entries) add up in one row.
    if (rows.empty() || rows.back().instances != instances || instances.empty()) {
      EntryCost row;
      row.instances = instances;
      row.label = instances.empty()
                      ? executor.passes()[k].name
                      : joined(instances, " + ") + (pp.fused.size() > 1 ? " (fused)" : "");
      std::vector<std::string> quality;
      for (const std::string& i : instances) {
        auto it = entryOf.find(i);
        const std::string q = it == entryOf.end() ? "" : qualitySummary(model, it->second);
        if (!q.empty()) quality.push_back(instances.size() > 1 ? i + ": " + q : q);
      }
      row.quality = joined(quality, "; ");
      rows.push_back(row);
    }
    rows.back().ms += timing.passAverage(executor.passes()[k].name);
    ++rows.back().passes;
  }
  return rows;
}

}  // namespace fx::viewer
