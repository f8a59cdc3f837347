// A terse way to build Graphs in tests. Every declared pass and resource gets its own line in a
// fake file "test.graph" (in declaration order, passes and resources interleaved), so tests can
// assert error locations with lineOf(name).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "engine/graph/graph.h"
#include "engine/graph/plan.h"

#include "tests/doctest_string_lists.h"

namespace fx::graph::test {

inline constexpr const char* kTestFile = "test.graph";

class GraphBuilder {
 public:
  GraphBuilder() { g_.file = kTestFile; }

  GraphBuilder& viewport(int w, int h) {
    g_.viewportWidth = w;
    g_.viewportHeight = h;
    return *this;
  }
  // A viewport-sized (optionally scaled) resource.
  GraphBuilder& res(const std::string& name, Format f = Format::rgba16f, double sx = 1.0,
                    double sy = -1.0) {
    ResourceDesc& r = add(name, f);
    r.size.scaleX = sx;
    r.size.scaleY = sy < 0 ? sx : sy;
    return *this;
  }
  GraphBuilder& absolute(const std::string& name, Format f, int w, int h) {
    ResourceDesc& r = add(name, f);
    r.size.mode = SizeSpec::Mode::absolute;
    r.size.width = w;
    r.size.height = h;
    return *this;
  }
  GraphBuilder& relative(const std::string& name, Format f, const std::string& base, double sx,
                         double sy = -1.0) {
    ResourceDesc& r = add(name, f);
    r.size.mode = SizeSpec::Mode::relative;
    r.size.relativeTo = base;
    r.size.scaleX = sx;
    r.size.scaleY = sy < 0 ? sx : sy;
    return *this;
  }
  GraphBuilder& history(const std::string& name, Format f = Format::rgba16f) {
    add(name, f).history = true;
    return *this;
  }
  GraphBuilder& imported(const std::string& name, Format f = Format::rgba16f) {
    add(name, f).imported = true;
    return *this;
  }
  // Mip levels and array layers of the resource declared last (engine/graph/subresource.h).
  GraphBuilder& levels(int n) {
    g_.resources.back().levels = n;
    return *this;
  }
  GraphBuilder& layers(int n) {
    g_.resources.back().layers = n;
    return *this;
  }
  // Declares the standard imports explicitly (the compiler would also add them on use).
  GraphBuilder& standardImports() {
    for (ResourceDesc r : importedDefaults()) {
      r.loc = next(r.name);
      g_.resources.push_back(r);
    }
    return *this;
  }

  GraphBuilder& pass(const std::string& name, std::vector<std::string> reads,
                     std::vector<std::string> writes) {
    PassDesc p;
    p.name = name;
    p.reads = std::move(reads);
    p.writes = std::move(writes);
    p.loc = next(name);
    g_.passes.push_back(std::move(p));
    return *this;
  }
  // Modifiers for the pass declared last.
  GraphBuilder& modifies(std::vector<std::string> names) {
    g_.passes.back().modifies = std::move(names);
    return *this;
  }
  GraphBuilder& sideEffect() {
    g_.passes.back().sideEffect = true;
    return *this;
  }
  GraphBuilder& kind(PassKind k) {
    g_.passes.back().kind = k;
    return *this;
  }
  GraphBuilder& output(const std::string& name) {
    g_.outputs.push_back(name);
    return *this;
  }

  [[nodiscard]] const Graph& graph() const { return g_; }
  [[nodiscard]] Graph& graph() { return g_; }
  [[nodiscard]] Result<Plan> compile(int w = 0, int h = 0,
                                     AliasStrategy alias = AliasStrategy::viewClass) const {
    CompileOptions o;
    o.viewportWidth = w;
    o.viewportHeight = h;
    o.alias = alias;
    return fx::graph::compile(g_, o);
  }
  // The line of the *last* element declared with this name.
  [[nodiscard]] int lineOf(const std::string& name) const { return lines_.at(name); }
  [[nodiscard]] std::string where(const std::string& name) const { return at(name) + "error: "; }
  // "test.graph:LINE:1: ", the location prefix of the lines of tests/error_id_lists.h.
  [[nodiscard]] std::string at(const std::string& name) const {
    return std::string(kTestFile) + ":" + std::to_string(lineOf(name)) + ":1: ";
  }

 private:
  ResourceDesc& add(const std::string& name, Format f) {
    ResourceDesc r;
    r.name = name;
    r.format = f;
    r.loc = next(name);
    g_.resources.push_back(std::move(r));
    return g_.resources.back();
  }
  SourceLoc next(const std::string& name) {
    lines_[name] = ++line_;
    return SourceLoc{kTestFile, line_, 1};
  }

  Graph g_;
  int line_ = 0;
  std::map<std::string, int> lines_;
};

// Helpers over a Plan by name.
inline const PlanResource& resource(const Plan& p, const std::string& name) {
  return p.resources.at(size_t(p.findResource(name)));
}
inline const PlanPass& passNamed(const Plan& p, const std::string& name) {
  return p.passes.at(size_t(p.findPass(name)));
}
inline std::vector<std::string> passOrder(const Plan& p) {
  std::vector<std::string> out;
  for (const PlanPass& pass : p.passes) out.push_back(pass.name);
  return out;
}
inline bool hasText(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
inline std::vector<std::string> errorStrings(const Result<Plan>& r) {
  std::vector<std::string> out;
  if (!r.ok())
    for (const Error& e : r.errors()) out.push_back(e.str());
  return out;
}

}  // namespace fx::graph::test
