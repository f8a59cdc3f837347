// Property tests: thousands of seeded random graphs, each plan checked against brute-force
// references written independently of the compiler (quadratic, obviously correct).
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "tests/graph/graph_builder.h"

using namespace fx::graph;

namespace {

// Two formats of the 32-bit view class and two of the 16-bit one, so view classes merge them.
constexpr Format kFormats[] = {Format::rgba16f, Format::rgba8, Format::r16f, Format::r32f,
                               Format::rg8};
constexpr int kFormatCount = int(sizeof(kFormats) / sizeof(kFormats[0]));

// The class a resource of `f` allocates in under `alias`, written out by hand from GL's table of
// view classes (bits per texel) rather than asked of the compiler.
int aliasClass(Format f, AliasStrategy alias) {
  if (alias == AliasStrategy::descriptor) return int(f);
  switch (f) {
    case Format::rgba16f: return 64;
    case Format::rgba8:
    case Format::r32f: return 32;
    case Format::r16f:
    case Format::rg8: return 16;
    default: return 1000 + int(f);
  }
}
constexpr double kScales[] = {1.0, 0.5, 0.25};

// A random valid graph: passes are generated in a topological order (reads only from resources
// already written, or imports, or history), then declared in a shuffled order.
Graph randomGraph(uint32_t seed) {
  std::mt19937 rng(seed);
  auto pick = [&](int n) { return int(rng() % uint32_t(n)); };
  const int passCount = 1 + pick(40);
  Graph g;
  g.viewportWidth = 64 + pick(200);
  g.viewportHeight = 64 + pick(200);
  for (const ResourceDesc& r : importedDefaults()) g.resources.push_back(r);
  std::vector<std::string> readable{kSceneColor, kSceneDepth, kSceneVelocity};
  std::vector<std::string> histories;
  for (int h = pick(3); h > 0; --h) {
    ResourceDesc r;
    r.name = "h" + std::to_string(h);
    r.history = true;
    r.format = kFormats[pick(kFormatCount)];
    g.resources.push_back(r);
    histories.push_back(r.name);
  }
  std::vector<PassDesc> passes;
  int resources = 0;
  for (int p = 0; p < passCount; ++p) {
    PassDesc pass;
    pass.name = "p" + std::to_string(p);
    int reads = pick(4);
    for (int i = 0; i < reads; ++i) {
      // Mostly recent resources, so chains form; sometimes anything.
      int n = int(readable.size());
      int at = pick(3) ? std::max(0, n - 1 - pick(4)) : pick(n);
      const std::string& name = readable[size_t(at)];
      if (std::find(pass.reads.begin(), pass.reads.end(), name) == pass.reads.end())
        pass.reads.push_back(name);
    }
    if (!histories.empty() && pick(5) == 0) {
      const std::string& h = histories[size_t(pick(int(histories.size())))];
      if (std::find(pass.reads.begin(), pass.reads.end(), h) == pass.reads.end())
        pass.reads.push_back(h);
    }
    int writes = pick(8) == 0 ? 0 : 1 + pick(2);
    for (int i = 0; i < writes; ++i) {
      ResourceDesc r;
      r.name = "r" + std::to_string(resources++);
      r.format = kFormats[pick(kFormatCount)];
      r.size.scaleX = r.size.scaleY = kScales[pick(3)];
      g.resources.push_back(r);
      pass.writes.push_back(r.name);
      readable.push_back(r.name);
    }
    pass.sideEffect = writes == 0 || pick(10) == 0;
    passes.push_back(std::move(pass));
  }
  // Each history resource gets exactly one writer, anywhere (feedback allowed).
  for (const std::string& h : histories) passes[size_t(pick(passCount))].writes.push_back(h);
  // The output: sometimes the standard one, written by some pass that writes no other import.
  if (pick(2)) {
    int p = pick(passCount);
    passes[size_t(p)].writes.push_back(kOutput);
    g.outputs.push_back(kOutput);
  }
  for (int i = pick(3); i > 0 && resources > 0; --i) {
    std::string name = "r" + std::to_string(pick(resources));
    if (std::find(g.outputs.begin(), g.outputs.end(), name) == g.outputs.end())
      g.outputs.push_back(name);
  }
  std::shuffle(passes.begin(), passes.end(), rng);
  g.passes = std::move(passes);
  std::shuffle(g.resources.begin(), g.resources.end(), rng);
  return g;
}

// Everything in a plan, as text: equal plans give equal strings.
std::string signature(const Plan& plan) {
  std::ostringstream out;
  out << plan.width << "x" << plan.height << "\n";
  for (const PlanPass& p : plan.passes) {
    out << p.name << " " << p.culled << p.sideEffect << " d" << p.declIndex << " r";
    for (int r : p.reads) out << " " << r;
    out << " w";
    for (int r : p.writes) out << " " << r;
    out << "\n";
  }
  for (const PlanResource& r : plan.resources)
    out << r.name << " " << int(r.format) << " " << r.width << "x" << r.height << " " << r.physical
        << " " << r.first << ".." << r.last << " " << r.history << r.imported << r.culled << "\n";
  for (const PhysicalTexture& t : plan.physical) {
    out << "#" << t.id << " " << int(t.format) << " " << t.width << "x" << t.height << " "
        << t.bytes << " " << t.history << ":";
    for (int r : t.resources) out << " " << r;
    out << "\n";
  }
  out << plan.physicalBytes << " " << plan.unaliasedBytes << "\n";
  for (const std::string& s : plan.sceneBuffers) out << s << " ";
  return out.str();
}

// Brute-force facts about a graph, by declaration index.
struct Facts {
  std::map<std::string, int> writer;
  std::set<std::string> history;
  std::vector<std::vector<char>> feeds;  // feeds[a][b]: b reads something a writes (any read)
  std::vector<std::vector<char>> deps;   // the same without history reads and self-reads

