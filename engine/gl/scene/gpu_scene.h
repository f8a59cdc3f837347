// A loaded fx::scene::Scene on the GPU: one VAO (VBO + IBO) per primitive, one texture per
// image and use (colour images SRGB8_ALPHA8, data images RGBA8, both with mipmaps), one sampler
// object per texture from the file's filters and wraps, and the materials as uniform blocks.
// Immutable after create(); the renderer only binds what is here.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/error.h"
#include "engine/scene/scene.h"

namespace fx::gl {

// Vertex attribute locations shared with the scene shaders (scene_shaders.cpp).
enum SceneAttrib : uint32_t {
  kAttrPosition = 0,
  kAttrNormal = 1,
  kAttrTangent = 2,
  kAttrUv0 = 3,
  kAttrUv1 = 4,
  kAttrColor = 5,
  kAttrJoints = 6,
  kAttrWeights = 7,
};

// Which optional attributes a primitive has: the shader's u_attribs bits.
enum SceneAttribBits : int {
  kHasTangent = 1,
  kHasUv0 = 2,
  kHasUv1 = 4,
  kHasColor = 8,
  kHasSkin = 16,
};

struct GpuPrimitive {
  uint32_t vao = 0, buffer = 0;  // one buffer: attribute blocks, then the indices
  int indexCount = 0;
  size_t indexOffset = 0;  // byte offset of the uint32 indices in `buffer`
  int attribs = 0;         // SceneAttribBits
  int material = -1;       // index into Scene::materials; -1: the default material
  glm::vec3 centre{0};     // object-space bounds centre, for sorting blended draws
};

// The texture units the scene shaders sample (scene_shaders.cpp binds these).
enum SceneTextureSlot : int {
  kSlotBaseColor = 0,
  kSlotMetallicRoughness = 1,
  kSlotNormal = 2,
  kSlotOcclusion = 3,
  kSlotEmissive = 4,
  kSlotCount = 5,
};

// One material's GL bindings: texture and sampler per slot (0 where it has none).
struct GpuMaterialBinding {
  uint32_t textures[kSlotCount] = {0, 0, 0, 0, 0};
  uint32_t samplers[kSlotCount] = {0, 0, 0, 0, 0};
  bool blend = false, doubleSided = false;
};

class GpuScene {
 public:
  // Needs a current GL 4.5 context. The scene must outlive the GpuScene (it is referenced).
  [[nodiscard]] static Result<std::unique_ptr<GpuScene>> create(const scene::Scene& scene);
  ~GpuScene();
  GpuScene(const GpuScene&) = delete;
  GpuScene& operator=(const GpuScene&) = delete;

  [[nodiscard]] const scene::Scene& scene() const { return *scene_; }
  // meshes()[mesh][primitive]
  [[nodiscard]] const std::vector<std::vector<GpuPrimitive>>& meshes() const { return meshes_; }
  // By material index + 1: entry 0 is the default material.
  [[nodiscard]] const GpuMaterialBinding& binding(int material) const {
    return bindings_[size_t(material + 1)];
  }
  // The materials' uniform blocks (gpu_materials.cpp): material m at (m + 1) * materialStride().
  [[nodiscard]] uint32_t materialBuffer() const { return materialBuffer_; }
  [[nodiscard]] size_t materialStride() const { return materialStride_; }
  [[nodiscard]] static size_t materialBlockSize();

 private:
  GpuScene() = default;
  void uploadMeshes();
  void uploadTextures();
  void uploadMaterials();

  const scene::Scene* scene_ = nullptr;
  std::vector<std::vector<GpuPrimitive>> meshes_;
  std::vector<uint32_t> textures_, samplers_;  // all owned GL names
  std::vector<GpuMaterialBinding> bindings_;
  uint32_t materialBuffer_ = 0;
  size_t materialStride_ = 0;
};

}  // namespace fx::gl
