// The plan's `scene` pass for a glTF scene (docs/shading.md): animated and skinned meshes,
// shaded with metallic-roughness GGX into linear HDR scene.color, plus scene.depth,
// scene.velocity and scene.normal only when the plan renders them.
//
//   auto scene = fx::scene::loadGltf(path);
//   auto gpu = fx::gl::SceneRenderer::create(*scene, {});   // needs a current GL context
//   executor.setSceneRenderer(gpu->get());                  // the executor calls the rest
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/error.h"
#include "engine/gl/scene/gpu_scene.h"
#include "engine/gl/scene/scene_framebuffer.h"
#include "engine/gl/scene_pass.h"
#include "engine/scene/scene.h"
#include "engine/scene/scene_camera.h"

namespace fx::gl {

using SceneView = scene::SceneView;  // the camera math is the scene model's (no GL)

struct SceneRendererOptions {
  int camera = -1;  // index into the file's cameras; -1: the first one, else the default camera
  // A camera of the caller's instead (a free camera, tests): node -1 and `world` placed.
  std::optional<scene::Camera> customCamera;
  scene::Playback playback;
  glm::vec3 background{0.0f};  // linear radiance where nothing is drawn
  float ambient = -1.0f;       // constant ambient radiance; < 0: Scene::ambient (docs/scene.md)
};

// What the last frame drew, for tests and the viewer.
struct SceneFrameStats {
  int draws = 0, blendedDraws = 0;
  uint64_t triangles = 0;
};

class SceneRenderer final : public ScenePassRenderer {
 public:
  // `scene` must outlive the renderer. Uploads everything; needs a current GL 4.5 context.
  [[nodiscard]] static Result<std::unique_ptr<SceneRenderer>> create(
      const scene::Scene& scene, const SceneRendererOptions& options = {});
  ~SceneRenderer() override;
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // 1920 wide at the aspect of the camera it was created with (a custom camera set later, the
  // viewer's orbit, keeps the size).
  [[nodiscard]] int defaultWidth() const override { return scene::kDefaultViewportWidth; }
  [[nodiscard]] int defaultHeight(int width) const override {
    return scene::viewportHeight(width, aspect_);
  }
  // The glTF and its external buffers and images (gltfFiles()).
  [[nodiscard]] std::vector<std::string> files() const override { return files_; }
  [[nodiscard]] Status prepare(const ScenePassSetup& setup) override;
  void fillCamera(FrameInputs& inputs, int width, int height) const override;
  void render(const FrameInputs& inputs, const SceneTargets& targets) override;
  [[nodiscard]] std::vector<std::string> maskNames() const override;
  void maskTriangles(const std::string& mask, const FrameInputs& inputs,
                     std::vector<float>* xyz) const override;

  // The view at time t for a viewport of this aspect (what fillCamera and render use).
  [[nodiscard]] SceneView view(double t, float aspect) const;
  [[nodiscard]] const scene::Camera& camera() const { return *camera_; }
  // Replaces the camera from the next frame on (the viewer's orbit camera): node -1, `world` set.
  void setCustomCamera(const scene::Camera& camera) {
    options_.customCamera = camera;
    camera_ = &*options_.customCamera;
  }
  // The framebuffer the last frame rendered into and its attachments. For the mask pass: its
  // depth is scene.depth when rendered, else framebuffer().privateDepthStencil() (with stencil).
  [[nodiscard]] const SceneFramebuffer& framebuffer() const { return fbo_; }
  [[nodiscard]] const SceneFrameStats& stats() const { return stats_; }
  // Programs compiled so far (one per buffer combination used).
  [[nodiscard]] size_t programs() const { return programs_.size(); }

 private:
  struct Program {
    bool velocity = false, normal = false;
    uint32_t id = 0;
    int model = -1, prevModel = -1, normalMatrix = -1, viewProj = -1, prevViewProj = -1;
    int attribs = -1, jointBase = -1, prevJointBase = -1;
    int lightCount = -1, ambient = -1, camera = -1, resolution = -1;
  };
  struct Item {  // one primitive of one draw
    int draw = 0;
    const GpuPrimitive* primitive = nullptr;
    float distance = 0.0f;  // of its bounds centre from the camera, for sorting
  };

  SceneRenderer() = default;
  [[nodiscard]] Result<Program> build(bool velocity, bool normal) const;
  void uploadFrame(const scene::FrameTransforms& now, const scene::FrameTransforms& before);
  // Sorts this frame's primitives into opaque (and MASK) items and blended ones, the blended
  // farthest from `eye` first.
  void sortItems(const scene::FrameTransforms& now, const glm::vec3& eye);
  void drawItem(const Item& item, const scene::FrameTransforms& now,
                const scene::FrameTransforms& before);

  // The scene's transforms at time t. A frame asks for t and t - dt several times (the camera
  // for the effects, the scene pass, each mask): the two latest times are kept, so each is
  // evaluated once, and the next frame's t - dt is usually this frame's t. The reference stays
  // valid until transforms of two other times are asked for.
  [[nodiscard]] const scene::FrameTransforms& transformsAt(double t) const;
  struct CachedTransforms {
    double time = 0.0;
    bool valid = false;
    uint64_t used = 0;
    scene::FrameTransforms frame;
  };
  mutable CachedTransforms transforms_[2];
  mutable uint64_t transformUses_ = 0;

  const scene::Scene* scene_ = nullptr;
  const scene::Camera* camera_ = nullptr;
  float aspect_ = 16.0f / 9.0f;     // the first camera's preferred aspect
  std::vector<std::string> files_;  // the scene's files, for hot reload
  SceneRendererOptions options_;
  std::unique_ptr<GpuScene> gpu_;
  std::vector<Program> programs_;
  const Program* program_ = nullptr;  // the one prepare() chose
  SceneFramebuffer fbo_;
  std::vector<int> jointBase_;  // per skin: first joint in the joints buffer (this frame)
  int jointCount_ = 0;          // joints per frame; the previous frame's follow
  uint32_t jointBuffer_ = 0, lightBuffer_ = 0;
  int lightCapacity_ = 0;
  std::vector<Item> opaque_, blended_;  // reused every frame
  SceneFrameStats stats_;
};

}  // namespace fx::gl
