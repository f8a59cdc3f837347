// fxgraph: the command-line face of the engine. Each subcommand is one file with a register
// function; add it to kCommands and it gets parsing, --help and exit codes from here.
#include <CLI/CLI.hpp>
#include <vector>

#include "tools/fxgraph/command.h"

namespace {

constexpr fx::cli::RegisterFn kCommands[] = {
    fx::cli::registerPlan,  fx::cli::registerRender,   fx::cli::registerValidate,
    fx::cli::registerBench, fx::cli::registerFrontier,
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fxgraph: compile, render and check data-driven post-processing chains", "fxgraph"};
  app.set_version_flag("--version", std::string("fxgraph ") + fx::cli::kVersion);
  app.require_subcommand(1);
  app.footer("Exit codes: 0 success, 1 bad input (file:line:col: error: ...), 2 wrong usage.");

  std::vector<fx::cli::Command> commands;
  for (fx::cli::RegisterFn registerCommand : kCommands) commands.push_back(registerCommand(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive as "errors" with exit code 0; anything else is wrong usage.
    return app.exit(e) == 0 ? fx::cli::kOk : fx::cli::kUsage;
  }
  for (const fx::cli::Command& command : commands)
    if (command.app->parsed()) return command.run();
  return fx::cli::kUsage;
}
