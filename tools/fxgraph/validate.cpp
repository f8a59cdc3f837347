// fxgraph validate FILE... [--no-gl]
//
// Checks effect, chain and raw graph files against their formats, expands chains, compiles
// graphs, and compiles every shader in both execution modes on a headless context, so GLSL
// errors come back at the user's file and line. Every problem is printed; exit 1 if any.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "engine/core/image.h"
#include "engine/core/json_doc.h"
#include "engine/effect/chain_annotate.h"
#include "engine/effect/chain_file.h"
#include "engine/effect/chain_load.h"
#include "engine/effect/effect_file.h"
#include "engine/effect/library.h"
#include "engine/gl/context.h"
#include "engine/gl/executor.h"
#include "engine/graph/graph_file.h"
#include "tools/fxgraph/command.h"
#include "tools/fxgraph/plan_input.h"

namespace fx::cli {
namespace {

namespace fs = std::filesystem;

struct ValidateArgs {
  std::vector<std::string> files;
  bool noGl = false;
  bool noFuse = false;
};

// A GLSL error without the "[pass 'x', compute mode...]" that engine/gl/exec_compile.cpp adds,
// with its location: what makes the errors of the two modes the same error.
std::string withoutMode(const Error& e) { return e.str().substr(0, e.str().rfind(" [pass '")); }

// Adds `e`, or marks the error it repeats from the other mode as one of both modes.
void addModeError(Errors& errors, const Error& e) {
  for (Error& old : errors) {
    if (old.str() == e.str()) return;
    if (withoutMode(old) != withoutMode(e)) continue;
    const size_t at = old.message.rfind(" compute mode");
    if (at != std::string::npos && old.message.rfind(" [pass '") < at)
      old.message.replace(at, 13, " compute and fragment modes");
    return;
  }
  errors.push_back(e);
}

// Compiles every pass of an expanded chain, as compute and as fragment. An error both modes
// have is listed once, naming both.
Errors compileShaders(const effect::ExpandedChain& expanded) {
  Errors errors;
  for (effect::PassMode mode : {effect::PassMode::compute, effect::PassMode::fragment}) {
    const effect::ExpandedChain chain = effect::withMode(expanded, mode);
    auto plan = graph::compile(chain.graph, {64, 64});
    if (!plan) return plan.errors();
    gl::Executor executor;
    gl::ExecutorOptions options;
    options.timers = false;
    options.shadersOnly = true;
    if (Status st = executor.prepare(plan.value(), chain, options); !st)
      for (const Error& e : st.errors()) addModeError(errors, e);
  }
  return errors;
}

Errors validateEffect(const std::string& path, bool gl) {
  const fs::path file(path);
  // "effect.json" alone is the one in the working directory, whose folder names the effect.
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code ec;
  const std::string name = fs::weakly_canonical(dir, ec).filename().string();
  auto effect = effect::loadEffectFile(path, name);
  if (!effect) return effect.errors();
  if (!gl) return {};
  // One instance with default parameters, found through the effect's own parent folder.
  effect::Chain chain;
  chain.file = path;
  effect::ChainEntry entry;
  entry.effect = name;
  entry.loc = {path, 1, 1};
  chain.entries.push_back(entry);
  auto expanded = effect::resolveAndExpand(std::move(chain),
                                           {(dir / "..").lexically_normal().generic_string()});
  if (!expanded) return expanded.errors();
  return compileShaders(expanded.value());
}

// What a file's check adds besides its errors: warnings printed, and a note printed after them.
struct Extra {
  size_t warnings = 0;
  std::vector<std::string> notes;
};

Errors validateChain(const json::Document& doc, bool gl, bool fuse, Extra& extra) {
  auto in = loadChainInput(effect::ChainSource::document(doc), "", fuse);
  if (!in) {
    // Loading stops at the first stage with errors; the chain checks run every stage that can
    // run, so that all their errors and warnings come out in this one run, and say what was left.
    effect::ChainCheckOptions options;
    options.expand.fuse = fuse;
    options.sceneMasks = sceneMaskNames;
    options.laterChecks = "the graph and shader checks";
    effect::ChainReport report = effect::checkChain(effect::ChainSource::document(doc),
                                                    effect::defaultEffectPath(), options);
    report.add(in.errors());
    for (const effect::Warning& w : report.warnings) std::fprintf(stderr, "%s\n", w.str().c_str());
    extra.warnings += report.warnings.size();
    extra.notes = report.notes;
    return report.errors;
  }
  const effect::ExpandedChain& chain = in->chain;
  for (const effect::Warning& w : chain.warnings) std::fprintf(stderr, "%s\n", w.str().c_str());
  extra.warnings += chain.warnings.size();
  auto plan = graph::compile(chain.graph);
  if (!plan) return plan.errors();
  // The chain's input image is what `render` and `bench` read instead of the scene: a file that
  // cannot be loaded is an error at the chain's "input" (docs/reliability.md).
  if (!chain.inputImage.empty())
    if (auto image = loadImage(chain.inputImage, ColorSpace::raw); !image) {
      Errors errors;
      for (const Error& e : image.errors())
        errors.push_back(makeError(e.id, doc.loc("/input"),
                                   "input image '" + chain.inputImage + "': " + e.message));
      return errors;
    }
  return gl ? compileShaders(chain) : Errors{};
}

Errors validateFile(const std::string& path, bool gl, bool fuse, Extra& extra) {
  auto doc = json::Document::load(path);
  if (!doc) return doc.errors();
  if (fs::path(path).filename() == "effect.json") return validateEffect(path, gl);
  if (detectInputKind(doc.value()) == InputKind::chain)
    return validateChain(doc.value(), gl, fuse, extra);
  auto graph = graph::graphFromDocument(doc.value());
  if (!graph) return graph.errors();
  auto plan = graph::compile(graph.value());
  if (!plan) return plan.errors();
  return {};
}

int run(const ValidateArgs& args) {
  std::unique_ptr<gl::HeadlessContext> context;
  if (!args.noGl) {
    auto ctx = gl::HeadlessContext::create();
    if (!ctx) return reportErrors(ctx.errors());
    context = std::move(ctx.value());
  }
  size_t problems = 0, warnings = 0;
  for (const std::string& file : args.files) {
    Extra extra;
    const Errors errors = validateFile(file, context != nullptr, !args.noFuse, extra);
    problems += errors.size();
    warnings += extra.warnings;
    if (!errors.empty()) reportErrors(errors);
    for (const std::string& note : extra.notes) std::fprintf(stderr, "%s\n", note.c_str());
  }
  std::printf("%zu file%s checked, %zu error%s, %zu warning%s\n", args.files.size(),
              args.files.size() == 1 ? "" : "s", problems, problems == 1 ? "" : "s", warnings,
              warnings == 1 ? "" : "s");
  return problems ? kBadInput : kOk;
}

}  // namespace

Command registerValidate(CLI::App& root) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* app = root.add_subcommand(
      "validate", "Check effect, chain and graph files and compile their shaders");
  app->add_option("FILE", args->files, "effect.json, chain or raw graph files")->required();
  app->add_flag("--no-gl", args->noGl, "Skip compiling shaders (no GL context needed)");
  addNoFuseFlag(*app, args->noFuse);
  return Command{app, [args] { return run(*args); }};
}

}  // namespace fx::cli
