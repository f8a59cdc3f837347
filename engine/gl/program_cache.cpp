#include "engine/gl/program_cache.h"

#include <glad/gl.h>

#include <vector>

#include "engine/gl/shader.h"

namespace fx::gl {
namespace {

std::unordered_map<std::string, int> activeUniforms(GLuint program) {
  std::unordered_map<std::string, int> out;
  GLint count = 0, maxLength = 0;
  glGetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
  glGetProgramInterfaceiv(program, GL_UNIFORM, GL_MAX_NAME_LENGTH, &maxLength);
  std::vector<char> name(size_t(maxLength) + 1);
  for (GLint k = 0; k < count; ++k) {
    GLsizei length = 0;
    glGetProgramResourceName(program, GL_UNIFORM, GLuint(k), GLsizei(name.size()), &length,
                             name.data());
    const GLenum prop = GL_LOCATION;
    GLint location = -1;
    glGetProgramResourceiv(program, GL_UNIFORM, GLuint(k), 1, &prop, 1, nullptr, &location);
    if (location < 0) continue;  // uniform block members
    std::string n(name.data(), size_t(length));
    out[n] = location;
    // Arrays are reported as "name[0]"; make "name" find them too.
    if (n.size() > 3 && n.compare(n.size() - 3, 3, "[0]") == 0)
      out[n.substr(0, n.size() - 3)] = location;
  }
  return out;
}

}  // namespace

int CachedProgram::location(const std::string& name) const {
  auto it = uniforms.find(name);
  return it == uniforms.end() ? -1 : it->second;
}

ProgramCache::~ProgramCache() {
  for (auto& [key, e] : programs_) glDeleteProgram(e.program->id);
}

Result<const CachedProgram*> ProgramCache::get(const std::string& source, bool compute,
                                               const std::string& name, std::string* rawLog) {
  std::string key = (compute ? "C" : "F") + source;
  if (auto it = programs_.find(key); it != programs_.end()) {
    it->second.used = true;
    return it->second.program.get();
  }
  ++compiles_;
  std::vector<ShaderStage> stages;
  if (compute) {
    stages.push_back({GL_COMPUTE_SHADER, source, name});
  } else {
    stages.push_back({GL_VERTEX_SHADER, fullscreenTriangleVertexSource(), "full-screen triangle"});
    stages.push_back({GL_FRAGMENT_SHADER, source, name});
  }
  Result<ProgramId> id = buildProgram(stages.data(), int(stages.size()), rawLog);
  if (!id) return id.errors();
  Entry& e = programs_[key];
  e.program =
      std::make_unique<CachedProgram>(CachedProgram{id.value(), activeUniforms(id.value())});
  e.used = true;
  return e.program.get();
}

void ProgramCache::trimUnused() {
  for (auto it = programs_.begin(); it != programs_.end();) {
    if (!it->second.used) {
      glDeleteProgram(it->second.program->id);
      it = programs_.erase(it);
    } else {
      it->second.used = false;
      ++it;
    }
  }
}

}  // namespace fx::gl
