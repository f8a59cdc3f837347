// Loading chain files and checking them against the effects they name.
#pragma once

#include "engine/effect/chain.h"
#include "engine/effect/library.h"

namespace fx::effect {

[[nodiscard]] Result<Chain> parseChain(const json::Document& doc);

// Loads every entry's effect and turns its "params" into values: unknown parameters and wrong
// types are errors; values out of range are clamped and reported in `warnings`.
[[nodiscard]] Status resolveChain(Chain& chain, EffectLibrary& library,
                                  std::vector<Warning>* warnings);

}  // namespace fx::effect
