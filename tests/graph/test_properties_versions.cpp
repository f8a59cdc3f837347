// Property tests for versions (docs/compiler.md, "Versions"): seeded random graphs in which
// passes modify resources and imports, each plan checked against a brute-force simulation of the
// declaration-order rule written independently of the compiler.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "tests/graph/graph_builder.h"

using namespace fx::graph;

namespace {

// Passes in declaration order; each reads resources that exist by then, writes new ones, and
// sometimes modifies an existing one or an import (scene.color, output) in place.
Graph randomVersionedGraph(uint32_t seed) {
  std::mt19937 rng(seed);
  auto pick = [&](int n) { return int(rng() % uint32_t(n)); };
  Graph g;
  for (const ResourceDesc& r : importedDefaults()) g.resources.push_back(r);
  std::vector<std::string> existing{kSceneColor, kSceneDepth};
  const int passCount = 2 + pick(30);
  int made = 0;
  bool outputWritten = false;
  for (int p = 0; p < passCount; ++p) {
    PassDesc pass;
    pass.name = "p" + std::to_string(p);
    auto has = [&](const std::string& name) {
      for (const auto* list : {&pass.reads, &pass.writes, &pass.modifies})
        if (std::count(list->begin(), list->end(), name)) return true;
      return false;
    };
    for (int i = pick(3); i > 0; --i) {
      const int n = int(existing.size());
      const std::string& name = existing[size_t(pick(3) ? std::max(0, n - 1 - pick(4)) : pick(n))];
      if (!has(name)) pass.reads.push_back(name);
    }
    if (pick(3) == 0) {
      const std::string& name = existing[size_t(pick(int(existing.size())))];
      if (!has(name)) pass.modifies.push_back(name);
    }
    if (!outputWritten && pick(8) == 0) {
      pass.writes.push_back(kOutput);  // the one writer of output; later passes may modify it
      existing.push_back(kOutput);
      outputWritten = true;
    } else if (pass.modifies.empty() || pick(2)) {
      ResourceDesc r;
      r.name = "r" + std::to_string(made++);
      r.format = pick(2) ? Format::rgba16f : Format::r16f;
      g.resources.push_back(r);
      pass.writes.push_back(r.name);
      existing.push_back(r.name);
    }
    pass.sideEffect = pick(12) == 0;
    g.passes.push_back(std::move(pass));
  }
  if (outputWritten) g.outputs.push_back(kOutput);
  for (int i = pick(3); i > 0 && made > 0; --i) {
    const std::string name = "r" + std::to_string(pick(made));
    if (!std::count(g.outputs.begin(), g.outputs.end(), name)) g.outputs.push_back(name);
  }
  return g;
}

// The rule simulated in declaration order: per resource, the pass whose version is current
// (-1: an import's incoming contents).
struct Simulation {
  std::vector<std::map<std::string, int>> readFrom;   // per pass: resource -> maker it reads
  std::vector<std::map<std::string, int>> versionOf;  // per pass: resource -> version it reads
  std::map<std::string, std::vector<int>> makers;     // resource -> maker of each version
  std::vector<std::vector<int>> before;               // before[b]: passes that must precede b

