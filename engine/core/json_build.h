// Builds a Document's values and their source offsets in one pass over the text, through
// nlohmann's SAX interface (internal to engine/core/json_doc.cpp).
//
// nlohmann's own parser keeps no positions, and a second scan that stored each value's offset
// under its JSON pointer string cost a string and a hash node per value. Here the SAX handler
// walks a cursor through the same text as the events arrive (each event is one token nlohmann has
// already checked), and keeps each value's offsets in a flat array laid out so that a value's
// children are contiguous: member i of an object, or element i of an array, is entry
// `children + i`. A Node finds its own entry that way, with no look-up by pointer.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"

namespace fx::json::detail {

// Where one value is in the text. Offsets fit 32 bits: a document is at most limits::kJsonBytes.
struct Entry {
  uint32_t value = 0;     // the value's first character
  uint32_t key = 0;       // its key's opening quote; `value` for array elements and the root
  uint32_t children = 0;  // the entry of its first member or element (objects and arrays)
};

struct Built {
  Value root;
  std::vector<Entry> entries;
  uint32_t rootEntry = 0;
};

// Parses `text` (which precheckText has passed) into `out`. Errors: syntax (json_syntax), numbers
// beyond a double (json_number_range), duplicate keys (json_duplicate_key, at the second key,
// naming the first) and values nested deeper than kMaxDepth (json_too_deep).
[[nodiscard]] Status build(std::string_view text, const std::string& file, Built* out);

}  // namespace fx::json::detail