  explicit Facts(const Graph& g) {
    for (const ResourceDesc& r : g.resources)
      if (r.history) history.insert(r.name);
    const int n = int(g.passes.size());
    for (int p = 0; p < n; ++p)
      for (const std::string& w : g.passes[size_t(p)].writes) writer[w] = p;
    feeds.assign(size_t(n), std::vector<char>(size_t(n), 0));
    deps = feeds;
    for (int b = 0; b < n; ++b)
      for (const std::string& r : g.passes[size_t(b)].reads) {
        auto it = writer.find(r);
        if (it == writer.end()) continue;
        feeds[size_t(it->second)][size_t(b)] = 1;
        if (!history.count(r) && it->second != b) deps[size_t(it->second)][size_t(b)] = 1;
      }
  }
  // Is `to` reachable from `from` along feeds (from itself counts)?
  bool reaches(int from, int to) const {
    std::vector<char> seen(feeds.size(), 0);
    std::vector<int> stack{from};
    seen[size_t(from)] = 1;
    while (!stack.empty()) {
      int a = stack.back();
      stack.pop_back();
      if (a == to) return true;
      for (size_t b = 0; b < feeds.size(); ++b)
        if (feeds[size_t(a)][b] && !seen[b]) {
          seen[b] = 1;
          stack.push_back(int(b));
        }
    }
    return false;
  }
};

// The reference order: repeatedly run the lowest declaration index whose producers all ran.
std::vector<int> referenceOrder(const Graph& g, const Facts& f) {
  const int n = int(g.passes.size());
  std::vector<char> done(size_t(n), 0);
  std::vector<int> order;
  for (int step = 0; step < n; ++step)
    for (int p = 0; p < n; ++p) {
      if (done[size_t(p)]) continue;
      bool ready = true;
      for (const std::string& r : g.passes[size_t(p)].reads) {
        auto it = f.writer.find(r);
        if (it != f.writer.end() && !f.history.count(r) && it->second != p &&
            !done[size_t(it->second)])
          ready = false;
      }
      if (ready) {
        done[size_t(p)] = 1;
        order.push_back(p);
        break;
      }
    }
  return order;
}

void checkPlan(const Graph& g, const Plan& plan) {
  const Facts facts(g);
  const int n = int(g.passes.size());
  REQUIRE(int(plan.passes.size()) == n);

  // Order: a topological permutation, equal to the reference min-declaration order.
  std::vector<int> order, position(size_t(n), -1);
  for (int i = 0; i < n; ++i) {
    order.push_back(plan.passes[size_t(i)].declIndex);
    position[size_t(order.back())] = i;
  }
  CHECK(order == referenceOrder(g, facts));
  for (int b = 0; b < n; ++b)
    for (const std::string& r : g.passes[size_t(b)].reads) {
      auto it = facts.writer.find(r);
      if (it != facts.writer.end() && !facts.history.count(r))
        CHECK(position[size_t(it->second)] < position[size_t(b)]);
    }

  // Culling: live exactly when the pass reaches an output's writer or a side-effect pass.
  std::vector<int> roots;
  for (const std::string& o : g.outputs) {
    auto it = facts.writer.find(o);
    if (it != facts.writer.end()) roots.push_back(it->second);
  }
  for (int p = 0; p < n; ++p)
    if (g.passes[size_t(p)].sideEffect) roots.push_back(p);
  std::vector<char> live(size_t(n), 0);
  for (int p = 0; p < n; ++p)
    for (int root : roots) live[size_t(p)] |= facts.reaches(p, root);
  for (int p = 0; p < n; ++p)
    CHECK(plan.passes[size_t(position[size_t(p)])].culled == !live[size_t(p)]);

  // Resources: culled iff untouched by live passes; lifetimes from brute-force positions.
  int firstLive = -1, lastLive = -1;
  for (int i = 0; i < n; ++i)
    if (!plan.passes[size_t(i)].culled) {
      if (firstLive < 0) firstLive = i;
      lastLive = i;
    }
  for (int r = 0; r < int(plan.resources.size()); ++r) {
    const PlanResource& res = plan.resources[size_t(r)];
    int first = -1, last = -1;
    for (int i = 0; i < n; ++i) {
      const PassDesc& pass = g.passes[size_t(plan.passes[size_t(i)].declIndex)];
      bool uses = std::count(pass.reads.begin(), pass.reads.end(), res.name) +
                      std::count(pass.writes.begin(), pass.writes.end(), res.name) >
                  0;
      if (uses && !plan.passes[size_t(i)].culled) {
        if (first < 0) first = i;
        last = i;
      }
    }
    CHECK(res.culled == (first < 0));
    if (res.culled) {
      CHECK(res.physical == -1);
      continue;
    }
    bool output = std::count(g.outputs.begin(), g.outputs.end(), res.name) > 0;
    if (res.history) {
      CHECK(res.first == firstLive);
      CHECK(res.last == lastLive);
    } else {
      CHECK(res.first == first);
      CHECK(res.last == (output && !res.imported ? lastLive : last));
    }
    CHECK((res.physical == -1) == res.imported);
  }

  // Physical textures: one class, disjoint lifetimes, history alone.
  uint64_t sum = 0;
  const AliasStrategy alias = plan.alias;
  std::map<std::tuple<int, int, int>, int> texturesPerClass;
  for (const PhysicalTexture& t : plan.physical) {
    sum += t.bytes;
    REQUIRE_FALSE(t.resources.empty());
    if (t.history)
      CHECK(t.resources.size() == 1);
    else
      texturesPerClass[{aliasClass(t.format, alias), t.width, t.height}]++;
    CHECK(std::count(t.views.begin(), t.views.end(), t.format) == 0);
    for (size_t i = 0; i < t.resources.size(); ++i) {
      const PlanResource& a = plan.resources[size_t(t.resources[i])];
      CHECK(a.physical == t.id);
      CHECK(aliasClass(a.format, alias) == aliasClass(t.format, alias));
      CHECK(std::count(t.views.begin(), t.views.end(), a.format) == (a.format == t.format ? 0 : 1));
      if (i == 0) CHECK(a.format == t.format);
      CHECK(a.width == t.width);
      CHECK(a.height == t.height);
      CHECK(a.history == t.history);
      for (size_t j = i + 1; j < t.resources.size(); ++j) {
        const PlanResource& b = plan.resources[size_t(t.resources[j])];
        CHECK((a.last < b.first || b.last < a.first));
      }
    }
  }
  CHECK(sum == plan.physicalBytes);
  CHECK(plan.physicalBytes <= plan.unaliasedBytes);

  // The peak of live bytes: summed pass by pass; no aliasing can go below it.
  uint64_t peak = 0;
  for (int i = 0; i < n; ++i) {
    uint64_t alive = 0;
    for (const PlanResource& r : plan.resources)
      if (!r.culled && !r.imported && r.first <= i && i <= r.last)
        alive +=
            uint64_t(r.width) * uint64_t(r.height) * bytesPerPixel(r.format) * (r.history ? 2 : 1);
    peak = std::max(peak, alive);
  }
  CHECK(plan.peakLiveBytes == peak);
  CHECK(plan.peakLiveBytes <= plan.physicalBytes);

  // Optimality: per class, textures == the largest number of lifetimes alive at one pass.
  std::map<std::tuple<int, int, int>, std::vector<int>> overlap;
  for (const PlanResource& r : plan.resources) {
    if (r.culled || r.imported || r.history) continue;
    auto& counts = overlap[{aliasClass(r.format, alias), r.width, r.height}];
    counts.resize(size_t(n), 0);
    for (int i = r.first; i <= r.last; ++i) counts[size_t(i)]++;
  }
  CHECK(texturesPerClass.size() == overlap.size());
  for (const auto& [cls, counts] : overlap)
    CHECK(texturesPerClass[cls] == *std::max_element(counts.begin(), counts.end()));

  // Scene buffers: the imported scene.* that live passes read, sorted.
  std::set<std::string> read;
  for (int p = 0; p < n; ++p)
    if (live[size_t(p)])
      for (const std::string& r : g.passes[size_t(p)].reads)
        if (r.rfind("scene.", 0) == 0) read.insert(r);
  CHECK(plan.sceneBuffers == std::vector<std::string>(read.begin(), read.end()));
}

}  // namespace

