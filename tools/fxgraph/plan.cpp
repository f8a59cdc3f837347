// fxgraph plan FILE [--size WxH] [--json|--dot] [--check GOLDEN.json] [--why NAME] [--scene F]
//               [--camera N] [--time T] [--alias descriptor|view-class]
//
// Compiles a raw graph or a chain without GL and prints the plan: a table by default, the plan
// JSON with --json, Graphviz with --dot. --check compares against a golden plan JSON instead and
// prints the differences. A chain with a scene plans its scene pass and masks as `render` runs
// them, with the bounds of masked and area passes for the camera at that time.
#include <cstdio>
#include <memory>

#include "engine/core/json_doc.h"
#include "engine/graph/graph_file.h"
#include "engine/graph/plan.h"
#include "engine/graph/plan_diff.h"
#include "engine/graph/plan_dot.h"
#include "engine/graph/plan_json.h"
#include "engine/graph/plan_text.h"
#include "engine/graph/plan_why.h"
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
  std::string why;
  std::string scene;
  int camera = -1;
  double time = 0.0;
  bool noFuse = false;
  bool noTile = false;
  bool noLevels = false;
  graph::AliasStrategy alias = graph::AliasStrategy::viewClass;
};

Result<graph::Plan> planFile(const PlanArgs& args) {
  graph::CompileOptions options;
  options.viewportWidth = args.size.width;
  options.viewportHeight = args.size.height;
  options.alias = args.alias;
  // Read once. A valid graph file is read without a document (graph::readGraphFast: a
  // 100,000-pass file in a fraction of the time); a chain, or a graph with an error, through one,
  // from which come the kind and then the graph or the chain.
  Result<std::string> text = json::readTextFile(args.file);
  if (!text) return text.errors();
  if (!namedAsChain(args.file))
    if (std::optional<graph::Graph> graph = graph::readGraphFast(text.value(), args.file))
      return graph::compile(*graph, options);
  Result<json::Document> doc = json::Document::parse(std::move(text).value(), args.file);
  if (!doc) return doc.errors();
  if (detectInputKind(doc.value()) == InputKind::graph) {
    Result<graph::Graph> graph = graph::graphFromDocument(doc.value());
    if (!graph) return graph.errors();
    return graph::compile(graph.value(), options);
  }
  Result<ChainInput> in = loadChainInput(effect::ChainSource::document(doc.value()), args.scene,
                                         !args.noFuse, !args.noTile, !args.noLevels);
  if (!in) return in.errors();
  if (options.viewportWidth == 0)
    defaultSceneSize(in.value(), args.camera, &options.viewportWidth, &options.viewportHeight);
  Result<graph::Plan> plan = graph::compile(in->chain.graph, options);
  if (!plan) return plan.errors();
  if (Status st = annotateBounds(plan.value(), in.value(), args.camera, args.time); !st)
    return st.errors();
  return plan;
}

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
  Result<graph::Plan> plan = planFile(args);
  if (!plan) {
    Result<json::Document> doc = json::Document::load(args.file);
    if (doc && detectInputKind(doc.value()) == InputKind::chain)
      return reportChainFailure(effect::ChainSource::document(doc.value()), planScene(args.scene),
                                plan.errors());
    return reportErrors(plan.errors());
  }

  if (!args.golden.empty()) return check(plan.value(), args);
  if (!args.why.empty()) {
    Result<std::string> text = graph::explainInPlan(plan.value(), args.why);
    if (!text) return reportErrors(text.errors());
    std::fputs(text->c_str(), stdout);
    return kOk;
  }
  const std::string out = args.json  ? graph::planToJsonText(plan.value())
                          : args.dot ? graph::planToDot(plan.value())
                                     : graph::planToText(plan.value());
  std::fputs(out.c_str(), stdout);
  return kOk;
}

}  // namespace

Command registerPlan(CLI::App& root) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* app =
      root.add_subcommand("plan", "Compile a chain or graph file without GL and print its plan");
  app->add_option("FILE", args->file, "Chain file, or raw graph file (docs/graph-format.md)")
      ->required();
  addSizeOption(*app, args->size, "Viewport size; default: the file's \"viewport\" or 1920x1080");
  addNoFuseFlag(*app, args->noFuse);
  addNoTileFlag(*app, args->noTile);
  addNoLevelsFlag(*app, args->noLevels);
  addAliasOption(*app, args->alias);
  auto* json = app->add_flag("--json", args->json, "Print the plan as JSON (the golden format)");
  auto* dot = app->add_flag("--dot", args->dot, "Print the plan as Graphviz DOT");
  auto* golden = app->add_option("--check", args->golden,
                                 "Compare with a golden plan JSON: exit 0 if equal, else print "
                                 "the differences and exit 1");
  golden->type_name("GOLDEN.json");
  auto* why = app->add_option("--why", args->why,
                              "Explain why a pass runs or is culled, and where a resource lives");
  why->type_name("NAME");
  app->add_option("--scene", args->scene, "glTF scene instead of the chain's \"scene\"")
      ->type_name("FILE");
  app->add_option("--camera", args->camera,
                  "glTF camera for the bounds of masked passes; default: the first, or one "
                  "framing the scene")
      ->type_name("N");
  app->add_option("--time", args->time, "Animation time in seconds for those bounds (default 0)")
      ->type_name("T");
  json->excludes(dot);
  golden->excludes(json)->excludes(dot);
  why->excludes(json)->excludes(dot)->excludes(golden);
  return Command{app, [args] { return run(*args); }};
}

}  // namespace fx::cli
