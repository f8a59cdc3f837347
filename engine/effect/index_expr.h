// Index expressions of repeated passes: "i-1", "N-2-i", "2*i+1". Integers, `i` (the iteration),
// `N` (the count), + - * and parentheses. Parsed at load so typos are reported with a location.
#pragma once

#include <optional>
#include <string>

namespace fx::effect {

// The value for iteration i of n, or nullopt with `error` set when the text is not an expression.
// Parentheses and unary minus nest at most limits::kIndexExprDepth deep, so the recursive
// descent's stack stays bounded; `tooDeep` (when given) says that this was the failure.
[[nodiscard]] std::optional<long> evalIndexExpr(const std::string& text, long i, long n,
                                                std::string* error, bool* tooDeep = nullptr);

}  // namespace fx::effect
