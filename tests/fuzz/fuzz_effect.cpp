// Effect files (docs/effect-format.md), checked as `fxgraph validate effects/NAME/effect.json`
// checks one without GL: loaded, then one instance with default parameters expanded into a graph
// (repeats, sizes, index expressions, defines, shaders read) and compiled.
//
// The effects of the repository are copied into a scratch search path once. An input whose
// "name" is one of them replaces that effect's effect.json (so its shaders are there) for one
// run; any other input goes to an empty folder "fz" and fails on the name or its shaders.
#include <filesystem>

#include "engine/core/json_doc.h"
#include "engine/effect/chain_load.h"
#include "engine/effect/effect_file.h"
#include "engine/graph/plan.h"
#include "tests/fuzz/fuzz_util.h"

namespace fs = std::filesystem;

namespace {

const std::string& effectsDir() {
  static const std::string dir = [] {
    const std::string out = fx::fuzz::scratchDir() + "/effects";
    fs::copy(fx::fuzz::kSourceDir + "/effects", out, fs::copy_options::recursive);
    fs::create_directories(out + "/fz");
    return out;
  }();
  return dir;
}

// The folder the input goes to: its "name" where that is an effect of the copy, else "fz".
std::string folderFor(const std::string& input) {
  auto doc = fx::json::Document::parse(input, "effect.json");
  if (!doc || !doc->root().isObject()) return "fz";
  const auto name = doc->root().find("name");
  if (!name || !name->isString()) return "fz";
  const std::string s = name->value().get<std::string>();
  std::error_code ec;
  if (s.empty() || s.find_first_of("/.") != std::string::npos ||
      !fs::is_regular_file(fx::fuzz::kSourceDir + "/effects/" + s + "/effect.json", ec))
    return "fz";
  return s;
}

void check(const std::string& folder, const std::string& path) {
  auto effect = fx::effect::loadEffectFile(path, folder);
  fx::fuzz::consume(effect);
  if (!effect) return;
  fx::effect::Chain chain;
  chain.file = fx::fuzz::scratchDir() + "/chain.json";
  fx::effect::ChainEntry entry;
  entry.effect = folder;
  entry.loc = {path, 1, 1};
  chain.entries.push_back(entry);
  auto expanded = fx::effect::resolveAndExpand(std::move(chain), {effectsDir()});
  fx::fuzz::consume(expanded);
  if (!expanded) return;
  fx::fuzz::consume(fx::graph::compile(expanded->graph, {64, 64}));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input = fx::fuzz::text(data, size);
  const std::string folder = folderFor(input);
  const std::string path = effectsDir() + "/" + folder + "/effect.json";
  fx::fuzz::writeFile(path, data, size);
  check(folder, path);
  // Put the effect back, so the next run sees the repository's effects (borrowed shaders read
  // other effects' files).
  std::error_code ec;
  if (folder == "fz")
    fs::remove(path, ec);
  else
    fs::copy_file(fx::fuzz::kSourceDir + "/effects/" + folder + "/effect.json", path,
                  fs::copy_options::overwrite_existing, ec);
  return 0;
}
