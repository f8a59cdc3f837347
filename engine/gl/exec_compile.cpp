#include "engine/gl/exec_compile.h"

#include "engine/core/error_ids.h"
#include "engine/effect/glsl_source.h"
#include "engine/effect/glsl_wrap.h"

namespace fx::gl {
namespace {

bool isCompute(effect::PassMode mode) { return mode == effect::PassMode::compute; }

// The macros the wrapper's prelude defines (glsl_wrap.cpp), so that columns past a use of one
// are left out rather than guessed.
effect::MacroList engineMacros(const effect::PassProgram& program, effect::PassMode mode) {
  effect::MacroList macros{{isCompute(mode) ? "FX_COMPUTE" : "FX_FRAGMENT", "1"}};
  for (const auto& d : program.defines) macros.push_back(d);
  for (const std::string& line : program.enumConstants) {  // "#define NAME VALUE"
    const size_t a = line.find_first_not_of(' ', 7), b = line.find(' ', a);
    if (a != std::string::npos) macros.emplace_back(line.substr(a, b - a), "");
  }
  return macros;
}

// "[pass 'blur/h', compute mode, defines AXIS=0 RADIUS=4]": what a GLSL error was compiled as.
std::string context(const effect::PassProgram& program, effect::PassMode mode,
                    const std::string& label) {
  std::string s = " [pass '" + label + "', " + (isCompute(mode) ? "compute" : "fragment") + " mode";
  if (!program.defines.empty()) {
    s += ", defines";
    for (const auto& [name, value] : program.defines) s += " " + name + "=" + value;
  }
  return s + "]";
}

// Why a shader that compiles as a fragment shader fails as a compute shader, from its errors:
// a name that only fragment shaders have.
std::string computeOnlyReason(const Errors& errors) {
  for (const char* name :
       {"gl_FragCoord", "gl_FrontFacing", "gl_PointCoord", "gl_FragDepth", "gl_SamplePosition",
        "gl_SampleID", "gl_HelperInvocation", "dFdx", "dFdy", "fwidth", "discard"})
    for (const Error& e : errors)
      if (e.message.find(name) != std::string::npos)
        return std::string("; ") + name +
               " exists only in fragment shaders: use effect()'s `pixel` and `uv` arguments, or "
               "give the pass \"mode\": \"fragment\" in effect.json";
  return "";
}

}  // namespace

Result<const CachedProgram*> compileProgram(ProgramCache& cache, const effect::PassProgram& program,
                                            effect::PassMode mode, const std::string& label,
                                            SourceLoc at) {
  std::string rawLog;
  auto compiled = cache.get(effect::wrapShader(program, mode), isCompute(mode), label, &rawLog);
  if (compiled) return compiled;
  if (rawLog.empty()) return compiled.errors();
  Errors errors = effect::mapCompileLog(rawLog, program.source, at, engineMacros(program, mode));
  // A compute failure that the fragment form does not have is said to be one, with the reason.
  std::string probeLog;
  const bool fragmentOk =
      isCompute(mode) &&
      cache.get(effect::wrapShader(program, effect::PassMode::fragment), false, label, &probeLog)
          .ok();
  const std::string reason = fragmentOk ? computeOnlyReason(errors) : "";
  for (Error& e : errors) {
    if (fragmentOk) {
      e.id = ErrorId::glsl_compute_only;
      e.message =
          "only in compute mode (the shader compiles as a fragment shader): " + e.message + reason;
    }
    e.message += context(program, mode, label);
  }
  return errors;
}

}  // namespace fx::gl
