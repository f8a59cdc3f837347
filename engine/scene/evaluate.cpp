// A frame's transforms: animated TRS -> local matrices -> world matrices in parent-first order
// -> joint matrices. Also the helpers a renderer needs per frame: camera and light placement,
// projections, skinned or rigid world positions and mask triangles.
#include <cmath>

#include "engine/scene/animation_sample.h"

namespace fx::scene {

namespace {

struct Trs {
  glm::vec3 t, s;
  glm::quat r;
};

glm::mat4 compose(const Trs& x) {
  glm::mat4 m = glm::mat4_cast(x.r);
  m[0] *= x.s.x;
  m[1] *= x.s.y;
  m[2] *= x.s.z;
  m[3] = glm::vec4(x.t, 1.0f);
  return m;
}

void apply(const Animation& a, float time, std::vector<Trs>& trs) {
  for (const AnimChannel& ch : a.channels) {
    const bool rotation = ch.path == AnimPath::rotation;
    const glm::vec4 v = sampleAt(a.samplers[size_t(ch.sampler)], rotation, time);
    Trs& x = trs[size_t(ch.node)];
    switch (ch.path) {
      case AnimPath::translation: x.t = glm::vec3(v); break;
      case AnimPath::rotation: x.r = glm::quat(v.w, v.x, v.y, v.z); break;
      case AnimPath::scale: x.s = glm::vec3(v); break;
    }
  }
}

}  // namespace

FrameTransforms evaluate(const Scene& scene, double t, const Playback& playback) {
  const size_t n = scene.nodes.size();
  std::vector<Trs> trs(n);
  for (size_t i = 0; i < n; ++i)
    trs[i] = {scene.nodes[i].translation, scene.nodes[i].scale, scene.nodes[i].rotation};

  const float time = timelineTime(scene, t, playback);
  if (playback.animation >= 0) {
    if (size_t(playback.animation) < scene.animations.size())
      apply(scene.animations[size_t(playback.animation)], time, trs);
  } else {
    // Later animations first, so where two target the same property the earlier one wins.
    for (size_t a = scene.animations.size(); a-- > 0;) apply(scene.animations[a], time, trs);
  }

  FrameTransforms f;
  f.local.resize(n);
  f.world.resize(n);
  for (size_t i = 0; i < n; ++i)
    f.local[i] = scene.nodes[i].hasMatrix ? scene.nodes[i].matrix : compose(trs[i]);
  for (int i : scene.nodeOrder) {
    const int p = scene.nodes[size_t(i)].parent;
    f.world[size_t(i)] = p < 0 ? f.local[size_t(i)] : f.world[size_t(p)] * f.local[size_t(i)];
  }
  f.joints.resize(scene.skins.size());
  for (size_t s = 0; s < scene.skins.size(); ++s) {
    const Skin& skin = scene.skins[s];
    f.joints[s].resize(skin.joints.size());
    for (size_t j = 0; j < skin.joints.size(); ++j)
      f.joints[s][j] = f.world[size_t(skin.joints[j])] * skin.inverseBindMatrices[j];
  }
  return f;
}

glm::mat4 cameraWorld(const Camera& camera, const FrameTransforms& frame) {
  if (camera.node >= 0 && size_t(camera.node) < frame.world.size())
    return frame.world[size_t(camera.node)];
  return camera.world;
}

glm::mat4 lightWorld(const Light& light, const FrameTransforms& frame) {
  if (light.node >= 0 && size_t(light.node) < frame.world.size())
    return frame.world[size_t(light.node)];
  return light.world;
}

glm::mat4 projection(const Camera& c, float viewportAspect) {
  glm::mat4 p(0.0f);  // glm: p[column][row]
  const float n = c.znear, f = c.zfar;
  if (c.type == Camera::Type::perspective) {
    const float aspect = c.aspectRatio > 0.0f ? c.aspectRatio : viewportAspect;
    const float ty = std::tan(0.5f * c.yfov);
    p[0][0] = 1.0f / ((aspect > 0.0f ? aspect : 1.0f) * ty);
    p[1][1] = 1.0f / ty;
    p[2][3] = -1.0f;
    if (f > 0.0f) {
      p[2][2] = (f + n) / (n - f);
      p[3][2] = 2.0f * f * n / (n - f);
    } else {  // infinite far plane
      p[2][2] = -1.0f;
      p[3][2] = -2.0f * n;
    }
  } else {
    const float xmag = viewportAspect > 0.0f ? std::fabs(c.ymag) * viewportAspect : c.xmag;
    p[0][0] = 1.0f / xmag;
    p[1][1] = 1.0f / c.ymag;
    p[2][2] = 2.0f / (n - f);
    p[3][2] = (f + n) / (n - f);
    p[3][3] = 1.0f;
  }
  return p;
}

std::vector<glm::vec3> worldPositions(const Draw& draw, const Primitive& prim,
                                      const FrameTransforms& frame) {
  std::vector<glm::vec3> out(prim.positions.size());
  const bool skinned = draw.skin >= 0 && size_t(draw.skin) < frame.joints.size() &&
                       !prim.joints.empty() && prim.weights.size() == prim.joints.size();
  if (!skinned) {
    const glm::mat4 m =
        size_t(draw.node) < frame.world.size() ? frame.world[size_t(draw.node)] : glm::mat4(1.0f);
    for (size_t i = 0; i < out.size(); ++i) out[i] = glm::vec3(m * glm::vec4(prim.positions[i], 1));
    return out;
  }
  const std::vector<glm::mat4>& joints = frame.joints[size_t(draw.skin)];
  for (size_t i = 0; i < out.size(); ++i) {
    glm::mat4 m(0.0f);
    for (int k = 0; k < 4; ++k)
      if (prim.joints[i][k] < joints.size()) m += prim.weights[i][k] * joints[prim.joints[i][k]];
    out[i] = glm::vec3(m * glm::vec4(prim.positions[i], 1));
  }
  return out;
}

std::vector<glm::vec3> maskTriangles(const Scene& scene, const Mask& mask,
                                     const FrameTransforms& frame) {
  std::vector<glm::vec3> out;
  for (const Mask::Part& part : mask.parts) {
    if (part.mesh < 0 || size_t(part.mesh) >= scene.meshes.size()) continue;
    const Draw asDraw{part.node, part.mesh, part.skin};
    for (const Primitive& prim : scene.meshes[size_t(part.mesh)].primitives) {
      const std::vector<glm::vec3> world = worldPositions(asDraw, prim, frame);
      for (uint32_t i : prim.indices) out.push_back(world[i]);
    }
  }
  return out;
}

}  // namespace fx::scene
