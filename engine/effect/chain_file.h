// Loading chain files and checking them against the effects they name.
#pragma once

#include "engine/effect/chain.h"
#include "engine/effect/library.h"

namespace fx::effect {

// On errors, `partial` (when given) receives what did parse, so that later checks can still run
// on it and report their errors in the same run (fxgraph validate).
[[nodiscard]] Result<Chain> parseChain(const json::Document& doc, Chain* partial = nullptr);

// Loads every entry's effect and turns its "params" into values: unknown parameters and wrong
// types are errors; values out of range are clamped and reported in `warnings`.
[[nodiscard]] Status resolveChain(Chain& chain, EffectLibrary& library,
                                  std::vector<Warning>* warnings);
// One entry of resolveChain(), whose file parameters start at `chainDir`.
[[nodiscard]] Status resolveEntry(ChainEntry& entry, const std::string& chainDir,
                                  EffectLibrary& library, std::vector<Warning>* warnings);

}  // namespace fx::effect
