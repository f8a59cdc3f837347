// The pieces every `fxgraph` subcommand shares. A subcommand lives in its own file and exposes
// one register function; main.cpp lists them in kCommands.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "engine/core/error.h"
#include "engine/graph/plan.h"

namespace fx::cli {

inline constexpr const char* kVersion = FXGRAPH_VERSION;  // project()'s, from CMakeLists.txt

// Exit codes (docs/architecture.md, "Command line"): success, bad input (errors on stderr as
// file:line:col), wrong usage.
enum ExitCode : int { kOk = 0, kBadInput = 1, kUsage = 2 };

// A registered subcommand: its CLI11 app, and what to run once parsing succeeded.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

using RegisterFn = Command (*)(CLI::App& root);

// One per subcommand file.
Command registerPlan(CLI::App& root);
Command registerRender(CLI::App& root);
Command registerValidate(CLI::App& root);
Command registerBench(CLI::App& root);
Command registerFrontier(CLI::App& root);

// Prints each error as `file:line:col: error: message` on stderr; returns kBadInput.
int reportErrors(const Errors& errors);

// --size WxH, checked while parsing (so "0x0" or "abc" is a usage error, exit 2). `width` and
// `height` stay 0 when the option is absent.
struct SizeArg {
  int width = 0, height = 0;
};
CLI::Option* addSizeOption(CLI::App& app, SizeArg& size, const std::string& help);

// --no-fuse: run every pass on its own instead of fusing pointwise runs (docs/compiler.md,
// "Pointwise fusion"). Every command that expands a chain has it.
CLI::Option* addNoFuseFlag(CLI::App& app, bool& noFuse);
// --alias descriptor|view-class: how the compiler lets resources share memory (docs/compiler.md,
// "View classes"); absent: view-class.
CLI::Option* addAliasOption(CLI::App& app, graph::AliasStrategy& alias);
// --no-tile: run tiled passes untiled (docs/compiler.md, "Shared-memory tiling").
CLI::Option* addNoTileFlag(CLI::App& app, bool& noTile);
// --no-levels: every output an effect declares as a mip level or an array layer ("level") is a
// texture of its own.
CLI::Option* addNoLevelsFlag(CLI::App& app, bool& noLevels);

}  // namespace fx::cli
