// fxgraph plan FILE [--size WxH] [--json|--dot] [--check GOLDEN.json]
//
// Compiles a graph (later also a chain) without GL and prints the plan: a table by default,
// the plan JSON with --json, Graphviz with --dot. --check compares against a golden plan JSON
// instead and prints the differences.
#include <cstdio>
#include <memory>

#include "engine/core/json_doc.h"
#include "engine/graph/plan.h"
#include "engine/graph/plan_diff.h"
#include "engine/graph/plan_dot.h"
#include "engine/graph/plan_json.h"
#include "engine/graph/plan_text.h"
#include "tools/fxgraph/command.h"
#include "tools/fxgraph/plan_input.h"

namespace fx::cli {
namespace {

struct PlanArgs {
  std::string file;
  SizeArg size;
  bool json = false;
  bool dot = false;
  std::string golden;
};

int check(const graph::Plan& plan, const PlanArgs& args) {
  Result<json::Document> golden = json::Document::load(args.golden);
  if (!golden) return reportErrors(golden.errors());
  const std::vector<std::string> diffs =
      graph::diffPlanJson(golden->root().value(), graph::planToJson(plan));
  if (diffs.empty()) {
    std::printf("%s: plan matches %s\n", args.file.c_str(), args.golden.c_str());
    return kOk;
  }
  std::printf("%s: plan differs from %s in %zu place%s:\n", args.file.c_str(), args.golden.c_str(),
              diffs.size(), diffs.size() == 1 ? "" : "s");
  // A size change touches every resource; the first screenful says enough.
  constexpr size_t kMaxShown = 60;
  for (size_t i = 0; i < diffs.size() && i < kMaxShown; ++i)
    std::printf("  %s\n", diffs[i].c_str());
  if (diffs.size() > kMaxShown) std::printf("  ... and %zu more\n", diffs.size() - kMaxShown);
  return kBadInput;
}

int run(const PlanArgs& args) {
  Result<graph::Graph> graph = loadGraphInput(args.file);
  if (!graph) return reportErrors(graph.errors());
  graph::CompileOptions options;
  options.viewportWidth = args.size.width;
  options.viewportHeight = args.size.height;
  Result<graph::Plan> plan = graph::compile(graph.value(), options);
  if (!plan) return reportErrors(plan.errors());

  if (!args.golden.empty()) return check(plan.value(), args);
  const std::string out = args.json  ? graph::planToJsonText(plan.value())
                          : args.dot ? graph::planToDot(plan.value())
                                     : graph::planToText(plan.value());
  std::fputs(out.c_str(), stdout);
  return kOk;
}

}  // namespace

Command registerPlan(CLI::App& root) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* app = root.add_subcommand("plan", "Compile a graph file without GL and print its plan");
  app->add_option("FILE", args->file, "Raw graph file (docs/graph-format.md)")->required();
  addSizeOption(*app, args->size, "Viewport size; default: the file's \"viewport\" or 1920x1080");
  auto* json = app->add_flag("--json", args->json, "Print the plan as JSON (the golden format)");
  auto* dot = app->add_flag("--dot", args->dot, "Print the plan as Graphviz DOT");
  auto* golden = app->add_option("--check", args->golden,
                                 "Compare with a golden plan JSON: exit 0 if equal, else print "
                                 "the differences and exit 1");
  golden->type_name("GOLDEN.json");
  json->excludes(dot);
  golden->excludes(json)->excludes(dot);
  return Command{app, [args] { return run(*args); }};
}

}  // namespace fx::cli
