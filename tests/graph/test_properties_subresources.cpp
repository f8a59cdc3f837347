// Property tests for subresources (docs/compiler.md, "Subresources"): seeded random graphs with
// textures of mip levels and array layers, each plan compared with the plan of the same graph
// flattened by hand, every level a plain resource of its own size, and its storage and bytes
// checked against references written independently of the compiler.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "engine/graph/subresource.h"
#include "tests/graph/graph_builder.h"

using namespace fx::graph;
using fx::graph::test::resource;

namespace {

struct Texture {
  std::string name;
  int levels = 1, layers = 1;
  std::vector<std::string> leaves;  // layer-major, as the compiler numbers them
};

struct Random {
  Graph graph;
  std::vector<Texture> textures;
};

// Passes in declaration order. Each writes one unwritten leaf (often from the level above it),
// a plain resource, or a texture whole; reads written leaves, whole textures whose leaves are
// all written and plain resources; and sometimes modifies a written leaf in place.
Random randomSubresourceGraph(uint32_t seed) {
  std::mt19937 rng(seed);
  auto pick = [&](int n) { return int(rng() % uint32_t(n)); };
  Random out;
  Graph& g = out.graph;
  g.viewportWidth = 16 + pick(300);
  g.viewportHeight = 16 + pick(300);
  for (const ResourceDesc& r : importedDefaults()) g.resources.push_back(r);
  for (int t = 1 + pick(3); t > 0; --t) {
    Texture tex;
    tex.name = "t" + std::to_string(t);
    tex.levels = 1 + pick(4);
    tex.layers = tex.levels > 1 && pick(3) ? 1 : 2 + pick(2);
    for (int j = 0; j < tex.layers; ++j)
      for (int k = 0; k < tex.levels; ++k)
        tex.leaves.push_back(subresourceName(tex.name, tex.levels, tex.layers, j, k));
    ResourceDesc r;
    r.name = tex.name;
    r.format = pick(2) ? Format::rgba16f : Format::rgba8;
    r.size.scaleX = r.size.scaleY = pick(2) ? 0.5 : 1.0;
    r.levels = tex.levels;
    r.layers = tex.layers;
    g.resources.push_back(r);
    out.textures.push_back(tex);
  }
  std::set<std::string> written;
  std::vector<std::string> readable{kSceneColor};
  int plain = 0;
  const int passCount = 2 + pick(25);
  for (int p = 0; p < passCount; ++p) {
    PassDesc pass;
    pass.name = "p" + std::to_string(p);
    auto used = [&](const std::string& name) {
      for (const auto* list : {&pass.reads, &pass.writes, &pass.modifies})
        if (std::count(list->begin(), list->end(), name)) return true;
      return false;
    };
    Texture& tex = out.textures[size_t(pick(int(out.textures.size())))];
    const int choice = pick(6);
    std::vector<std::string> unwritten;
    for (const std::string& l : tex.leaves)
      if (!written.count(l)) unwritten.push_back(l);
    if (choice == 0 && unwritten.size() == tex.leaves.size()) {
      pass.writes.push_back(tex.name);  // the texture whole: every leaf's writer
      written.insert(tex.leaves.begin(), tex.leaves.end());
    } else if (choice <= 3 && !unwritten.empty()) {
      const std::string leaf = unwritten[size_t(pick(int(unwritten.size())))];
      const size_t k =
          size_t(std::find(tex.leaves.begin(), tex.leaves.end(), leaf) - tex.leaves.begin());
      if (k > 0 && written.count(tex.leaves[k - 1])) pass.reads.push_back(tex.leaves[k - 1]);
      pass.writes.push_back(leaf);
      written.insert(leaf);
    } else {
      ResourceDesc r;
      r.name = "r" + std::to_string(plain++);
      g.resources.push_back(r);
      pass.writes.push_back(r.name);
    }
    for (int i = pick(3); i > 0; --i) {
      const std::string& name = readable[size_t(pick(int(readable.size())))];
      if (!used(name)) pass.reads.push_back(name);
    }
    std::vector<std::string> leavesWritten;
    for (const Texture& t : out.textures)
      for (const std::string& l : t.leaves)
        if (written.count(l) && !used(l) && !used(t.name)) leavesWritten.push_back(l);
    if (!leavesWritten.empty() && pick(3) == 0)
      pass.reads.push_back(leavesWritten[size_t(pick(int(leavesWritten.size())))]);
    if (!leavesWritten.empty() && pick(5) == 0) {
      const std::string& l = leavesWritten[size_t(pick(int(leavesWritten.size())))];
      if (!used(l)) pass.modifies.push_back(l);
    }
    for (const Texture& t : out.textures) {
      const bool all = std::all_of(t.leaves.begin(), t.leaves.end(),
                                   [&](const std::string& l) { return written.count(l) > 0; });
      bool touched = used(t.name);
      for (const std::string& l : t.leaves) touched |= used(l);
      if (all && !touched && pick(4) == 0) pass.reads.push_back(t.name);
    }
    for (const std::string& w : pass.writes) readable.push_back(w);
    pass.sideEffect = pick(10) == 0;
    g.passes.push_back(std::move(pass));
  }
  if (!g.passes.empty() && pick(4)) g.passes.back().writes.push_back(kOutput);
  g.outputs.push_back(kOutput);
  if (std::none_of(g.passes.begin(), g.passes.end(), [](const PassDesc& p) {
        return std::count(p.writes.begin(), p.writes.end(), kOutput) > 0;
      }))
    g.outputs.clear();
  return out;
}

// The same graph with every level and layer a plain resource of its level's size, written out
// here (max(1, floor(side / 2^k)) of the texture's resolved size), and each texture named
// whole replaced by all of its leaves.
Graph flatten(const Random& in, const Plan& plan) {
  Graph g = in.graph;
  g.resources.clear();
  std::map<std::string, const Texture*> byName;
  for (const Texture& t : in.textures) byName[t.name] = &t;
  for (const ResourceDesc& r : in.graph.resources) {
    const auto tex = byName.find(r.name);
    if (tex == byName.end()) {
      g.resources.push_back(r);
      continue;
    }
    const PlanResource& whole = resource(plan, r.name);
    for (int j = 0; j < r.layers; ++j)
      for (int k = 0; k < r.levels; ++k) {
        ResourceDesc leaf;
        leaf.name = tex->second->leaves[size_t(j * r.levels + k)];
        leaf.format = r.format;
        leaf.size.mode = SizeSpec::Mode::absolute;
        leaf.size.width = std::max(1, whole.width >> k);
        leaf.size.height = std::max(1, whole.height >> k);
        g.resources.push_back(leaf);
      }
  }
  for (PassDesc& p : g.passes)
    for (auto* list : {&p.reads, &p.writes, &p.modifies}) {
      std::vector<std::string> names;
      for (const std::string& n : *list) {
        const auto tex = byName.find(n);
        if (tex == byName.end())
          names.push_back(n);
        else
          names.insert(names.end(), tex->second->leaves.begin(), tex->second->leaves.end());
      }
      *list = names;
    }
  return g;
}

void checkSubresourcePlan(const Random& in, const Plan& plan) {
  const Graph flat = flatten(in, plan);
  auto flatResult = compile(flat);
  REQUIRE(flatResult.ok());
  const Plan& f = flatResult.value();

  // Ordering, culling and versions are those of the flattened graph.
  REQUIRE(plan.passes.size() == f.passes.size());
  for (size_t i = 0; i < plan.passes.size(); ++i) {
    CHECK(plan.passes[i].name == f.passes[i].name);
    CHECK(plan.passes[i].culled == f.passes[i].culled);
  }
  for (const Texture& t : in.textures) {
    const PlanResource& whole = resource(plan, t.name);
    int first = -1, last = -1;
    std::set<std::pair<int, int>> places;
    for (const std::string& l : t.leaves) {
      const PlanResource& leaf = resource(plan, l);
      const PlanResource& ref = resource(f, l);
      CAPTURE(l);
      CHECK(leaf.width == ref.width);
      CHECK(leaf.height == ref.height);
      CHECK(leaf.first == ref.first);
      CHECK(leaf.last == ref.last);
      CHECK(leaf.culled == ref.culled);
      REQUIRE(leaf.versions.size() == ref.versions.size());
      for (size_t v = 0; v < leaf.versions.size(); ++v) {
        CHECK(leaf.versions[v].writer == ref.versions[v].writer);
        CHECK(leaf.versions[v].readers == ref.versions[v].readers);
      }
      CHECK(leaf.physical == (leaf.culled ? -1 : whole.physical));
      CHECK(places.insert({leaf.layer, leaf.mip}).second);  // each leaf its own region
      if (ref.first < 0) continue;
      first = first < 0 ? ref.first : std::min(first, ref.first);
      last = std::max(last, ref.last);
    }
    CHECK(whole.first == first);  // the texture spans its leaves
    CHECK(whole.last == last);
  }

  // No two live resources of one storage overlap in time: a texture's span is its leaves'.
  for (const PhysicalTexture& t : plan.physical)
    for (size_t a = 0; a < t.resources.size(); ++a)
      for (size_t b = a + 1; b < t.resources.size(); ++b) {
        const PlanResource& ra = plan.resources[size_t(t.resources[a])];
        const PlanResource& rb = plan.resources[size_t(t.resources[b])];
        CHECK(ra.parent < 0);
        CHECK((ra.last < rb.first || rb.last < ra.first));
      }

  // Bytes: a texture's are the sum of its levels, times its layers, each counted once.
  uint64_t unaliased = 0;
  for (const PlanResource& r : plan.resources) {
    if (r.culled || r.imported || r.parent >= 0) continue;
    uint64_t bytes = 0;
    for (int k = 0; k < r.levels; ++k)
      bytes += uint64_t(std::max(1, r.width >> k)) * uint64_t(std::max(1, r.height >> k)) *
               (r.format == Format::rgba16f ? 8u : 4u);
    bytes *= uint64_t(r.layers);
    unaliased += bytes;
    CHECK(plan.physical[size_t(r.physical)].bytes == bytes);
  }
  CHECK(plan.unaliasedBytes == unaliased);
  CHECK(plan.physicalBytes <= plan.unaliasedBytes);
  CHECK(plan.peakLiveBytes <= plan.physicalBytes);
  // Where no leaf is culled, every level is used, and the texture costs what its levels do apart.
  if (std::none_of(plan.resources.begin(), plan.resources.end(),
                   [](const PlanResource& r) { return r.parent >= 0 && r.culled; }))
    CHECK(plan.unaliasedBytes == f.unaliasedBytes);
}

}  // namespace

TEST_CASE("properties: 2000 random graphs with mip levels and array layers") {
  int textures = 0, leavesCulled = 0, wholeReads = 0;
  for (uint32_t seed = 1; seed <= 2000; ++seed) {
    CAPTURE(seed);
    const Random in = randomSubresourceGraph(seed);
    auto r = compile(in.graph);
    if (!r.ok()) {
      for (const auto& e : r.errors()) MESSAGE(e.str());
      REQUIRE(r.ok());
    }
    checkSubresourcePlan(in, r.value());
    for (const PlanResource& res : r.value().resources) {
      textures += res.childCount() > 0;
      leavesCulled += res.parent >= 0 && res.culled;
    }
    for (const PlanPass& p : r.value().passes)
      for (int x : p.reads) wholeReads += r.value().resources[size_t(x)].childCount() > 0;
  }
  // The generator reaches the cases that matter.
  CHECK(textures > 2000);
  CHECK(leavesCulled > 100);
  CHECK(wholeReads > 100);
}
