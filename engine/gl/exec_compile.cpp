#include "engine/gl/exec_compile.h"

#include "engine/effect/glsl_source.h"
#include "engine/effect/glsl_wrap.h"

namespace fx::gl {

Result<const CachedProgram*> compileProgram(ProgramCache& cache, const effect::PassProgram& program,
                                            effect::PassMode mode, const std::string& label,
                                            SourceLoc at) {
  std::string rawLog;
  auto compiled = cache.get(effect::wrapShader(program, mode), mode == effect::PassMode::compute,
                            label, &rawLog);
  if (compiled) return compiled;
  if (rawLog.empty()) return compiled.errors();
  return effect::mapCompileLog(rawLog, program.source, at);
}

}  // namespace fx::gl
