// SceneRenderer::render: one frame of the scene pass. Opaque and MASK draws first with depth
// writes, then BLEND draws back to front with depth writes off, blending into scene.color only
// (velocity and normal keep the opaque surface behind, as depth does).
#include <glad/gl.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "engine/core/log.h"
#include "engine/gl/executor.h"
#include "engine/gl/scene/scene_lights.h"
#include "engine/gl/scene/scene_renderer.h"
#include "engine/gl/scene/scene_shaders.h"

namespace fx::gl {

void SceneRenderer::uploadFrame(const scene::FrameTransforms& now,
                                const scene::FrameTransforms& before) {
  if (jointCount_ > 0) {
    std::vector<glm::mat4> joints;
    joints.reserve(size_t(2 * jointCount_));
    for (const scene::FrameTransforms* f : {&now, &before})
      for (const std::vector<glm::mat4>& skin : f->joints)
        joints.insert(joints.end(), skin.begin(), skin.end());
    glNamedBufferSubData(jointBuffer_, 0, GLsizeiptr(joints.size() * sizeof(glm::mat4)),
                         joints.data());
  }
  const std::vector<GpuLight> lights = packLights(*scene_, now);
  if (int(lights.size()) > lightCapacity_ || !lightBuffer_) {
    glDeleteBuffers(1, &lightBuffer_);
    lightCapacity_ = std::max<int>(int(lights.size()), 1);
    glCreateBuffers(1, &lightBuffer_);
    glNamedBufferStorage(lightBuffer_, GLsizeiptr(lightCapacity_ * sizeof(GpuLight)), nullptr,
                         GL_DYNAMIC_STORAGE_BIT);
  }
  if (!lights.empty())
    glNamedBufferSubData(lightBuffer_, 0, GLsizeiptr(lights.size() * sizeof(GpuLight)),
                         lights.data());
  glProgramUniform1i(program_->id, program_->lightCount, int(lights.size()));
}

void SceneRenderer::drawItem(const Item& item, const scene::FrameTransforms& now,
                             const scene::FrameTransforms& before) {
  const scene::Draw& d = scene_->draws[size_t(item.draw)];
  const GpuPrimitive& p = *item.primitive;
  const GpuMaterialBinding& b = gpu_->binding(p.material);
  const GLuint prog = program_->id;
  const glm::mat4& model = now.world[size_t(d.node)];
  const bool skinned = (p.attribs & kHasSkin) && d.skin >= 0;
  const float det = glm::determinant(glm::mat3(model));
  if (skinned) {
    glProgramUniform1i(prog, program_->jointBase, jointBase_[size_t(d.skin)]);
    glProgramUniform1i(prog, program_->prevJointBase, jointCount_ + jointBase_[size_t(d.skin)]);
  } else {
    // A node scaled to 0 (a common way to hide one) draws nothing; its inverse would be NaN.
    if (!(std::abs(det) > 1e-30f)) return;
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(model)));
    glProgramUniformMatrix4fv(prog, program_->model, 1, GL_FALSE, glm::value_ptr(model));
    glProgramUniformMatrix4fv(prog, program_->prevModel, 1, GL_FALSE,
                              glm::value_ptr(before.world[size_t(d.node)]));
    glProgramUniformMatrix3fv(prog, program_->normalMatrix, 1, GL_FALSE,
                              glm::value_ptr(normalMatrix));
  }
  glProgramUniform1i(prog, program_->attribs, skinned ? p.attribs : (p.attribs & ~kHasSkin));
  glBindBufferRange(GL_UNIFORM_BUFFER, kMaterialBinding, gpu_->materialBuffer(),
                    GLintptr(size_t(p.material + 1) * gpu_->materialStride()),
                    GLsizeiptr(GpuScene::materialBlockSize()));
  glBindTextures(0, kSlotCount, b.textures);
  glBindSamplers(0, kSlotCount, b.samplers);
  if (b.doubleSided)
    glDisable(GL_CULL_FACE);
  else
    glEnable(GL_CULL_FACE);
  // A mirroring transform flips the winding (glTF: front faces are then clockwise).
  glFrontFace(!skinned && det < 0.0f ? GL_CW : GL_CCW);
  glBindVertexArray(p.vao);
  glDrawElements(GL_TRIANGLES, p.indexCount, GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(p.indexOffset));
  ++stats_.draws;
  stats_.triangles += uint64_t(p.indexCount / 3);
}

