// Effect parameters: their declarations in effect files and their values in effect and chain
// files, with range clamping.
#pragma once

#include <string>

#include "engine/core/json_doc.h"
#include "engine/effect/effect.h"

namespace fx::effect {

// One entry of an effect's "params" object.
[[nodiscard]] Result<ParamDesc> parseParamDesc(const json::Node& node, const std::string& baseDir);

// A value for `desc` as written in JSON: a number, a boolean, a choice name, an array of
// numbers or a path (resolved against `baseDir`).
[[nodiscard]] Result<ParamValue> parseParamValue(const json::Node& node, const ParamDesc& desc,
                                                 const std::string& baseDir);

// Clamps into [min, max] per component (and ints to integers). Returns a description of the
// change ("3.5 is above the maximum 2; clamped to 2") or "" when the value was in range.
[[nodiscard]] std::string clampParam(ParamValue& value, const ParamDesc& desc);

}  // namespace fx::effect
