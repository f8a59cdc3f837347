// Loading effect files: effects/NAME/effect.json (docs/effect-format.md).
#pragma once

#include <string>

#include "engine/core/json_doc.h"
#include "engine/effect/effect.h"

namespace fx::effect {

// `expectedName` is the folder name the effect was found under; "" accepts any "name".
[[nodiscard]] Result<EffectDesc> loadEffectFile(const std::string& path,
                                                const std::string& expectedName = "");
[[nodiscard]] Result<EffectDesc> parseEffect(const json::Document& doc,
                                             const std::string& expectedName = "");

// Cross-references inside one effect: inputs naming earlier passes, history of known outputs,
// declared textures, repeat counts naming int parameters, sizes relative to real inputs.
[[nodiscard]] Status checkEffectReferences(const EffectDesc& effect);

}  // namespace fx::effect
