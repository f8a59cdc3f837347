// SceneRenderer: creation, program variants and the camera it reports. The frame itself is in
// scene_render_frame.cpp.
#include "engine/gl/scene/scene_renderer.h"

#include <glad/gl.h>

#include <algorithm>

#include "engine/gl/executor.h"
#include "engine/gl/scene/frame_camera.h"
#include "engine/gl/scene/gltf_files.h"
#include "engine/gl/scene/scene_shaders.h"
#include "engine/gl/shader.h"

namespace fx::gl {

Result<std::unique_ptr<SceneRenderer>> SceneRenderer::create(const scene::Scene& scene,
                                                             const SceneRendererOptions& options) {
  auto camera = options.customCamera ? Result<const scene::Camera*>(nullptr)
                                     : scene::pickCamera(scene, options.camera);
  if (!camera) return camera.errors();
  auto gpu = GpuScene::create(scene);
  if (!gpu) return gpu.errors();
  std::unique_ptr<SceneRenderer> r(new SceneRenderer());
  r->scene_ = &scene;
  r->options_ = options;
  r->camera_ = options.customCamera ? &*r->options_.customCamera : camera.value();
  r->aspect_ = scene::preferredAspect(*r->camera_);
  if (!scene.file.empty()) r->files_ = gltfFiles(scene.file);
  r->gpu_ = std::move(gpu.value());
  // At most one program per buffer combination, kept, so re-preparing compiles nothing; the
  // reserve keeps program_ valid as variants are added.
  r->programs_.reserve(4);
  // Joint matrices: this frame's for every skin, then the previous frame's, in one SSBO.
  for (const scene::Skin& skin : scene.skins) {
    r->jointBase_.push_back(r->jointCount_);
    r->jointCount_ += int(skin.joints.size());
  }
  glCreateBuffers(1, &r->jointBuffer_);
  glNamedBufferStorage(r->jointBuffer_, GLsizeiptr(std::max(1, 2 * r->jointCount_) * 64), nullptr,
                       GL_DYNAMIC_STORAGE_BIT);
  return r;
}

SceneRenderer::~SceneRenderer() {
  for (const Program& p : programs_) glDeleteProgram(p.id);
  glDeleteBuffers(1, &jointBuffer_);
  glDeleteBuffers(1, &lightBuffer_);
}

Result<SceneRenderer::Program> SceneRenderer::build(bool velocity, bool normal) const {
  const SceneShaderOptions o{velocity, normal};
  const ShaderStage vs{GL_VERTEX_SHADER, sceneVertexSource(o), "scene"};
  const ShaderStage fs{GL_FRAGMENT_SHADER, sceneFragmentSource(o), "scene"};
  auto id = buildProgram(vs, fs);
  if (!id) return id.errors();
  Program p;
  p.velocity = velocity;
  p.normal = normal;
  p.id = id.value();
  auto loc = [&](const char* name) { return glGetUniformLocation(p.id, name); };
  p.model = loc("u_model");
  p.prevModel = loc("u_prev_model");
  p.normalMatrix = loc("u_normal_matrix");
  p.viewProj = loc("u_view_proj");
  p.prevViewProj = loc("u_prev_view_proj");
  p.attribs = loc("u_attribs");
  p.jointBase = loc("u_joint_base");
  p.prevJointBase = loc("u_prev_joint_base");
  p.lightCount = loc("u_light_count");
  p.ambient = loc("u_ambient");
  p.camera = loc("u_camera");
  p.resolution = loc("u_resolution");
  return p;
}

Status SceneRenderer::prepare(const ScenePassSetup& setup) {
  auto it = std::find_if(programs_.begin(), programs_.end(), [&](const Program& p) {
    return p.velocity == setup.velocity && p.normal == setup.normal;
  });
  if (it == programs_.end()) {
    auto p = build(setup.velocity, setup.normal);
    if (!p) return p.errors();
    it = programs_.insert(programs_.end(), p.value());
  }
  program_ = &*it;
  return Ok{};
}

const scene::FrameTransforms& SceneRenderer::transformsAt(double t) const {
  CachedTransforms* slot = &transforms_[0];
  for (CachedTransforms& c : transforms_) {
    if (c.valid && c.time == t) {
      c.used = ++transformUses_;
      return c.frame;
    }
    if (!c.valid || c.used < slot->used) slot = &c;
  }
  slot->frame = scene::evaluate(*scene_, t, options_.playback);
  slot->time = t;
  slot->valid = true;
  slot->used = ++transformUses_;
  return slot->frame;
}

SceneView SceneRenderer::view(double t, float aspect) const {
  return scene::viewAt(*camera_, transformsAt(t), aspect);
}

void SceneRenderer::fillCamera(FrameInputs& in, int width, int height) const {
  const float aspect = float(width) / float(std::max(height, 1));
  const SceneView now = view(in.time, aspect);
  const SceneView before = view(in.time - in.deltaTime, aspect);
  setFrameCamera(now, before, in);
}

std::vector<std::string> SceneRenderer::maskNames() const {
  std::vector<std::string> names;
  for (const scene::Mask& m : scene_->masks) names.push_back(m.name);
  return names;
}

void SceneRenderer::maskTriangles(const std::string& mask, const FrameInputs& in,
                                  std::vector<float>* xyz) const {
  xyz->clear();
  for (const scene::Mask& m : scene_->masks) {
    if (m.name != mask) continue;
    for (const glm::vec3& v : scene::maskTriangles(*scene_, m, transformsAt(in.time)))
      xyz->insert(xyz->end(), {v.x, v.y, v.z});
  }
}

}  // namespace fx::gl
