// Chain files (docs/effect-format.md): read, resolved against the repository's effects,
// expanded and compiled, as `fxgraph plan CHAIN` does without a scene. The chain is placed in
// assets/chains/ (never written there), so its relative paths ("scene", "input", LUTs and
// effect_path) reach the repository's own files.
#include "engine/effect/chain_load.h"
#include "engine/graph/plan.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fx::fuzz::kSourceDir + "/assets/chains/fuzz.json";
  auto expanded = fx::effect::loadAndExpandChain(
      fx::effect::ChainSource::text(fx::fuzz::text(data, size), path),
      {fx::fuzz::kSourceDir + "/effects"});
  fx::fuzz::consume(expanded);
  if (!expanded) return 0;
  fx::fuzz::consume(fx::graph::compile(expanded->graph));
  return 0;
}
