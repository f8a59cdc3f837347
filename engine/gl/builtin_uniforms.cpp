#include "engine/gl/builtin_uniforms.h"

#include <glad/gl.h>

#include "engine/gl/executor.h"

namespace fx::gl {

using effect::Builtin;

void BuiltinLocations::lookUp(const CachedProgram& program) {
  for (size_t b = 0; b < effect::kBuiltinCount; ++b)
    loc_[b] = program.location(effect::kBuiltinInfo[b].name);
}

void BuiltinLocations::set(uint32_t program, const BuiltinFrame& frame,
                           const BuiltinPass& pass) const {
  const FrameInputs& in = *frame.inputs;
  for (size_t b = 0; b < effect::kBuiltinCount; ++b) {
    const int loc = loc_[b];
    if (loc < 0) continue;
    switch (Builtin(b)) {
      case Builtin::resolution:
        glProgramUniform2f(program, loc, float(pass.width), float(pass.height));
        break;
      case Builtin::texel:
        glProgramUniform2f(program, loc, 1.0f / float(pass.width), 1.0f / float(pass.height));
        break;
      case Builtin::time: glProgramUniform1f(program, loc, float(in.time)); break;
      case Builtin::deltaTime: glProgramUniform1f(program, loc, float(in.deltaTime)); break;
      case Builtin::frame: glProgramUniform1i(program, loc, frame.frame); break;
      case Builtin::iteration: glProgramUniform1i(program, loc, pass.iteration); break;
      case Builtin::iterations: glProgramUniform1i(program, loc, pass.iterations); break;
      case Builtin::historyValid: glProgramUniform1i(program, loc, frame.historyValid); break;
      case Builtin::nearPlane: glProgramUniform1f(program, loc, in.nearPlane); break;
      case Builtin::farPlane: glProgramUniform1f(program, loc, in.farPlane); break;
      case Builtin::viewProj:
        glProgramUniformMatrix4fv(program, loc, 1, GL_FALSE, in.viewProj);
        break;
      case Builtin::prevViewProj:
        glProgramUniformMatrix4fv(program, loc, 1, GL_FALSE, in.prevViewProj);
        break;
      case Builtin::invViewProj:
        glProgramUniformMatrix4fv(program, loc, 1, GL_FALSE, in.invViewProj);
        break;
      case Builtin::view: glProgramUniformMatrix4fv(program, loc, 1, GL_FALSE, in.view); break;
      case Builtin::proj: glProgramUniformMatrix4fv(program, loc, 1, GL_FALSE, in.proj); break;
      case Builtin::invView:
        glProgramUniformMatrix4fv(program, loc, 1, GL_FALSE, in.invView);
        break;
      case Builtin::invProj:
        glProgramUniformMatrix4fv(program, loc, 1, GL_FALSE, in.invProj);
        break;
      case Builtin::origin:
        glProgramUniform2i(program, loc, pass.dispatch.x0, pass.dispatch.y0);
        break;
      case Builtin::extent:
        glProgramUniform2i(program, loc, pass.dispatch.width(), pass.dispatch.height());
        break;
    }
  }
}

}  // namespace fx::gl
