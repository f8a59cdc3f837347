#include "engine/effect/chain_fuse.h"

#include <algorithm>
#include <map>
#include <regex>

namespace fx::effect {
namespace {

bool isFloatFormat(graph::Format f) {
  switch (f) {
    case graph::Format::rgba16f:
    case graph::Format::rgba32f:
    case graph::Format::r16f:
    case graph::Format::rg16f:
    case graph::Format::r32f:
    case graph::Format::rg32f:
    case graph::Format::r11g11b10f: return true;
    default: return false;
  }
}

// A direct texture call on the sampler (texture(src, ...), texelFetch(src, ...), ...) reads it
// somewhere the fused value cannot stand in for.
bool readsDirectly(const PassProgram& p, const std::string& sampler) {
  const std::regex call("\\b(texture\\w*|texelFetch\\w*)\\s*\\(\\s*" + sampler + "\\b");
  return std::regex_search(p.source.text, call);
}

struct Names {
  std::map<std::string, int> passOf;       // graph pass name -> index
  std::map<std::string, int> readers;      // resource -> how many passes read it
  std::map<std::string, size_t> resource;  // resource -> index in graph.resources
};

Names index(const ExpandedChain& chain) {
  Names n;
  for (size_t i = 0; i < chain.graph.passes.size(); ++i) {
    const graph::PassDesc& p = chain.graph.passes[i];
    n.passOf[p.name] = int(i);
    for (const std::string& r : p.reads) ++n.readers[r];
  }
  for (size_t i = 0; i < chain.graph.resources.size(); ++i)
    n.resource[chain.graph.resources[i].name] = i;
  return n;
}

// Why `f` cannot join `h`, the program before it; "" when it can. `*input` gets the sampler
// through which f reads h.
std::string blocker(const ExpandedChain& chain, const Names& n, const PassProgram& h,
                    const PassProgram& f, std::string* input) {
  const SamplerBinding* in = nullptr;
  for (const SamplerBinding& b : f.samplers) {
    if (b.history) return "it reads a history input";
    if (b.resource == h.output) in = &b;
  }
  if (!in) return "it does not read the pass before it";
  if (h.region.valid() || h.composite || f.region.valid() || f.composite)
    return "a masked or area entry is a fusion barrier";
  if (f.iterations != 1 || f.mode != h.mode) return "it runs differently from the pass before it";
  auto r = n.resource.find(h.output);
  if (r == n.resource.end()) return "the pass before it writes an import";
  const graph::ResourceDesc& mid = chain.graph.resources[r->second];
  if (mid.history || mid.imported || mid.mips || n.readers.at(h.output) != 1 ||
      std::find(chain.graph.outputs.begin(), chain.graph.outputs.end(), mid.name) !=
          chain.graph.outputs.end())
    return "'" + h.output + "' is read by more than this pass";
  if (!isFloatFormat(mid.format))
    return "'" + h.output + "' is " + std::string(graph::formatName(mid.format)) +
           ", a fixed-point intermediate that is part of the effect's meaning";
  if (auto o = n.resource.find(f.output); o != n.resource.end()) {
    const graph::SizeSpec& s = chain.graph.resources[o->second].size;
    const bool sameSize = s.mode == graph::SizeSpec::Mode::relative
                              ? s.relativeTo == h.output && s.scaleX == 1.0 && s.scaleY == 1.0
                              : s.mode == mid.size.mode && s.scaleX == mid.size.scaleX &&
                                    s.scaleY == mid.size.scaleY && s.width == mid.size.width &&
                                    s.height == mid.size.height;
    if (!sameSize) return "its output is not the size of its input";
  } else if (mid.size.mode != graph::SizeSpec::Mode::viewport || mid.size.scaleX != 1.0 ||
             mid.size.scaleY != 1.0) {
    return "its output is not the size of its input";
  }
  if (readsDirectly(f, in->sampler))
    return "it reads '" + in->sampler + "' with a texture function, not fx_fetch or fx_sample";
  *input = in->sampler;
  return "";
}

// Replaces the group's passes, programs and intermediate resources by one fused pass.
void fuseGroup(ExpandedChain& chain, const std::vector<int>& members,
               const std::vector<std::string>& inputs, std::vector<bool>& erase) {
  std::vector<const PassProgram*> progs;
  for (int m : members) progs.push_back(&chain.programs[size_t(m)]);
  PassProgram fused = fusedProgram(progs, inputs);
  const Names n = index(chain);
  graph::PassDesc& head = chain.graph.passes[size_t(n.passOf.at(progs[0]->pass))];
  std::vector<std::string> intermediates, reads;
  for (size_t k = 0; k + 1 < progs.size(); ++k) intermediates.push_back(progs[k]->output);
  std::vector<std::string> instances;
  for (const PassProgram* p : progs) {
    const graph::PassDesc& gp = chain.graph.passes[size_t(n.passOf.at(p->pass))];
    for (const std::string& r : gp.reads)
      if (std::find(intermediates.begin(), intermediates.end(), r) == intermediates.end() &&
          std::find(reads.begin(), reads.end(), r) == reads.end())
        reads.push_back(r);
    head.fused.push_back(p->pass);
    instances.push_back(p->instance);
  }
  const std::string lastOutput = progs.back()->output;
  head.name = fused.pass;
  head.effect.clear();
  for (const std::string& i : instances) head.effect += (head.effect.empty() ? "" : "+") + i;
  head.reads = reads;
  head.writes = {lastOutput};
  // The fused pass writes the last member's resource at the head's size.
  if (auto r = n.resource.find(lastOutput); r != n.resource.end())
    chain.graph.resources[r->second].size =
        chain.graph.resources[n.resource.at(progs[0]->output)].size;
  for (size_t k = 1; k < members.size(); ++k) {
    erase[size_t(members[k])] = true;
    chain.graph.passes[size_t(n.passOf.at(progs[k]->pass))].name.clear();
  }
  for (const std::string& r : intermediates) chain.graph.resources[n.resource.at(r)].name.clear();
  chain.programs[size_t(members[0])] = std::move(fused);
}

}  // namespace

void fusePointwise(ExpandedChain& chain, const PointwiseTest& pointwise, bool enabled) {
  const Names n = index(chain);
  // Runs of program indices, each member reading the one before it through inputs[k].
  std::vector<std::vector<int>> runs;
  std::vector<std::vector<std::string>> inputs;
  for (size_t f = 0; f < chain.programs.size(); ++f) {
    const PassProgram& prog = chain.programs[f];
    const bool candidate = f > 0 && pointwise(prog);
    std::string input, why = enabled ? "" : "fusion is off (--no-fuse or \"fuse\": false)";
    if (candidate && why.empty()) why = blocker(chain, n, chain.programs[f - 1], prog, &input);
    if (candidate && why.empty()) {
      if (runs.empty() || runs.back().back() != int(f) - 1) {
        runs.push_back({int(f) - 1});
        inputs.push_back({""});
      }
      runs.back().push_back(int(f));
      inputs.back().push_back(input);
    } else if (candidate) {
      chain.graph.passes[size_t(n.passOf.at(prog.pass))].fuseNote = "not fused: " + why;
    }
  }
  std::vector<bool> erase(chain.programs.size(), false);
  for (size_t r = 0; r < runs.size(); ++r) fuseGroup(chain, runs[r], inputs[r], erase);
  std::vector<PassProgram> kept;
  for (size_t i = 0; i < chain.programs.size(); ++i)
    if (!erase[i]) kept.push_back(std::move(chain.programs[i]));
  chain.programs = std::move(kept);
  auto unnamed = [](const auto& x) { return x.name.empty(); };
  auto& passes = chain.graph.passes;
  passes.erase(std::remove_if(passes.begin(), passes.end(), unnamed), passes.end());
  auto& resources = chain.graph.resources;
  resources.erase(std::remove_if(resources.begin(), resources.end(), unnamed), resources.end());
}

}  // namespace fx::effect
