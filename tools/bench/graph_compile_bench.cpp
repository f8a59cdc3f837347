// Frame-graph compiler throughput on realistic post-processing graphs.
//
// A graph of N passes is a chain of effects, each one of: a single full-screen pass, a separable
// blur at half resolution, a bloom-like pyramid (5 levels down, 5 up), a TAA-style pass with a
// history resource, or a debug branch that nothing reads (culled). Effects may read the scene's
// depth or velocity, and some read an earlier effect's result (branches). Sizes are resolved
// against 1920x1080. Run:
//   graph_compile_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "engine/graph/plan.h"

namespace {

using namespace fx::graph;

class Generator {
 public:
  explicit Generator(uint32_t seed) : rng_(seed) {}

  Graph make(int passCount) {
    g_ = Graph{};
    last_ = kSceneColor;
    // The scene pass writes the scene buffers.
    addPass("scene", {}, {kSceneColor, kSceneDepth, kSceneVelocity, kSceneNormal});
    while (int(g_.passes.size()) < passCount - 1) effect(passCount - 1 - int(g_.passes.size()));
    addPass("final", {last_}, {kOutput});
    g_.outputs.push_back(kOutput);
    return std::move(g_);
  }

 private:
  // Picks an effect that fits in the passes left, so the graph has exactly the asked size.
  void effect(int left) {
    static constexpr int kCost[] = {1, 1, 1, 1, 3, 3, 10, 1, 2, 2};
    int pick;
    do pick = int(rng_() % 10);
    while (kCost[pick] > left);
    std::string id = "e" + std::to_string(effects_++);
    if (pick < 4)
      simple(id);
    else if (pick < 6)
      blur(id);
    else if (pick < 7)
      pyramid(id);
    else if (pick < 8)
      taa(id);
    else
      debug(id);
  }

  std::string res(const std::string& name, double scale, Format f = Format::rgba16f) {
    ResourceDesc r;
    r.name = name;
    r.format = f;
    r.size.scaleX = r.size.scaleY = scale;
    g_.resources.push_back(std::move(r));
    return name;
  }

  void addPass(std::string name, std::vector<std::string> reads, std::vector<std::string> writes) {
    PassDesc p;
    p.name = std::move(name);
    p.reads = std::move(reads);
    p.writes = std::move(writes);
    g_.passes.push_back(std::move(p));
  }

  // Sometimes an effect also reads an earlier result or a scene buffer: branches and joins.
  std::vector<std::string> inputs() {
    std::vector<std::string> in{last_};
    if (earlier_.size() > 1 && rng_() % 4 == 0) {
      const std::string& pick = earlier_[rng_() % (earlier_.size() - 1)];  // not last_
      in.push_back(pick);
    }
    if (rng_() % 5 == 0) in.push_back(rng_() % 2 ? kSceneDepth : kSceneVelocity);
    return in;
  }

  void finish(const std::string& out) {
    earlier_.push_back(out);
    last_ = out;
  }

  void simple(const std::string& id) {
    std::string out = res(id + "/out", 1.0);
    addPass(id, inputs(), {out});
    finish(out);
  }

  void blur(const std::string& id) {
    std::string h = res(id + "/h", 0.5), v = res(id + "/v", 0.5), out = res(id + "/out", 1.0);
    addPass(id + "/h", inputs(), {h});
    addPass(id + "/v", {h}, {v});
    addPass(id + "/composite", {last_, v}, {out});
    finish(out);
  }

  void pyramid(const std::string& id) {
    std::string prev = last_;
    std::vector<std::string> down;
    double scale = 1.0;
    for (int i = 0; i < 5; ++i) {
      scale *= 0.5;
      std::string d = res(id + "/down" + std::to_string(i), scale);
      addPass(id + "/down" + std::to_string(i), {prev}, {d});
      down.push_back(d);
      prev = d;
    }
    for (int i = 3; i >= 0; --i) {
      scale *= 2.0;
      std::string u = res(id + "/up" + std::to_string(i), scale);
      addPass(id + "/up" + std::to_string(i), {prev, down[size_t(i)]}, {u});
      prev = u;
    }
    std::string out = res(id + "/out", 1.0);
    addPass(id + "/combine", {last_, prev}, {out});
    finish(out);
  }

  void taa(const std::string& id) {
    ResourceDesc h;
    h.name = id + "/history";
    h.history = true;
    g_.resources.push_back(h);
    std::string out = res(id + "/out", 1.0);
    std::vector<std::string> in = inputs();
    in.push_back(h.name);
    addPass(id, in, {h.name, out});
    finish(out);
  }

  // Two passes whose result nobody reads: culled.
  void debug(const std::string& id) {
    std::string a = res(id + "/viz", 0.25, Format::rgba8),
                b = res(id + "/viz2", 0.25, Format::rgba8);
    addPass(id + "/viz", {last_, kSceneNormal}, {a});
    addPass(id + "/viz2", {a}, {b});
  }

  std::mt19937 rng_;
  Graph g_;
  std::string last_;
  std::vector<std::string> earlier_;
  int effects_ = 0;
};

void BM_Compile(benchmark::State& state) {
  const int passes = int(state.range(0));
  const Graph graph = Generator(1234).make(passes);
  auto check = compile(graph);
  if (!check.ok()) {
    state.SkipWithError(check.error().str().c_str());
    return;
  }
  int live = 0;
  for (const PlanPass& p : check->passes) live += !p.culled;
  for (auto _ : state) {
    auto plan = compile(graph);
    benchmark::DoNotOptimize(plan);
  }
  state.counters["passes"] = double(graph.passes.size());
  state.counters["live"] = live;
  state.counters["resources"] = double(check->resources.size());
  state.counters["textures"] = double(check->physical.size());
}
BENCHMARK(BM_Compile)->Arg(10)->Arg(50)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