  explicit Simulation(const Graph& g) {
    const int n = int(g.passes.size());
    readFrom.resize(size_t(n));
    versionOf.resize(size_t(n));
    before.resize(size_t(n));
    std::set<std::string> imported;
    for (const ResourceDesc& r : g.resources)
      if (r.imported) {
        imported.insert(r.name);
        makers[r.name] = {-1};
      }
    std::map<std::string, std::vector<int>> readersOfCurrent;
    for (int p = 0; p < n; ++p) {
      const PassDesc& pass = g.passes[size_t(p)];
      auto see = [&](const std::string& r, bool read) {
        const int v = int(makers[r].size()) - 1;
        readFrom[size_t(p)][r] = makers[r].back();
        if (read) versionOf[size_t(p)][r] = v;  // a modifier makes the next version itself
        if (makers[r].back() >= 0) before[size_t(p)].push_back(makers[r].back());
      };
      auto replace = [&](const std::string& r) {
        for (int reader : readersOfCurrent[r]) before[size_t(p)].push_back(reader);
        readersOfCurrent[r].clear();
        makers[r].push_back(p);
      };
      for (const std::string& r : pass.reads) {
        see(r, true);
        readersOfCurrent[r].push_back(p);
      }
      for (const std::string& r : pass.modifies) {
        see(r, false);
        replace(r);
      }
      for (const std::string& r : pass.writes) {
        if (imported.count(r)) {
          if (makers[r].back() >= 0) before[size_t(p)].push_back(makers[r].back());
          replace(r);
        } else {
          makers[r] = {p};
        }
      }
    }
  }
};

void checkVersionedPlan(const Graph& g, const Plan& plan) {
  const Simulation sim(g);
  const int n = int(g.passes.size());
  std::vector<int> position(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) position[size_t(plan.passes[size_t(i)].declIndex)] = i;

  // Order: the lowest declaration index whose predecessors all ran, every time.
  std::vector<char> done(size_t(n), 0);
  std::vector<int> reference;
  for (int step = 0; step < n; ++step)
    for (int p = 0; p < n; ++p) {
      if (done[size_t(p)]) continue;
      const auto& pre = sim.before[size_t(p)];
      if (std::all_of(pre.begin(), pre.end(), [&](int q) { return done[size_t(q)] != 0; })) {
        done[size_t(p)] = 1;
        reference.push_back(p);
        break;
      }
    }
  std::vector<int> order;
  for (const PlanPass& p : plan.passes) order.push_back(p.declIndex);
  CHECK(order == reference);

  // Every read of a version runs after its maker and before the maker of the next version.
  for (int p = 0; p < n; ++p)
    for (const auto& [r, v] : sim.versionOf[size_t(p)]) {
      const std::vector<int>& makers = sim.makers.at(r);
      if (makers[size_t(v)] >= 0) CHECK(position[size_t(makers[size_t(v)])] < position[size_t(p)]);
      if (size_t(v) + 1 < makers.size())
        CHECK(position[size_t(p)] < position[size_t(makers[size_t(v) + 1])]);
      const int ri = plan.findResource(r);
      if (!plan.resources[size_t(ri)].versions.empty())
        CHECK(plan.versionReadBy(ri, position[size_t(p)]) == v);
    }

  // Culling: live exactly when the pass reaches an output's last maker or a side effect.
  std::vector<char> live(size_t(n), 0);
  std::vector<int> work;
  auto keep = [&](int p) {
    if (p >= 0 && !live[size_t(p)]) live[size_t(p)] = 1, work.push_back(p);
  };
  for (const std::string& o : g.outputs) keep(sim.makers.at(o).back());
  for (int p = 0; p < n; ++p)
    if (g.passes[size_t(p)].sideEffect) keep(p);
  while (!work.empty()) {
    const int p = work.back();
    work.pop_back();
    for (const auto& [r, from] : sim.readFrom[size_t(p)]) keep(from);
  }
  for (int p = 0; p < n; ++p)
    CHECK(plan.passes[size_t(position[size_t(p)])].culled == !live[size_t(p)]);

  // Storage: residents of one texture have disjoint spans of live use over all their versions.
  int lastLive = -1;
  for (int i = 0; i < n; ++i)
    if (!plan.passes[size_t(i)].culled) lastLive = i;
  auto span = [&](const std::string& name) {
    int first = -1, last = -1;
    for (int p = 0; p < n; ++p) {
      const PassDesc& pass = g.passes[size_t(p)];
      bool uses = false;
      for (const auto* list : {&pass.reads, &pass.writes, &pass.modifies})
        uses |= std::count(list->begin(), list->end(), name) > 0;
      if (!uses || !live[size_t(p)]) continue;
      const int i = position[size_t(p)];
      first = first < 0 ? i : std::min(first, i);
      last = std::max(last, i);
    }
    if (std::count(g.outputs.begin(), g.outputs.end(), name)) last = lastLive;
    return std::pair{first, last};
  };
  for (const PhysicalTexture& t : plan.physical)
    for (size_t a = 0; a < t.resources.size(); ++a)
      for (size_t b = a + 1; b < t.resources.size(); ++b) {
        const auto sa = span(plan.resources[size_t(t.resources[a])].name);
        const auto sb = span(plan.resources[size_t(t.resources[b])].name);
        CHECK((sa.second < sb.first || sb.second < sa.first));
      }
  CHECK(plan.physicalBytes <= plan.unaliasedBytes);
}

}  // namespace

TEST_CASE("properties: 2000 random graphs with versions") {
  int modified = 0, incoming = 0, culledModifiers = 0, shared = 0;
  for (uint32_t seed = 1; seed <= 2000; ++seed) {
    CAPTURE(seed);
    const Graph g = randomVersionedGraph(seed);
    auto r = compile(g);
    if (!r.ok()) FAIL(fx::formatErrors(r.errors()));
    checkVersionedPlan(g, r.value());
    for (const PlanPass& p : r.value().passes) {
      modified += !p.modifies.empty();
      culledModifiers += !p.modifies.empty() && p.culled;
    }
    for (const PlanResource& res : r.value().resources)
      incoming += !res.versions.empty() && res.versions[0].how == PlanVersion::How::incoming &&
                  !res.versions[0].readers.empty();
    for (const PhysicalTexture& t : r.value().physical) shared += t.resources.size() > 1;
  }
  MESSAGE("modifiers ", modified, " (culled ", culledModifiers, "), incoming reads ", incoming,
          ", shared textures ", shared);
  // The generator must exercise what the checks are about.
  CHECK(modified > 3000);
  CHECK(culledModifiers > 300);
  CHECK(incoming > 300);
  CHECK(shared > 500);
}
