// Phase 1, validate: turn names into indices and check the graph's structure.
//
// Builds the resource table (declared resources, then standard imports used without being
// declared), each pass's read and write lists as resource indices, and each resource's single
// writer. Every problem is reported at the pass or resource at fault and the phase carries on, so
// one compile lists them all. Sizes and cycles are checked by the next two phases.
#include <algorithm>

#include "engine/graph/compile_state.h"

namespace fx::graph::detail {
namespace {

bool formatKnown(Format f) { return size_t(f) < allFormatNames().size(); }

SourceLoc graphLoc(const Graph& g) { return SourceLoc{g.file, 0, 0}; }

void checkViewport(CompileState& s) {
  auto inRange = [](int v) { return v >= 1 && v <= kMaxTextureSide; };
  if (!inRange(s.viewportWidth) || !inRange(s.viewportHeight))
    s.error(ErrorId::graph_viewport_range, graphLoc(*s.graph),
            "viewport " + std::to_string(s.viewportWidth) + "x" + std::to_string(s.viewportHeight) +
                " is out of range (1 to " + std::to_string(kMaxTextureSide) + " per side)");
}

void declareResources(CompileState& s) {
  const Graph& g = *s.graph;
  s.resources.reserve(g.resources.size() + importedDefaults().size());
  s.resourceIndex.reserve(g.resources.size() + importedDefaults().size());
  for (const ResourceDesc& r : g.resources) {
    int index = int(s.resources.size());
    s.resources.push_back(&r);
    if (r.name.empty()) {
      s.error(ErrorId::graph_empty_name, r.loc, "resource with an empty name");
      continue;
    }
    int first = s.resourceIndex.insert(r.name, index);
    if (first != index) {
      const SourceLoc& loc = s.resources[first]->loc;
      std::string where =
          loc.line > 0 ? " (first declared at line " + std::to_string(loc.line) + ")" : "";
      s.error(ErrorId::graph_duplicate_resource, r.loc,
              "resource " + quoted(r.name) + " is declared twice" + where);
    }
    if (!formatKnown(r.format))
      s.error(ErrorId::graph_unknown_format, r.loc,
              "resource " + quoted(r.name) + " has an unknown format (" +
                  std::to_string(int(r.format)) + ")");
    if (r.imported && r.history)
      s.error(ErrorId::graph_history_imported, r.loc,
              "resource " + quoted(r.name) +
                  " cannot be both imported and history: history textures are owned "
                  "by the plan");
  }
}

// Each name of a list as the index it has among the declared resources, -1 where it has none.
std::vector<int> lookUp(const CompileState& s, const std::vector<std::string>& names) {
  std::vector<int> ids;
  ids.reserve(names.size());
  for (const std::string& name : names) ids.push_back(s.resourceIndex.find(name));
  return ids;
}

// Looks every name the passes read and write up once; declarePasses finishes the lists. Standard
// imports may be used without a declaration: those used join the table, in importedDefaults()
// order, after everything declared.
void lookUpNames(CompileState& s) {
  const Graph& g = *s.graph;
  const int n = s.passCount();
  const auto& defaults = importedDefaults();
  std::vector<char> used(defaults.size(), 0);
  auto note = [&](const std::string& name) {
    for (size_t i = 0; i < defaults.size(); ++i)
      if (defaults[i].name == name) used[i] = 1;
  };
  auto noteUndeclared = [&](const std::vector<std::string>& names, const std::vector<int>& ids) {
    for (size_t i = 0; i < names.size(); ++i)
      if (ids[i] < 0) note(names[i]);
  };
  s.passReads.resize(n);
  s.passWrites.resize(n);
  s.passModifies.resize(n);
  for (int p = 0; p < n; ++p) {
    const PassDesc& pass = g.passes[p];
    s.passReads[p] = lookUp(s, pass.reads);
    s.passWrites[p] = lookUp(s, pass.writes);
    noteUndeclared(pass.reads, s.passReads[p]);
    noteUndeclared(pass.writes, s.passWrites[p]);
    if (pass.modifies.empty()) continue;  // the common case; lookUp would allocate nothing
    s.passModifies[p] = lookUp(s, pass.modifies);
    noteUndeclared(pass.modifies, s.passModifies[p]);
  }
  for (const std::string& name : g.outputs)
    if (s.resourceIndex.find(name) < 0) note(name);

  // Leaves come right after the declared resources, so that their indices depend on the graph
  // alone (graph::leafResourceId) and not on which standard imports it uses.
  declareLeaves(s);
  s.implicitImports.reserve(defaults.size());  // pointers into it are kept below
  for (size_t i = 0; i < defaults.size(); ++i)
    if (used[i]) s.implicitImports.push_back(defaults[i]);
  for (const ResourceDesc& r : s.implicitImports) {
    s.resourceIndex.insert(r.name, int(s.resources.size()));
    s.resources.push_back(&r);
  }
  if (s.subresourced) {
    s.firstLeaf.resize(s.resources.size(), -1);
    s.parentOf.resize(s.resources.size(), -1);
  }
}

// Finishes one pass's read or write list in place: a name that was not declared is a standard
// import by now or is reported and dropped, and so is a name listed twice.
void resolveList(CompileState& s, const PassDesc& p, const std::vector<std::string>& names,
                 std::vector<int>& ids, const char* verb) {
  size_t kept = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    const int r = ids[i] >= 0 ? ids[i] : s.resourceIndex.find(names[i]);
    if (r < 0) {
      if (!reportUnknownLeaf(s, p, verb, names[i]))
        s.error(ErrorId::graph_undeclared_resource, p.loc,
                "pass " + quoted(p.name) + " " + verb + " undeclared resource " + quoted(names[i]));
      continue;
    }
    if (std::find(ids.begin(), ids.begin() + kept, r) != ids.begin() + kept) {
      s.error(ErrorId::graph_listed_twice, p.loc,
              "pass " + quoted(p.name) + " " + verb + " " + quoted(names[i]) + " twice");
      continue;
    }
    ids[kept++] = r;
  }
  ids.resize(kept);
}

// A modified resource must not also be in the pass's reads or writes (modifying reads the
// previous version and writes the next), nor be history (whose two textures are last frame's and
// this frame's, so there is nothing to update in place). Offending names are reported and dropped.
void checkModifies(CompileState& s, int p) {
  const PassDesc& pass = s.graph->passes[size_t(p)];
  std::vector<int>& mods = s.passModifies[size_t(p)];
  size_t kept = 0;
  for (int r : mods) {
    const ResourceDesc& res = *s.resources[size_t(r)];
    auto listed = [r](const std::vector<int>& ids) {
      return std::find(ids.begin(), ids.end(), r) != ids.end();
    };
    const char* also = listed(s.passReads[size_t(p)])    ? "reads"
                       : listed(s.passWrites[size_t(p)]) ? "writes"
                                                         : nullptr;
    if (also) {
      s.error(ErrorId::graph_listed_twice, pass.loc,
              "pass " + quoted(pass.name) + " both " + also + " and modifies " + quoted(res.name) +
                  "; \"modifies\" alone reads the previous version and writes the next");
      continue;
    }
    if (res.history) {
      s.error(ErrorId::graph_modify_history, pass.loc,
              "pass " + quoted(pass.name) + " modifies history resource " + quoted(res.name) +
                  "; a pass that reads and writes a history resource lists it in \"reads\" and "
                  "\"writes\"");
      continue;
    }
    mods[kept++] = r;
  }
  mods.resize(kept);
}

void declarePasses(CompileState& s) {
  const Graph& g = *s.graph;
  const int n = s.passCount();
  s.writer.assign(s.resources.size(), -1);
  s.readBeforeWriter.assign(s.resources.size(), 0);
  std::vector<char> readSoFar(s.resources.size(), 0);  // imports read by passes declared so far
  NameTable passIndex;
  passIndex.reserve(g.passes.size());

  for (int p = 0; p < n; ++p) {
    const PassDesc& pass = g.passes[p];
    if (pass.name.empty())
      s.error(ErrorId::graph_empty_name, pass.loc, "pass with an empty name");
    else if (passIndex.insert(pass.name, p) != p)
      s.error(ErrorId::graph_duplicate_pass, pass.loc,
              "pass " + quoted(pass.name) + " is declared twice");

    resolveList(s, pass, pass.reads, s.passReads[p], "reads");
    resolveList(s, pass, pass.writes, s.passWrites[p], "writes");
    if (!pass.modifies.empty()) resolveList(s, pass, pass.modifies, s.passModifies[p], "modifies");
    expandWholeAccess(s, p);
    if (!pass.modifies.empty()) checkModifies(s, p);
    if (pass.writes.empty() && pass.modifies.empty() && !pass.sideEffect)
      s.error(ErrorId::graph_no_writes, pass.loc,
              "pass " + quoted(pass.name) +
                  " writes nothing and has no side effect, so it can never run; "
                  "give it a write or mark it side_effect");

    for (int r : s.passReads[p])
      if (s.resources[r]->imported) readSoFar[r] = 1;
    for (int r : s.passWrites[p]) {
      const ResourceDesc& res = *s.resources[r];
      if (res.imported && s.writer[r] < 0) s.readBeforeWriter[r] = readSoFar[r];
      if (s.writer[r] >= 0) {
        if (reportMixedWriters(s, p, s.writer[r], r)) continue;
        s.error(ErrorId::graph_two_writers, pass.loc,
                "resource " + quoted(res.name) + " is written by both " +
                    quoted(g.passes[s.writer[r]].name) + " and " + quoted(pass.name) +
                    ", and nothing orders the two writes; if " + quoted(pass.name) +
                    " updates the other's result, list " + quoted(res.name) +
                    " in its \"modifies\"; if it needs the previous frame's, mark " +
                    quoted(res.name) + " history");
        continue;
      }
      s.writer[r] = p;
      const std::vector<int>& reads = s.passReads[p];
      if (!res.history && std::find(reads.begin(), reads.end(), r) != reads.end())
        s.error(ErrorId::graph_self_dependency, pass.loc,
                "pass " + quoted(pass.name) + " reads and writes " + quoted(res.name) +
                    "; list it in \"modifies\" to update it in place, mark it history to read "
                    "the previous frame's, or write a new resource");
    }
  }
}

// Needs every writer known, so it runs after all passes are declared.
void checkReadsHaveWriters(CompileState& s) {
  const Graph& g = *s.graph;
  for (int p = 0; p < s.passCount(); ++p)
    for (int r : s.passReads[p]) {
      const ResourceDesc& res = *s.resources[r];
      if (s.writer[r] < 0 && !res.imported && !res.history)
        s.error(ErrorId::graph_unwritten_read, g.passes[p].loc,
                "pass " + quoted(g.passes[p].name) + " reads " + quoted(res.name) +
                    ", which no pass writes and which is not imported");
    }
  for (int r = 0; r < s.resourceCount(); ++r)
    if (s.resources[r]->history && s.writer[r] < 0)
      s.error(ErrorId::graph_history_no_writer, s.resources[r]->loc,
              "history resource " + quoted(s.resources[r]->name) +
                  " has no writer; a history resource needs exactly one");
}

void checkOutputs(CompileState& s) {
  const Graph& g = *s.graph;
  for (const std::string& name : g.outputs) {
    const int r = s.resourceIndex.find(name);
    if (r < 0) {
      s.error(ErrorId::graph_unknown_output, graphLoc(g),
              "output " + quoted(name) + " is not a declared resource");
      continue;
    }
    // A texture with levels or layers is an output through each of them.
    const int leaves = s.leafCount(r);
    for (int k = 0; k < std::max(1, leaves); ++k) {
      const int o = leaves ? s.firstLeaf[size_t(r)] + k : r;
      if (std::find(s.outputs.begin(), s.outputs.end(), o) != s.outputs.end()) continue;
      s.outputs.push_back(o);
      if (s.writer[o] < 0 && !s.resources[o]->imported)
        s.error(ErrorId::graph_output_never_written, s.resources[o]->loc,
                "output " + quoted(s.resources[o]->name) + " is never written");
    }
  }
}

}  // namespace

std::string quoted(std::string_view name) {
  std::string out;
  out.reserve(name.size() + 2);
  out += '\'';
  out += name;
  out += '\'';
  return out;
}

void validate(CompileState& s) {
  checkViewport(s);
  declareResources(s);
  lookUpNames(s);
  declarePasses(s);
  checkReadsHaveWriters(s);
  checkOutputs(s);
}

}  // namespace fx::graph::detail
