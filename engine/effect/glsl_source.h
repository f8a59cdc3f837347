// GLSL files with `#include "file.glsl"` resolved relative to the including file, and `#line`
// directives so that a compiler message points at the user's file and line.
//
// GLSL numbers its source strings instead of naming files: `#line L S` makes the next line line
// L of source string S. ShaderSource::files maps S back to a path; source string 0 is the
// engine's prelude. Mesa reports source string 0 for some errors (undeclared identifiers, for
// one), so the line itself also carries the file: line L of file S is emitted as
// S * kLineStride + L, and mapCompileLog decodes it.
#pragma once

#include <string>

#include "engine/core/error.h"
#include "engine/effect/program.h"

namespace fx::effect {

inline constexpr const char* kPreludeName = "<fxgraph prelude>";
inline constexpr int kLineStride = 100000;

// "#line N S" for line `line` of source string `file`, in the encoding above.
[[nodiscard]] std::string lineDirective(int line, int file);

// Reads `path` and its includes (recursively, each file once per chain of includes; a cycle is
// an error at the #include). The text starts with lineDirective(1, S) for the top file. `files`
// gets kPreludeName at index 0 if it is empty.
[[nodiscard]] Result<ShaderSource> loadGlsl(const std::string& path);

// Turns a GL info log into errors at user locations. Understands Mesa ("1:12(5): error: msg")
// and NVIDIA ("1(12) : error C1008: msg") forms; lines it cannot parse are kept as messages at
// `fallback`.
[[nodiscard]] Errors mapCompileLog(const std::string& log, const ShaderSource& source,
                                   const SourceLoc& fallback);

}  // namespace fx::effect
