// Shared by the libFuzzer harnesses (tools/fuzz.sh builds and runs them; docs/reliability.md):
// the repository's folders, a scratch folder of the process's own, and input as text or a file.
//
// A harness calls the same entry point the command line calls for one kind of file and checks
// nothing itself: the sanitizers (address, undefined behaviour, leaks) and libFuzzer's own
// timeout and memory limit are the checks, so a crash, a hang or a runaway allocation is a
// finding. Errors are formatted, as fxgraph prints them, so their text is exercised too.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/core/error.h"

namespace fx::fuzz {

// The source tree the harness was built from (its effects, assets and test files).
inline const std::string kSourceDir = FX_SOURCE_DIR;

inline std::string text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A fresh folder under /tmp for this process, removed at exit by the static's destructor. (An
// atexit() handler registered while the static was being made ran after the static was
// destroyed: a use after free at every harness's exit.)
struct ScratchDir {
  std::string path = "/tmp/fxgraph-fuzz-XXXXXX";
  ScratchDir() {
    if (!mkdtemp(path.data())) std::abort();
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

inline const std::string& scratchDir() {
  static const ScratchDir dir;
  return dir.path;
}

inline void writeFile(const std::string& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
}

// Formats the errors of a failed result, as fxgraph would print them.
template <class T>
void consume(const Result<T>& r) {
  if (!r) {
    const std::string printed = formatErrors(r.errors());
    if (printed.empty()) std::abort();  // a failure must say why
  }
}

}  // namespace fx::fuzz