TEST_CASE("properties: 2000 random graphs") {
  // The generator must exercise what the checks are about.
  int culled = 0, live = 0, shared = 0, history = 0, outputs = 0, viewed = 0, fewer = 0;
  for (uint32_t seed = 1; seed <= 2000; ++seed) {
    CAPTURE(seed);
    const Graph g = randomGraph(seed);
    auto r1 = compile(g);
    if (!r1.ok()) FAIL(fx::formatErrors(r1.errors()));
    checkPlan(g, r1.value());
    auto r2 = compile(g);
    REQUIRE(r2.ok());
    CHECK(signature(r1.value()) == signature(r2.value()));
    // Descriptor aliasing: the same checks, and never less memory than view classes.
    CompileOptions byDescriptor;
    byDescriptor.alias = AliasStrategy::descriptor;
    auto rd = compile(g, byDescriptor);
    REQUIRE(rd.ok());
    checkPlan(g, rd.value());
    CHECK(r1.value().physical.size() <= rd.value().physical.size());
    CHECK(r1.value().physicalBytes <= rd.value().physicalBytes);
    CHECK(rd.value().unaliasedBytes == r1.value().unaliasedBytes);
    fewer += r1.value().physicalBytes < rd.value().physicalBytes;
    for (const PlanPass& p : r1.value().passes) (p.culled ? culled : live)++;
    for (const PhysicalTexture& t : r1.value().physical) {
      shared += t.resources.size() > 1;
      history += t.history;
      viewed += !t.views.empty();
    }
    for (const PhysicalTexture& t : rd.value().physical) CHECK(t.views.empty());
    outputs += !g.outputs.empty();
  }
  MESSAGE("live ", live, ", culled ", culled, ", shared textures ", shared, ", history ", history,
          ", graphs with outputs ", outputs, ", storages with views ", viewed,
          ", graphs where view classes save memory ", fewer);
  CHECK(culled > 2000);
  CHECK(live > 2000);
  CHECK(shared > 1000);
  CHECK(history > 500);
  CHECK(viewed > 500);
  CHECK(fewer > 300);
}

