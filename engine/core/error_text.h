// Values from users' files as messages quote them. Error::str() escapes control characters of
// every message (engine/core/error.cpp); these are for the values inside a message, where a
// line break must not stay one either.
#pragma once

#include <string>
#include <string_view>

namespace fx {

// "'" + value + "'" with every control character escaped ("\\n", "\\x1b", "\\0"), so a value
// can neither forge a line of its own nor send escape sequences to a terminal, nor cut the
// output at a NUL.
[[nodiscard]] std::string quoteValue(std::string_view value);
// The escaping of quoteValue() without the quotes.
[[nodiscard]] std::string escapeControls(std::string_view text);

}  // namespace fx
