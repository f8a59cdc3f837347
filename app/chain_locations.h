// The viewer renders its edited chain from memory: the chain model as ChainWriter writes it,
// parsed with the user's path (ChainModel::document()). Those are not the user's file's lines;
// this maps a location in that text back to the same place in the user's file as last read or
// saved, through the JSON value the location belongs to.
#pragma once

#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"

namespace fx::viewer {

// Where `loc` in `written` is in `original`: the value (or member key) that starts at `loc`, or
// the last one before it, found in `original` by its path from the root, with the index of a
// chain entry ("effects"/i) replaced by origin[i], its index in `original` (-1: an entry added
// since). A value `original` lacks (an edit added it) maps to the nearest enclosing one it has.
// Locations in other files, or without a line, are returned as they are.
[[nodiscard]] SourceLoc originalLoc(const SourceLoc& loc, const json::Document& written,
                                    const json::Document& original, const std::vector<int>& origin);

}  // namespace fx::viewer