TEST_CASE("properties: a back edge makes a cycle, and the reported cycle is real") {
  int cycles = 0;
  for (uint32_t seed = 1; seed <= 1000; ++seed) {
    CAPTURE(seed);
    Graph g = randomGraph(seed);
    const Facts facts(g);
    const int n = int(g.passes.size());
    // Find a producer a and a consumer b downstream of it; let a read one of b's outputs.
    std::mt19937 rng(seed);
    int a = -1, b = -1;
    for (int tries = 0; tries < 50 && a < 0; ++tries) {
      int x = int(rng() % uint32_t(n)), y = int(rng() % uint32_t(n));
      const auto& writes = g.passes[size_t(y)].writes;
      bool plain = !writes.empty() && !facts.history.count(writes[0]) && writes[0] != kOutput;
      if (x != y && plain && facts.deps[size_t(x)][size_t(y)]) a = x, b = y;
    }
    if (a < 0) continue;
    const std::string back = g.passes[size_t(b)].writes[0];
    auto& reads = g.passes[size_t(a)].reads;
    if (std::find(reads.begin(), reads.end(), back) != reads.end()) continue;
    reads.push_back(back);
    ++cycles;

    auto r = compile(g);
    REQUIRE_FALSE(r.ok());
    const Facts broken(g);
    std::map<std::string, int> byName;
    for (int p = 0; p < n; ++p) byName[g.passes[size_t(p)].name] = p;
    bool found = false;
    for (const fx::Error& e : r.errors()) {
      if (e.message.rfind("cycle: ", 0) != 0) continue;
      found = true;
      std::vector<int> path;
      std::istringstream in(e.message.substr(7));
      for (std::string tok; in >> tok;)
        if (tok != "->") path.push_back(byName.at(tok));
      REQUIRE(path.size() >= 3);
      CHECK(path.front() == path.back());
      for (size_t i = 0; i + 1 < path.size(); ++i)
        CHECK(broken.deps[size_t(path[i])][size_t(path[i + 1])]);
    }
    CHECK(found);
  }
  CHECK(cycles > 300);
}
