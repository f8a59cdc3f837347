// Loading chain files and checking them against the effects they name.
#pragma once

#include <string>

#include "engine/effect/chain.h"
#include "engine/effect/library.h"

namespace fx::effect {

[[nodiscard]] Result<Chain> loadChainFile(const std::string& path);
[[nodiscard]] Result<Chain> parseChain(const json::Document& doc);

// Loads every entry's effect and turns its "params" into values: unknown parameters and wrong
// types are errors; values out of range are clamped and reported in `warnings`.
[[nodiscard]] Status resolveChain(Chain& chain, EffectLibrary& library,
                                  std::vector<Warning>* warnings);

// True when the file looks like a chain (an object with "effects"), for commands that accept
// chains and raw graphs alike.
[[nodiscard]] bool looksLikeChain(const json::Document& doc);

}  // namespace fx::effect
