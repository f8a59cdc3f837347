// Animations: samplers (key times, values, interpolation) and TRS channels, checked so that
// evaluation needs no bounds checks. Morph-weight channels are dropped with a warning.
#include <algorithm>

#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace {

Result<AnimSampler> readSampler(const Context& ctx, const tinygltf::AnimationSampler& in,
                                const std::string& at, const std::string& what, int components) {
  AnimSampler s;
  const int interpolation = choiceIndex(in.interpolation, {"LINEAR", "STEP", "CUBICSPLINE"});
  if (interpolation < 0)
    return ctx.error(ErrorId::gltf_animation_invalid, at + "/interpolation",
                     what + ": unknown interpolation '" + in.interpolation +
                         "'; expected 'LINEAR', 'STEP' or 'CUBICSPLINE'");
  s.interpolation = Interpolation(interpolation);
  auto times = readFloats(ctx, in.input, {1}, at + "/input", what + " input");
  if (!times) return times.errors();
  s.times = std::move(times->v);
  for (size_t k = 1; k < s.times.size(); ++k)
    if (!(s.times[k] > s.times[k - 1]))
      return ctx.error(ErrorId::gltf_animation_invalid, at + "/input",
                       what + ": key times must increase (key " + std::to_string(k) + " is at " +
                           std::to_string(s.times[k]) + ")");
  auto values = readFloats(ctx, in.output, {components}, at + "/output", what + " output");
  if (!values) return values.errors();
  const size_t perKey = s.interpolation == Interpolation::cubicspline ? 3 : 1;
  if (values->count != s.times.size() * perKey)
    return ctx.error(ErrorId::gltf_animation_invalid, at + "/output",
                     what + " has " + std::to_string(s.times.size()) + " key times but " +
                         std::to_string(values->count) + " values (expected " +
                         std::to_string(s.times.size() * perKey) + ")");
  s.values.resize(values->count, glm::vec4(0.0f));
  for (size_t k = 0; k < values->count; ++k)
    for (int c = 0; c < components; ++c)
      s.values[k][c] = values->v[k * size_t(components) + size_t(c)];
  if (components == 4 && s.interpolation != Interpolation::cubicspline)
    for (glm::vec4& q : s.values)
      if (glm::dot(q, q) > 0.0f) q = glm::normalize(q);
  return s;
}

}  // namespace

Status convertAnimations(const Context& ctx, Scene& scene) {
  const tinygltf::Model& m = *ctx.model;
  for (size_t a = 0; a < m.animations.size(); ++a) {
    const tinygltf::Animation& in = m.animations[a];
    const std::string at = ptr("animations", a);
    Animation out;
    out.name = in.name;
    // A sampler's value width depends on the path of the channel that uses it.
    std::vector<int> samplerOf(in.samplers.size(), -1), widthOf(in.samplers.size(), 0);
    for (size_t c = 0; c < in.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = in.channels[c];
      const std::string cat = at + "/channels/" + std::to_string(c);
      const std::string what = "animation " + std::to_string(a) + " channel " + std::to_string(c);
      if (ch.target_path == "weights") {
        ctx.warn(what + " animates morph weights; ignored");
        continue;
      }
      AnimChannel out_ch;
      const int path = choiceIndex(ch.target_path, {"translation", "rotation", "scale"});
      if (path < 0)
        return ctx.error(ErrorId::gltf_animation_invalid, cat + "/target/path",
                         what + ": unknown path '" + ch.target_path + "'");
      out_ch.path = AnimPath(path);
      const int components = out_ch.path == AnimPath::rotation ? 4 : 3;
      if (ch.target_node < 0 || size_t(ch.target_node) >= scene.nodes.size())
        return ctx.error(ErrorId::gltf_missing_object, cat + "/target",
                         what + " targets no existing node");
      if (scene.nodes[size_t(ch.target_node)].hasMatrix)
        return ctx.error(ErrorId::gltf_animation_invalid, cat + "/target",
                         what + " targets node " + std::to_string(ch.target_node) +
                             ", which has a matrix (only TRS can be animated)");
      if (ch.sampler < 0 || size_t(ch.sampler) >= in.samplers.size())
        return ctx.error(ErrorId::gltf_missing_object, cat + "/sampler",
                         what + ": sampler does not exist");
      out_ch.node = ch.target_node;
      int& index = samplerOf[size_t(ch.sampler)];
      if (index < 0) {
        const std::string sat = at + "/samplers/" + std::to_string(ch.sampler);
        auto s =
            readSampler(ctx, in.samplers[size_t(ch.sampler)], sat,
                        "animation " + std::to_string(a) + " sampler " + std::to_string(ch.sampler),
                        components);
        if (!s) return s.errors();
        index = int(out.samplers.size());
        out.samplers.push_back(std::move(s).value());
      }
      if (widthOf[size_t(ch.sampler)] != 0 && widthOf[size_t(ch.sampler)] != components)
        return ctx.error(ErrorId::gltf_animation_invalid, cat + "/sampler",
                         what + ": its sampler also drives another kind of path");
      widthOf[size_t(ch.sampler)] = components;
      out_ch.sampler = index;
      out.channels.push_back(out_ch);
    }
    for (const AnimSampler& s : out.samplers)
      if (!s.times.empty()) out.duration = std::max(out.duration, s.times.back());
    scene.animations.push_back(std::move(out));
  }
  return Ok{};
}

}  // namespace fx::scene::detail
