// Runs the real `fxgraph` binary from tests: exit code, stdout and stderr, in a scratch folder
// that belongs to this test process.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/test_files.h"

namespace fx::test {

struct CliRun {
  int code = -1;
  std::string out, err;
};

inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    fs::path d = fs::temp_directory_path() / ("fxgraph_test_" + std::to_string(getpid()));
    fs::create_directories(d);
    std::atexit([] {
      std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                  ("fxgraph_test_" + std::to_string(getpid())));
    });
    return d;
  }();
  return dir;
}

// Writes `text` to scratchDir()/name (creating folders) and returns the path.
inline std::string writeScratch(const std::string& name, const std::string& text) {
  const std::filesystem::path p = scratchDir() / name;
  writeFile(p, text);
  return p.string();
}

// `args` is appended to the binary's path as shell words.
inline CliRun runCli(const std::string& binary, const std::string& args) {
  const auto out = scratchDir() / "stdout", err = scratchDir() / "stderr";
  const std::string cmd =
      "'" + binary + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

// Whether `part` occurs in `s`: what CLI tests check stdout and stderr with.
inline bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

#ifdef FXGRAPH_CLI
// This build's fxgraph binary, run with `args` (shell words).
inline CliRun fxgraph(const std::string& args) { return runCli(FXGRAPH_CLI, args); }
#endif

}  // namespace fx::test
