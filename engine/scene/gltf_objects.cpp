// Cameras, KHR_lights_punctual lights and skins, each tied to the node that places it.
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace {

// The first node of the default scene that carries object `index` (by `field`); later
// instances are reported, since the model keeps one placement per camera or light.
template <class Field>
int placement(const Context& ctx, const Scene& scene, int index, Field field, const char* kind) {
  int found = -1;
  for (int n : scene.nodeOrder) {
    const Node& node = scene.nodes[size_t(n)];
    if (!node.inScene || field(node) != index) continue;
    if (found < 0) {
      found = n;
    } else {
      ctx.warn(std::string(kind) + " " + std::to_string(index) +
               " is on several nodes; only node " + std::to_string(found) + " is used");
      break;
    }
  }
  return found;
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

Status convertCamerasAndLights(const Context& ctx, Scene& scene) {
  const tinygltf::Model& m = *ctx.model;
  for (size_t i = 0; i < m.cameras.size(); ++i) {
    const tinygltf::Camera& in = m.cameras[i];
    const std::string at = ptr("cameras", i);
    const std::string what = "camera " + std::to_string(i);
    Camera c;
    c.name = in.name;
    if (in.type == "perspective") {
      const tinygltf::PerspectiveCamera& p = in.perspective;
      if (!positive(p.yfov) || p.yfov >= M_PI || !positive(p.znear) ||
          (p.zfar != 0.0 && !(p.zfar > p.znear)) || p.aspectRatio < 0.0)
        return ctx.error(ErrorId::gltf_camera_invalid, at + "/perspective",
                         what +
                             ": needs 0 < yfov < pi, znear > 0, zfar > znear (or none), "
                             "aspectRatio > 0 (or none)");
      c.type = Camera::Type::perspective;
      c.yfov = float(p.yfov);
      c.aspectRatio = float(p.aspectRatio);
      c.znear = float(p.znear);
      c.zfar = float(p.zfar);
    } else if (in.type == "orthographic") {
      const tinygltf::OrthographicCamera& o = in.orthographic;
      if (!std::isfinite(o.xmag) || !std::isfinite(o.ymag) || o.xmag == 0.0 || o.ymag == 0.0 ||
          !(o.znear >= 0.0) || !(o.zfar > o.znear) || !std::isfinite(o.zfar))
        return ctx.error(ErrorId::gltf_camera_invalid, at + "/orthographic",
                         what + ": needs non-zero xmag and ymag, znear >= 0 and zfar > znear");
      c.type = Camera::Type::orthographic;
      c.xmag = float(o.xmag);
      c.ymag = float(o.ymag);
      c.znear = float(o.znear);
      c.zfar = float(o.zfar);
    } else {
      return ctx.error(
          ErrorId::gltf_camera_invalid, at + "/type",
          what + ": unknown type '" + in.type + "'; expected 'perspective' or 'orthographic'");
    }
    c.node = placement(
        ctx, scene, int(i), [](const Node& n) { return n.camera; }, "camera");
    scene.cameras.push_back(c);
  }

  for (size_t i = 0; i < m.lights.size(); ++i) {
    const tinygltf::Light& in = m.lights[i];
    const std::string at = "/extensions/KHR_lights_punctual/lights/" + std::to_string(i);
    const std::string what = "light " + std::to_string(i);
    Light l;
    l.name = in.name;
    const int type = choiceIndex(in.type, {"directional", "point", "spot"});
    if (type < 0)
      return ctx.error(
          ErrorId::gltf_light_invalid, at,
          what + ": unknown type '" + in.type + "'; expected 'directional', 'point' or 'spot'");
    l.type = Light::Type(type);
    for (size_t k = 0; k < in.color.size() && k < 3; ++k) l.color[int(k)] = float(in.color[k]);
    l.intensity = float(in.intensity);
    l.range = float(in.range);
    l.innerConeAngle = float(in.spot.innerConeAngle);
    l.outerConeAngle = float(in.spot.outerConeAngle);
    if (!(l.intensity >= 0.0f) || !std::isfinite(l.intensity) || !(l.range >= 0.0f) ||
        !std::isfinite(glm::dot(l.color, l.color)))
      return ctx.error(ErrorId::gltf_light_invalid, at,
                       what + ": intensity and range must be finite and not negative");
    if (l.type == Light::Type::spot &&
        !(l.innerConeAngle >= 0.0f && l.innerConeAngle < l.outerConeAngle &&
          l.outerConeAngle <= float(M_PI / 2)))
      return ctx.error(ErrorId::gltf_light_invalid, at,
                       what + ": needs 0 <= innerConeAngle < outerConeAngle <= pi/2");
    l.node = placement(
        ctx, scene, int(i), [](const Node& n) { return n.light; }, "light");
    scene.lights.push_back(l);
  }
  return Ok{};
}

Status convertSkins(const Context& ctx, Scene& scene) {
  const tinygltf::Model& m = *ctx.model;
  for (size_t i = 0; i < m.skins.size(); ++i) {
    const tinygltf::Skin& in = m.skins[i];
    const std::string at = ptr("skins", i);
    const std::string what = "skin " + std::to_string(i);
    Skin s;
    s.name = in.name;
    if (in.joints.empty())
      return ctx.error(ErrorId::gltf_skin_invalid, at, what + " has no joints");
    for (int j : in.joints) {
      if (j < 0 || size_t(j) >= scene.nodes.size())
        return ctx.error(ErrorId::gltf_missing_object, at + "/joints",
                         what + ": joint node " + std::to_string(j) + " does not exist");
      s.joints.push_back(j);
    }
    if (in.skeleton < -1 || (in.skeleton >= 0 && size_t(in.skeleton) >= scene.nodes.size()))
      return ctx.error(ErrorId::gltf_missing_object, at + "/skeleton",
                       what + ": skeleton node does not exist");
    s.skeleton = in.skeleton;
    s.inverseBindMatrices.assign(s.joints.size(), glm::mat4(1.0f));
    if (in.inverseBindMatrices >= 0) {
      auto f = readFloats(ctx, in.inverseBindMatrices, {16}, at + "/inverseBindMatrices",
                          what + " inverseBindMatrices");
      if (!f) return f.errors();
      if (f->count < s.joints.size())
        return ctx.error(ErrorId::gltf_skin_invalid, at + "/inverseBindMatrices",
                         what + " has " + std::to_string(s.joints.size()) + " joints but " +
                             std::to_string(f->count) + " inverse bind matrices");
      for (size_t j = 0; j < s.joints.size(); ++j)
        s.inverseBindMatrices[j] = glm::make_mat4(&f->v[j * 16]);  // column-major, as glm
    }
    scene.skins.push_back(std::move(s));
  }
  return Ok{};
}

}  // namespace fx::scene::detail
