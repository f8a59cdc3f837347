// Chain files written back (the viewer's "Save"): stable, diff-friendly JSON that readChain()
// reads into an equal chain. Paths are written relative to the file being written.
#pragma once

#include <string>

#include "engine/core/error.h"
#include "engine/core/json_doc.h"
#include "engine/effect/chain.h"
#include "engine/effect/library.h"

namespace fx::effect {

struct ChainWriteOptions {
  std::string description;  // written first when not empty (chains carry one for readers)
};

// The chain as a JSON value for a file at `path`. Needs the entries' effects (from `library`)
// to write parameter values by type: enums by choice name, bools as booleans, files as paths.
[[nodiscard]] Result<json::Value> chainToJson(const Chain& chain, const std::string& path,
                                              EffectLibrary& library,
                                              const ChainWriteOptions& options = {});

// chainToJson() pretty-printed and written to `path` (through a temp file and a rename, so a
// watcher never sees half a file).
[[nodiscard]] Status writeChainFile(const Chain& chain, const std::string& path,
                                    EffectLibrary& library, const ChainWriteOptions& options = {});

// A path as written in a file in `dir`: relative to it, '/'-separated.
[[nodiscard]] std::string relativePath(const std::string& path, const std::string& dir);

}  // namespace fx::effect
