// Compiling a pass's program through the cache, with the driver's log mapped back to the user's
// GLSL files and lines (engine/effect/glsl_source.h).
#pragma once

#include <string>

#include "engine/core/error.h"
#include "engine/effect/program.h"
#include "engine/gl/program_cache.h"

namespace fx::gl {

// `label` names the program in driver messages; `at` is the pass, for errors without a line.
[[nodiscard]] Result<const CachedProgram*> compileProgram(ProgramCache& cache,
                                                          const effect::PassProgram& program,
                                                          effect::PassMode mode,
                                                          const std::string& label, SourceLoc at);

}  // namespace fx::gl
