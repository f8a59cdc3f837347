// Attributes the file left out. Normals: glTF asks for flat normals, which needs one vertex per
// triangle corner (unweld); smooth area-weighted normals are an option. Tangents: per-triangle
// UV gradients, weighted by the corner angle and accumulated per vertex, then Gram-Schmidt
// orthogonalised against the normal. This matches MikkTSpace where UV charts are well-behaved;
// it does not split vertices at tangent-space seams as MikkTSpace can.
#include <cmath>

#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace {

template <class T>
void expand(std::vector<T>& v, const std::vector<uint32_t>& indices) {
  if (v.empty()) return;
  std::vector<T> out;
  out.reserve(indices.size());
  for (uint32_t i : indices) out.push_back(v[i]);
  v.swap(out);
}

glm::vec3 faceNormal(const Primitive& p, size_t t) {
  const glm::vec3& a = p.positions[p.indices[t]];
  const glm::vec3& b = p.positions[p.indices[t + 1]];
  const glm::vec3& c = p.positions[p.indices[t + 2]];
  return glm::cross(b - a, c - a);  // length = twice the area
}

glm::vec3 safeNormalize(glm::vec3 v, glm::vec3 fallback) {
  const float len = glm::length(v);
  return len > 1e-20f && std::isfinite(len) ? v / len : fallback;
}

// Any unit vector perpendicular to n.
glm::vec3 perpendicular(glm::vec3 n) {
  const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return safeNormalize(glm::cross(axis, n), glm::vec3(1, 0, 0));
}

float cornerAngle(glm::vec3 at, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 u = safeNormalize(b - at, glm::vec3(0)), v = safeNormalize(c - at, glm::vec3(0));
  return std::acos(glm::clamp(glm::dot(u, v), -1.0f, 1.0f));
}

}  // namespace

void unweld(Primitive& p) {
  expand(p.positions, p.indices);
  expand(p.normals, p.indices);
  expand(p.tangents, p.indices);
  expand(p.uv0, p.indices);
  expand(p.uv1, p.indices);
  expand(p.colors, p.indices);
  expand(p.joints, p.indices);
  expand(p.weights, p.indices);
  for (size_t i = 0; i < p.indices.size(); ++i) p.indices[i] = uint32_t(i);
}

void generateFlatNormals(Primitive& p) {
  p.normals.assign(p.positions.size(), glm::vec3(0, 0, 1));
  for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    const glm::vec3 n = safeNormalize(faceNormal(p, t), glm::vec3(0, 0, 1));
    for (size_t k = 0; k < 3; ++k) p.normals[p.indices[t + k]] = n;
  }
  p.tangents.clear();  // the spec: with generated normals, the file's tangents are ignored
}

void generateSmoothNormals(Primitive& p) {
  std::vector<glm::vec3> sum(p.positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    const glm::vec3 n = faceNormal(p, t);
    for (size_t k = 0; k < 3; ++k) sum[p.indices[t + k]] += n;
  }
  p.normals.resize(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) p.normals[i] = safeNormalize(sum[i], glm::vec3(0, 0, 1));
  p.tangents.clear();
}

bool generateTangents(Primitive& p, int uvSet) {
  const std::vector<glm::vec2>& uv = uvSet == 1 && !p.uv1.empty() ? p.uv1 : p.uv0;
  const size_t n = p.positions.size();
  std::vector<glm::vec3> tan(n, glm::vec3(0.0f)), bit(n, glm::vec3(0.0f));
  if (!uv.empty()) {
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      const uint32_t i[3] = {p.indices[t], p.indices[t + 1], p.indices[t + 2]};
      const glm::vec3 e1 = p.positions[i[1]] - p.positions[i[0]];
      const glm::vec3 e2 = p.positions[i[2]] - p.positions[i[0]];
      const glm::vec2 d1 = uv[i[1]] - uv[i[0]], d2 = uv[i[2]] - uv[i[0]];
      const float r = d1.x * d2.y - d2.x * d1.y;
      if (std::fabs(r) < 1e-20f) continue;  // degenerate UVs say nothing about the frame
      const glm::vec3 dPdu = safeNormalize((e1 * d2.y - e2 * d1.y) / r, glm::vec3(0));
      const glm::vec3 dPdv = safeNormalize((e2 * d1.x - e1 * d2.x) / r, glm::vec3(0));
      for (int k = 0; k < 3; ++k) {
        const float w = cornerAngle(p.positions[i[k]], p.positions[i[(k + 1) % 3]],
                                    p.positions[i[(k + 2) % 3]]);
        tan[i[k]] += w * dPdu;
        bit[i[k]] += w * dPdv;
      }
    }
  }
  p.tangents.resize(n);
  for (size_t v = 0; v < n; ++v) {
    const glm::vec3 nrm = p.normals[v];
    glm::vec3 t = tan[v] - nrm * glm::dot(nrm, tan[v]);
    t = glm::dot(t, t) > 1e-20f ? glm::normalize(t) : perpendicular(nrm);
    // glTF's normal-map +Y points up the image, toward decreasing v: the bitangent is -dP/dv.
    const float w = glm::dot(glm::cross(nrm, t), -bit[v]) < 0.0f ? -1.0f : 1.0f;
    p.tangents[v] = glm::vec4(t, w);
  }
  return !uv.empty();
}

}  // namespace fx::scene::detail