void SceneRenderer::sortItems(const scene::FrameTransforms& now, const glm::vec3& eye) {
  opaque_.clear();
  blended_.clear();
  for (size_t k = 0; k < scene_->draws.size(); ++k) {
    const scene::Draw& d = scene_->draws[k];
    const glm::mat4& model = now.world[size_t(d.node)];
    for (const GpuPrimitive& p : gpu_->meshes()[size_t(d.mesh)]) {
      if (!p.vao) continue;
      const float distance = glm::length(glm::vec3(model * glm::vec4(p.centre, 1.0f)) - eye);
      (gpu_->binding(p.material).blend ? blended_ : opaque_).push_back({int(k), &p, distance});
    }
  }
  // Opaque surfaces front to back, so that the depth test rejects hidden fragments before they
  // are shaded: the scene pass is bound by fragment shading (docs/gl-notes.md). Blended ones back
  // to front, as blending needs. Both sorts are stable: equal distances keep the file's order.
  std::stable_sort(opaque_.begin(), opaque_.end(),
                   [](const Item& a, const Item& b) { return a.distance < b.distance; });
  std::stable_sort(blended_.begin(), blended_.end(),
                   [](const Item& a, const Item& b) { return a.distance > b.distance; });
}

void SceneRenderer::render(const FrameInputs& in, const SceneTargets& targets) {
  stats_ = {};
  if (!program_) return;
  if (Status st = fbo_.use(targets); !st) {
    log(LogLevel::error, st.error().str());
    return;
  }
  const float aspect = float(targets.width) / float(std::max(targets.height, 1));
  const scene::FrameTransforms& now = transformsAt(in.time);
  const scene::FrameTransforms& before = transformsAt(in.time - in.deltaTime);
  const SceneView view = scene::viewAt(*camera_, now, aspect);
  const SceneView prevView = scene::viewAt(*camera_, before, aspect);
  uploadFrame(now, before);

  const GLuint prog = program_->id;
  glProgramUniformMatrix4fv(prog, program_->viewProj, 1, GL_FALSE, glm::value_ptr(view.viewProj));
  glProgramUniformMatrix4fv(prog, program_->prevViewProj, 1, GL_FALSE,
                            glm::value_ptr(prevView.viewProj));
  const glm::vec3 ambient = options_.ambient < 0.0f ? scene_->ambient : glm::vec3(options_.ambient);
  glProgramUniform3fv(prog, program_->ambient, 1, glm::value_ptr(ambient));
  const glm::vec4 camera =
      view.perspective ? glm::vec4(view.position, 1.0f) : glm::vec4(-view.forward, 0.0f);
  glProgramUniform4fv(prog, program_->camera, 1, glm::value_ptr(camera));
  glProgramUniform2f(prog, program_->resolution, float(targets.width), float(targets.height));

  sortItems(now, view.position);

  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, targets.width, targets.height);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  fbo_.clear(glm::vec4(options_.background, 1.0f));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glUseProgram(prog);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kJointsBinding, jointBuffer_);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kLightsBinding, lightBuffer_);
  for (const Item& item : opaque_) drawItem(item, now, before);

  if (!blended_.empty()) {
    glDepthMask(GL_FALSE);
    glEnablei(GL_BLEND, 0);
    glBlendFuncSeparatei(0, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    for (int i = 1; i < fbo_.attachments().colorAttachments; ++i)
      glColorMaski(GLuint(i), GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    for (const Item& item : blended_) drawItem(item, now, before);
    stats_.blendedDraws = int(blended_.size());
    for (int i = 1; i < fbo_.attachments().colorAttachments; ++i)
      glColorMaski(GLuint(i), GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisablei(GL_BLEND, 0);
    glDepthMask(GL_TRUE);
  }

  // Leave the state as found: effect passes and the mask pass start from GL's defaults.
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  glBindVertexArray(0);
  glUseProgram(0);
  glBindTextures(0, kSlotCount, nullptr);
  glBindSamplers(0, kSlotCount, nullptr);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace fx::gl
