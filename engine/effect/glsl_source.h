// GLSL files with `#include "file.glsl"` resolved relative to the including file, and `#line`
// directives so that a compiler message points at the user's file, line and column.
//
// GLSL numbers its source strings instead of naming files: `#line L S` makes the next line line
// L of source string S. ShaderSource::text keeps these directives in that plain meaning (line L
// of files[S]; files[0] is the engine's prelude), so other code can read and paste them. Mesa
// reports source string 0 for some errors (undeclared identifiers, for one), so the driver is
// not trusted with the file: driverText() renumbers every directive so that each line of the
// text is numbered by its own position in the text, and mapCompileLog() reads the file and line
// back from the directive above that position. Line numbers therefore never exceed the text's
// line count, which kMaxGlslExpandedBytes bounds: no encoding can overflow (docs/errors.md,
// "GLSL").
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/limits.h"
#include "engine/effect/program.h"

namespace fx::effect {

inline constexpr const char* kPreludeName = "<fxgraph prelude>";

// Limits on GLSL sources (defined in engine/core/limits.h, named here as the GLSL readers have
// always named them), each checked before the work it bounds (docs/errors.md, "Limits").
inline constexpr int kMaxIncludeDepth = limits::kGlslIncludeDepth;
inline constexpr size_t kMaxGlslFileBytes = limits::kGlslFileBytes;
inline constexpr size_t kMaxGlslExpandedBytes = limits::kGlslExpandedBytes;

// "#line L S\n": the next line is line `line` of source string `file`.
[[nodiscard]] std::string lineDirective(int line, int file);

// Reads `path` and its includes (recursively, each file once per chain of includes; a cycle is
// an error at the #include). The text starts with lineDirective(1, S) for the top file. `files`
// gets kPreludeName at index 0. When `roots` is not empty, the file and every #include must lie
// inside one of these folders (glsl_path_outside otherwise); a top-level file's own errors have
// no line, for the caller to place at the "shader" value.
[[nodiscard]] Result<ShaderSource> loadGlsl(const std::string& path,
                                            const std::vector<std::string>& roots = {});

// The text handed to the driver in place of source.text: each line numbered by its own 1-based
// position in source.text (see above).
[[nodiscard]] std::string driverText(const ShaderSource& source);
// A directive that numbers the engine's own lines (the prelude before the source, and the
// wrapper's main after it) from past the source's last line: `engineLine` 1 is the first.
[[nodiscard]] std::string engineLineDirective(const ShaderSource& source, int engineLine);

// The macros a shader is compiled with besides those its own text defines: (name, value), as
// glsl_wrap.cpp's prelude defines them (FX_COMPUTE, the pass's defines, enum constants).
using MacroList = std::vector<std::pair<std::string, std::string>>;

// Turns a GL info log into errors at user locations. Understands Mesa ("0:12(5): error: msg",
// also "preprocessor error"), NVIDIA ("0(12) : error C1008: msg") and the "ERROR: 0:12: msg"
// form; lines it cannot parse are kept as messages at `fallback`. Mesa's columns count the
// preprocessor's output, where every run of blanks and comments is one space: they are mapped
// back to the user's text, and left out where a macro use before them makes that uncertain.
// Errors on a line already reported are folded into "and N more errors in this shader", as are
// those past the tenth.
[[nodiscard]] Errors mapCompileLog(const std::string& log, const ShaderSource& source,
                                   const SourceLoc& fallback, const MacroList& engineMacros = {});

// The user's location of line `line` (as driverText() numbers it) and column `col` (0: none) of
// `source`: a column of Mesa's compiler, or with `rawColumn` one of its preprocessor, which
// counts the user's own text. `text` receives the user's line. An empty file with a line is the
// engine's line that many past the source; an empty location, a line that is none of these.
[[nodiscard]] SourceLoc userLocation(const ShaderSource& source, long line, long col,
                                     bool rawColumn, const MacroList& engineMacros,
                                     std::string* text = nullptr);

}  // namespace fx::effect
