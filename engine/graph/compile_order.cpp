// Phase 3, order: a topological order of all passes, or the cycles that prevent one.
//
// Edges run from the pass that made a version of a resource to each pass that reads or modifies
// that version, and from each reader of a version to the pass that makes the next one (it must
// read before the texture is written again). History reads add no edge: they see the previous
// frame's value. The order is Kahn's algorithm with a min-heap on declaration
// index, so among the passes that are ready the one declared first runs first: the order is
// deterministic, keeps declaration order wherever dependencies allow, and costs O((P + E) log P).
// Culled passes are ordered too (they stay in the plan, flagged).
//
// When passes are left over, their strongly connected components (Tarjan, iterative) are the
// cycles. Each component is reported once, at its first-declared pass, with the shortest cycle
// through that pass: "cycle: a -> b -> c -> a".
#include <algorithm>
#include <functional>
#include <queue>

#include "engine/graph/compile_state.h"

namespace fx::graph::detail {
namespace {

// Successor lists in compressed form; edges of one pass are in declaration order of the reader.
struct Edges {
  std::vector<int> begin;  // size P + 1
  std::vector<int> to;
  [[nodiscard]] int count(int p) const { return begin[p + 1] - begin[p]; }
};

Edges buildEdges(const CompileState& s) {
  const int n = s.passCount();
  Edges e;
  e.begin.assign(n + 1, 0);
  auto forEach = [&](auto&& fn) {
    if (!s.versioned) {  // one version each: writer -> reader, as before versions existed
      for (int p = 0; p < n; ++p)
        for (int r : s.passReads[p]) {
          const int w = s.writer[r];
          if (w >= 0 && w != p && !s.resources[r]->history) fn(w, p);
        }
      return;
    }
    for (int p = 0; p < n; ++p) {
      for (int r : s.passReads[p]) {
        if (s.resources[r]->history) continue;
        const std::vector<int>& later = s.later[size_t(r)];
        if (later.empty()) {
          const int w = s.writer[r];
          if (w >= 0 && w != p) fn(w, p);
          continue;
        }
        const int v = s.versionSeenBy(r, p);
        const int w = s.producer(r, v);
        if (w >= 0 && w != p) fn(w, p);
        if (v < int(later.size()) && later[size_t(v)] != p) fn(p, later[size_t(v)]);
      }
      // A modifier reads the version before it; an import's writer overwrites one.
      for (int r : s.passModifies[p])
        if (int w = s.producerFor(r, p); w >= 0) fn(w, p);
      for (int r : s.passWrites[p])
        if (!s.later[size_t(r)].empty() && s.resources[r]->imported)
          if (int w = s.producerFor(r, p); w >= 0 && w != p) fn(w, p);
    }
  };
  forEach([&](int w, int) { ++e.begin[w + 1]; });
  for (int p = 0; p < n; ++p) e.begin[p + 1] += e.begin[p];
  e.to.resize(e.begin[n]);
  std::vector<int> fill(e.begin.begin(), e.begin.end() - 1);
  forEach([&](int w, int p) { e.to[fill[w]++] = p; });
  return e;
}

// Tarjan's strongly connected components over the passes Kahn left over.
std::vector<std::vector<int>> components(const Edges& e, const std::vector<char>& left) {
  const int n = int(left.size());
  std::vector<int> index(n, -1), low(n, 0);
  std::vector<char> onStack(n, 0);
  std::vector<int> stack;
  std::vector<std::pair<int, int>> calls;  // (pass, next edge)
  std::vector<std::vector<int>> out;
  int counter = 0;
  auto enter = [&](int v) {
    index[v] = low[v] = counter++;
    stack.push_back(v);
    onStack[v] = 1;
    calls.emplace_back(v, e.begin[v]);
  };
  for (int root = 0; root < n; ++root) {
    if (!left[root] || index[root] >= 0) continue;
    enter(root);
    while (!calls.empty()) {
      auto [v, edge] = calls.back();
      if (edge < e.begin[v + 1]) {
        calls.back().second = edge + 1;
        int w = e.to[edge];
        if (!left[w]) continue;
        if (index[w] < 0)
          enter(w);
        else if (onStack[w])
          low[v] = std::min(low[v], index[w]);
        continue;
      }
      calls.pop_back();
      if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[v]);
      if (low[v] != index[v]) continue;
      std::vector<int> comp;
      int w;
      do {
        w = stack.back();
        stack.pop_back();
        onStack[w] = 0;
        comp.push_back(w);
      } while (w != v);
      if (comp.size() > 1) out.push_back(std::move(comp));
    }
  }
  return out;
}

// Shortest path start -> ... -> start inside one component (breadth first).
std::vector<int> shortestCycle(const Edges& e, const std::vector<int>& comp) {
  const int start = *std::min_element(comp.begin(), comp.end());
  std::unordered_map<int, int> parent;  // members only; components are small in practice
  for (int v : comp) parent.emplace(v, -2);
  std::queue<int> queue;
  queue.push(start);
  parent[start] = -1;
  while (!queue.empty()) {
    int u = queue.front();
    queue.pop();
    for (int i = e.begin[u]; i < e.begin[u + 1]; ++i) {
      int w = e.to[i];
      auto it = parent.find(w);
      if (it == parent.end()) continue;
      if (w == start) {
        std::vector<int> path{start};
        for (int v = u; v != start; v = parent[v]) path.push_back(v);
        path.push_back(start);
        std::reverse(path.begin() + 1, path.end() - 1);
        return path;
      }
      if (it->second == -2) {
        it->second = u;
        queue.push(w);
      }
    }
  }
  return {start, start};  // unreachable for a real component
}

void reportCycles(CompileState& s, const Edges& e, const std::vector<char>& left) {
  std::vector<std::vector<int>> comps = components(e, left);
  std::vector<std::vector<int>> cycles;
  cycles.reserve(comps.size());
  for (const auto& comp : comps) cycles.push_back(shortestCycle(e, comp));
  std::sort(cycles.begin(), cycles.end());
  for (const auto& cycle : cycles) {
    std::string text = "cycle: ";
    for (size_t i = 0; i < cycle.size(); ++i)
      text += (i ? " -> " : "") + s.graph->passes[cycle[i]].name;
    s.error(ErrorId::graph_cycle, s.graph->passes[cycle.front()].loc, text);
  }
}

}  // namespace

void orderPasses(CompileState& s) {
  const int n = s.passCount();
  const Edges e = buildEdges(s);
  std::vector<int> indegree(n, 0);
  for (int w : e.to) ++indegree[w];

  std::vector<int> ready;  // a min-heap on declaration index
  ready.reserve(n);
  for (int p = 0; p < n; ++p)
    if (indegree[p] == 0) ready.push_back(p);  // ascending: already a valid heap
  std::vector<int> order;
  order.reserve(n);
  while (!ready.empty()) {
    std::pop_heap(ready.begin(), ready.end(), std::greater<>());
    int p = ready.back();
    ready.pop_back();
    order.push_back(p);
    for (int i = e.begin[p]; i < e.begin[p + 1]; ++i)
      if (--indegree[e.to[i]] == 0) {
        ready.push_back(e.to[i]);
        std::push_heap(ready.begin(), ready.end(), std::greater<>());
      }
  }

  if (int(order.size()) < n) {
    std::vector<char> left(n, 0);
    for (int p = 0; p < n; ++p) left[p] = indegree[p] > 0;
    reportCycles(s, e, left);
    return;
  }
  s.order = std::move(order);
  s.position.assign(n, 0);
  for (int i = 0; i < n; ++i) s.position[s.order[i]] = i;
}

}  // namespace fx::graph::detail
