// Deterministic, diff-friendly JSON text for files people read and keep under version control
// (plan goldens, --json output).
#pragma once

#include <string>

#include "engine/core/json_doc.h"

namespace fx::json {

// Two-space indentation, keys in the value's order, one member per line. Arrays of scalars stay
// on one line while they fit in `inlineWidth` columns, so `"reads": ["a", "b"]` reads naturally
// and a change to one name changes one line. Ends with a newline. Never throws: invalid UTF-8 in
// strings is replaced with U+FFFD.
[[nodiscard]] std::string dumpPretty(const Value& value, int inlineWidth = 100);

}  // namespace fx::json
