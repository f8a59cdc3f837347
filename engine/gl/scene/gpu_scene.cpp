// GpuScene: creation, mesh upload and teardown. Textures are in gpu_textures.cpp, materials in
// gpu_materials.cpp.
#include "engine/gl/scene/gpu_scene.h"
#include "engine/core/error_ids.h"

#include <glad/gl.h>

#include <cstdio>
#include <cstring>

namespace fx::gl {
namespace {

struct Block {
  uint32_t location;
  size_t offset;
  int stride;
};

// Appends one attribute block to `bytes` and declares `location`'s format on `vao`.
template <class T>
void addBlock(std::vector<uint8_t>& bytes, std::vector<Block>& blocks, const std::vector<T>& data,
              uint32_t vao, uint32_t location, int components, bool integer, uint32_t type) {
  if (data.empty()) return;
  const size_t offset = bytes.size();
  bytes.resize(offset + data.size() * sizeof(T));
  std::memcpy(bytes.data() + offset, data.data(), data.size() * sizeof(T));
  glEnableVertexArrayAttrib(vao, location);
  if (integer)
    glVertexArrayAttribIFormat(vao, location, components, type, 0);
  else
    glVertexArrayAttribFormat(vao, location, components, type, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao, location, location);
  blocks.push_back({location, offset, int(sizeof(T))});
}

GpuPrimitive upload(const scene::Primitive& p) {
  GpuPrimitive g;
  g.material = p.material;
  g.centre = 0.5f * (p.boundsMin + p.boundsMax);
  if (p.positions.empty() || p.indices.empty()) return g;
  glCreateVertexArrays(1, &g.vao);
  std::vector<uint8_t> bytes;
  std::vector<Block> blocks;
  addBlock(bytes, blocks, p.positions, g.vao, kAttrPosition, 3, false, GL_FLOAT);
  addBlock(bytes, blocks, p.normals, g.vao, kAttrNormal, 3, false, GL_FLOAT);
  addBlock(bytes, blocks, p.tangents, g.vao, kAttrTangent, 4, false, GL_FLOAT);
  addBlock(bytes, blocks, p.uv0, g.vao, kAttrUv0, 2, false, GL_FLOAT);
  addBlock(bytes, blocks, p.uv1, g.vao, kAttrUv1, 2, false, GL_FLOAT);
  addBlock(bytes, blocks, p.colors, g.vao, kAttrColor, 4, false, GL_FLOAT);
  const bool skinned = !p.joints.empty() && p.weights.size() == p.joints.size();
  if (skinned) {
    addBlock(bytes, blocks, p.joints, g.vao, kAttrJoints, 4, true, GL_UNSIGNED_SHORT);
    addBlock(bytes, blocks, p.weights, g.vao, kAttrWeights, 4, false, GL_FLOAT);
  }
  g.indexOffset = bytes.size();
  bytes.resize(g.indexOffset + p.indices.size() * sizeof(uint32_t));
  std::memcpy(bytes.data() + g.indexOffset, p.indices.data(), p.indices.size() * sizeof(uint32_t));

  glCreateBuffers(1, &g.buffer);
  glNamedBufferStorage(g.buffer, GLsizeiptr(bytes.size()), bytes.data(), 0);
  for (const Block& b : blocks)
    glVertexArrayVertexBuffer(g.vao, b.location, g.buffer, GLintptr(b.offset), b.stride);
  glVertexArrayElementBuffer(g.vao, g.buffer);
  g.indexCount = int(p.indices.size());
  // Absent attributes read GL's default (0, 0, 0, 1); the shader knows from these bits.
  g.attribs = (p.tangents.empty() ? 0 : kHasTangent) | (p.uv0.empty() ? 0 : kHasUv0) |
              (p.uv1.empty() ? 0 : kHasUv1) | (p.colors.empty() ? 0 : kHasColor) |
              (skinned ? kHasSkin : 0);
  return g;
}

}  // namespace

Result<std::unique_ptr<GpuScene>> GpuScene::create(const scene::Scene& scene) {
  while (glGetError() != GL_NO_ERROR) {
  }  // an error left by earlier code is not ours to report
  std::unique_ptr<GpuScene> g(new GpuScene());
  g->scene_ = &scene;
  g->uploadMeshes();
  g->uploadTextures();
  g->uploadMaterials();
  if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04x", err);
    return makeError(ErrorId::gpu_upload_failed, {scene.file, 0, 0},
                     std::string("uploading the scene to the GPU failed (GL error ") + hex + ")");
  }
  return g;
}

void GpuScene::uploadMeshes() {
  meshes_.resize(scene_->meshes.size());
  for (size_t m = 0; m < scene_->meshes.size(); ++m)
    for (const scene::Primitive& p : scene_->meshes[m].primitives) meshes_[m].push_back(upload(p));
}

GpuScene::~GpuScene() {
  for (auto& mesh : meshes_)
    for (GpuPrimitive& p : mesh) {
      glDeleteVertexArrays(1, &p.vao);
      glDeleteBuffers(1, &p.buffer);
    }
  if (!textures_.empty()) glDeleteTextures(GLsizei(textures_.size()), textures_.data());
  if (!samplers_.empty()) glDeleteSamplers(GLsizei(samplers_.size()), samplers_.data());
  glDeleteBuffers(1, &materialBuffer_);
}

}  // namespace fx::gl
