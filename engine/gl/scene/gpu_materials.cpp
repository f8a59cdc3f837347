// GpuScene's materials in one buffer, each at a multiple of GL's uniform-buffer offset alignment
// so a draw binds its own range as the `Material` uniform block (std140, scene_fragment_glsl.cpp).
// Entry 0 is glTF's default material, entry m + 1 the file's material m.
#include <glad/gl.h>

#include <algorithm>
#include <cstring>

#include "engine/gl/scene/gpu_scene.h"

namespace fx::gl {
namespace {

struct GpuMaterial {
  glm::vec4 baseColor;
  glm::vec4 emissive;  // rgb: factor x emissiveStrength (linear, may exceed 1); a: alpha cutoff
  glm::vec4 pbr;       // metallic, roughness, normal scale, occlusion strength
  glm::ivec4 uvSet;    // base colour, metallic-roughness, normal, occlusion: UV set, -1 none
  glm::ivec4 flags;    // emissive UV set (-1 none), alpha mode (0, 1, 2), double-sided, unused
  glm::vec4 uvTransform[2 * kSlotCount];  // per slot: rows 0 and 1 of KHR_texture_transform
};
static_assert(sizeof(GpuMaterial) == 80 + 32 * kSlotCount, "std140 layout");

void setTransform(GpuMaterial& g, int slot, const glm::mat3& m) {
  for (int row = 0; row < 2; ++row)
    g.uvTransform[2 * slot + row] = glm::vec4(m[0][row], m[1][row], m[2][row], 0.0f);
}

}  // namespace

size_t GpuScene::materialBlockSize() { return sizeof(GpuMaterial); }

void GpuScene::uploadMaterials() {
  const scene::Scene& s = *scene_;
  std::vector<GpuMaterial> all(s.materials.size() + 1);
  for (size_t m = 0; m < all.size(); ++m) {
    const scene::Material& mat = m == 0 ? scene::kDefaultMaterial : s.materials[m - 1];
    const GpuMaterialBinding& b = bindings_[m];
    GpuMaterial& g = all[m];
    g.baseColor = mat.baseColorFactor;
    g.emissive = glm::vec4(mat.emissiveFactor * mat.emissiveStrength, mat.alphaCutoff);
    g.pbr =
        glm::vec4(mat.metallicFactor, mat.roughnessFactor, mat.normalScale, mat.occlusionStrength);
    const scene::TextureRef* refs[kSlotCount] = {&mat.baseColorTexture,
                                                 &mat.metallicRoughnessTexture, &mat.normalTexture,
                                                 &mat.occlusionTexture, &mat.emissiveTexture};
    int uv[kSlotCount];
    for (int k = 0; k < kSlotCount; ++k) {
      uv[k] = b.textures[k] ? refs[k]->texCoord : -1;
      setTransform(g, k, refs[k]->uvTransform);
    }
    g.uvSet = glm::ivec4(uv[0], uv[1], uv[2], uv[3]);
    g.flags = glm::ivec4(uv[4], int(mat.alphaMode), mat.doubleSided ? 1 : 0, 0);
  }
  GLint align = 256;
  glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &align);
  const size_t a = size_t(std::max(align, 1));
  materialStride_ = (sizeof(GpuMaterial) + a - 1) / a * a;
  std::vector<uint8_t> bytes(all.size() * materialStride_, 0);
  for (size_t m = 0; m < all.size(); ++m)
    std::memcpy(bytes.data() + m * materialStride_, &all[m], sizeof(GpuMaterial));
  glCreateBuffers(1, &materialBuffer_);
  glNamedBufferStorage(materialBuffer_, GLsizeiptr(bytes.size()), bytes.data(), 0);
}

}  // namespace fx::gl
