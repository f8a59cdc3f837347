// Phase 7, notes: what the plan's reader should know that is not an error (docs/compiler.md,
// "Notes").
//
//   - A pass whose only writes are imports that are not outputs is culled when no live pass reads
//     what it writes. That is legal (the scene pass renders only the buffers read) but, for any
//     other pass, usually a forgotten output or side effect, so the plan warns and names it.
//   - A history resource culled with its loop (read only by its own writer, which nothing else
//     needs) gets a note, so a missing TAA or feedback effect is explained rather than silent.
#include <algorithm>

#include "engine/graph/compile_state.h"

namespace fx::graph::detail {
namespace {

bool isOutput(const CompileState& s, int r) {
  return std::find(s.outputs.begin(), s.outputs.end(), r) != s.outputs.end();
}

void warnImportOnlyWrites(const CompileState& s, const PlanPass& pass, Plan& plan) {
  if (!pass.culled || pass.sideEffect || pass.kind == PassKind::scene) return;
  std::vector<std::string> imports;
  for (const auto* list : {&pass.writes, &pass.modifies})
    for (int r : *list) {
      if (!plan.resources[size_t(r)].imported || isOutput(s, r)) return;
      imports.push_back(quoted(plan.resources[size_t(r)].name));
    }
  if (imports.empty()) return;
  std::string names;
  for (size_t i = 0; i < imports.size(); ++i) names += (i ? ", " : "") + imports[i];
  PlanNote& note = plan.notes.emplace_back();
  note.kind = PlanNote::Kind::warning;
  note.loc = pass.loc;
  note.text = "pass " + quoted(pass.name) + " writes only imports (" + names +
              ") that are not outputs and that no live pass reads, so it is culled; list them in "
              "\"outputs\" or mark the pass side_effect";
}

}  // namespace

void addNotes(const CompileState& s, Plan& plan) {
  for (const PlanPass& pass : plan.passes)
    if (pass.culled) warnImportOnlyWrites(s, pass, plan);
  for (int r = 0; r < int(plan.resources.size()); ++r) {
    const PlanResource& res = plan.resources[size_t(r)];
    if (!res.history || !res.culled || s.writer[size_t(r)] < 0) continue;
    PlanNote& note = plan.notes.emplace_back();
    note.loc = res.loc;
    note.text = "history resource " + quoted(res.name) + " is culled with its loop: its writer " +
                quoted(s.graph->passes[size_t(s.writer[size_t(r)])].name) +
                " reaches no output or side effect, so next frame nobody would read it";
  }
}

}  // namespace fx::graph::detail
