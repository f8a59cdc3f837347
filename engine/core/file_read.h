// Whole-file reads for every reader of user files (JSON, GLSL, .cube, images, glTF): only
// regular files are opened, never a FIFO, a tty or a device, which could block forever or never
// end, and a file above its reader's size limit (engine/core/limits.h) is refused before reading.
#pragma once

#include <string>

#include "engine/core/error.h"

namespace fx {

// A path no longer than limits::kPathBytes whose names between slashes are at most
// limits::kPathComponentBytes each; an error at `path` otherwise. The OS would refuse such a
// path too, but std::filesystem's throwing calls turn that refusal into an exception.
[[nodiscard]] Status checkPathLimits(const std::string& path);

// The bytes of the regular file at `path`, at most `maxBytes` of them. `what` names the file in
// messages ("LUT file"). Errors are at `path`: file_unreadable (missing, unreadable, a
// directory), file_not_regular, file_too_large, or the path limits.
[[nodiscard]] Result<std::string> readRegularFile(const std::string& path, size_t maxBytes,
                                                  const char* what = "file");

}  // namespace fx
