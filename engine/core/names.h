// "Did you mean ...?" suggestions for misspelt keys, formats, resource names and the like.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fx {

// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions), ignoring ASCII
// case, so "raeds" is one edit from "reads" and "RGBA16F" none from "rgba16f".
[[nodiscard]] int editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word`, if it is close enough to be a plausible typo: at most a third
// of the longer word's length in edits (and at least one edit is always allowed). Ties go to
// the earliest candidate, so callers control the preference by order.
[[nodiscard]] std::optional<std::string> closestName(
    std::string_view word, const std::vector<std::string_view>& candidates);

// "; did you mean 'reads'?" when a close candidate exists, else "". Append it to a message.
[[nodiscard]] std::string didYouMean(std::string_view word,
                                     const std::vector<std::string_view>& candidates);
[[nodiscard]] std::string didYouMean(std::string_view word,
                                     const std::vector<std::string>& candidates);

// "a, b, c": names listed in a message.
[[nodiscard]] std::string joinNames(const std::vector<std::string>& names);

// "'a', 'b', 'c'" for "expected one of ..." messages.
[[nodiscard]] std::string quotedList(const std::vector<std::string_view>& names);

}  // namespace fx
