// Samplers, textures and metallic-roughness materials, with KHR_materials_emissive_strength and
// KHR_texture_transform read from the JSON (tinygltf leaves extensions as generic values).
// Images are marked colour (base colour, emissive: sRGB) or data by the slots that use them.
#include <cmath>

#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace {

bool validFilter(int f, bool min) {
  if (f == 9728 || f == 9729) return true;
  return min && f >= 9984 && f <= 9987;
}

bool validWrap(int w) { return w == 10497 || w == 33071 || w == 33648; }

// A number at `pointer`, or `fallback` when absent; an error when present but not a number.
Result<float> number(const Context& ctx, const std::string& pointer, float fallback) {
  std::optional<json::Node> n = ctx.node(pointer);
  if (!n) return fallback;
  if (!n->value().is_number() || !std::isfinite(n->value().get<double>()))
    return n->error(ErrorId::json_type, "expected a number");
  return float(n->value().get<double>());
}

// KHR_texture_transform: uv' = T * R * S * uv, the extension's own matrix order.
Status readTransform(const Context& ctx, const std::string& info, TextureRef& ref) {
  const std::string at = info + "/extensions/KHR_texture_transform";
  if (!ctx.node(at)) return Ok{};
  auto ox = number(ctx, at + "/offset/0", 0), oy = number(ctx, at + "/offset/1", 0);
  auto rot = number(ctx, at + "/rotation", 0);
  auto sx = number(ctx, at + "/scale/0", 1), sy = number(ctx, at + "/scale/1", 1);
  for (const Result<float>* r : {&ox, &oy, &rot, &sx, &sy})
    if (!*r) return r->errors();
  const float c = std::cos(rot.value()), s = std::sin(rot.value());
  // glm is column-major: each glm::vec3 below is a column.
  const glm::mat3 T(glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(ox.value(), oy.value(), 1));
  const glm::mat3 R(glm::vec3(c, s, 0), glm::vec3(-s, c, 0), glm::vec3(0, 0, 1));
  const glm::mat3 S(glm::vec3(sx.value(), 0, 0), glm::vec3(0, sy.value(), 0), glm::vec3(0, 0, 1));
  ref.uvTransform = T * R * S;
  if (std::optional<json::Node> tc = ctx.node(at + "/texCoord")) {
    if (!tc->value().is_number_integer())
      return tc->error(ErrorId::json_type, "expected an integer texCoord");
    ref.texCoord = tc->value().get<int>();
  }
  return Ok{};
}

Result<TextureRef> textureRef(const Context& ctx, Scene& scene, int index, int texCoord,
                              const std::string& info, bool color) {
  TextureRef ref;
  if (index < 0) return ref;
  if (size_t(index) >= scene.textures.size())
    return ctx.error(ErrorId::gltf_missing_object, info,
                     "texture " + std::to_string(index) + " does not exist");
  ref.texture = index;
  ref.texCoord = texCoord;
  if (Status s = readTransform(ctx, info, ref); !s) return s.errors();
  if (ref.texCoord < 0 || ref.texCoord > 1) {
    ctx.warn(info + ": texCoord " + std::to_string(ref.texCoord) + " is not loaded; using 0");
    ref.texCoord = 0;
  }
  const int image = scene.textures[size_t(index)].image;
  if (image >= 0)
    (color ? scene.images[size_t(image)].usedAsColor : scene.images[size_t(image)].usedAsData) =
        true;
  return ref;
}

glm::vec4 vec(const std::vector<double>& v, glm::vec4 fallback) {
  for (size_t i = 0; i < v.size() && i < 4; ++i) fallback[int(i)] = float(v[i]);
  return fallback;
}

Result<std::vector<Sampler>> convertSamplers(const Context& ctx) {
  const tinygltf::Model& m = *ctx.model;
  std::vector<Sampler> samplers(m.samplers.size());
  for (size_t i = 0; i < m.samplers.size(); ++i) {
    const tinygltf::Sampler& s = m.samplers[i];
    const std::string at = ptr("samplers", i);
    if (s.magFilter != -1 && !validFilter(s.magFilter, false))
      return ctx.error(ErrorId::gltf_material_invalid, at,
                       "sampler " + std::to_string(i) + ": unknown magFilter");
    if (s.minFilter != -1 && !validFilter(s.minFilter, true))
      return ctx.error(ErrorId::gltf_material_invalid, at,
                       "sampler " + std::to_string(i) + ": unknown minFilter");
    if (!validWrap(s.wrapS) || !validWrap(s.wrapT))
      return ctx.error(ErrorId::gltf_material_invalid, at,
                       "sampler " + std::to_string(i) + ": unknown wrap mode");
    if (s.magFilter != -1) samplers[i].magFilter = Filter(s.magFilter);
    if (s.minFilter != -1) samplers[i].minFilter = Filter(s.minFilter);
    samplers[i].wrapS = Wrap(s.wrapS);
    samplers[i].wrapT = Wrap(s.wrapT);
  }
  return samplers;
}

Status convertTextures(const Context& ctx, const std::vector<Sampler>& samplers, Scene& scene) {
  const tinygltf::Model& m = *ctx.model;
  scene.textures.resize(m.textures.size());
  for (size_t i = 0; i < m.textures.size(); ++i) {
    const tinygltf::Texture& t = m.textures[i];
    const std::string at = ptr("textures", i);
    if (t.source >= int(scene.images.size()) || t.sampler >= int(samplers.size()))
      return ctx.error(ErrorId::gltf_missing_object, at,
                       "texture " + std::to_string(i) + " names a missing image or sampler");
    if (t.source < 0) ctx.warn("texture " + std::to_string(i) + " has no image");
    scene.textures[i].image = t.source;
    if (t.sampler >= 0) scene.textures[i].sampler = samplers[size_t(t.sampler)];
  }
  return Ok{};
}

// The factors, alpha mode and emissive strength of material `i`.
Status readFactors(const Context& ctx, size_t i, Material& out) {
  const tinygltf::Material& in = ctx.model->materials[i];
  const std::string at = ptr("materials", i);
  const tinygltf::PbrMetallicRoughness& mr = in.pbrMetallicRoughness;
  out.name = in.name;
  out.baseColorFactor = vec(mr.baseColorFactor, glm::vec4(1.0f));
  out.metallicFactor = float(mr.metallicFactor);
  out.roughnessFactor = float(mr.roughnessFactor);
  out.emissiveFactor = glm::vec3(vec(in.emissiveFactor, glm::vec4(0.0f)));
  out.normalScale = float(in.normalTexture.scale);
  out.occlusionStrength = float(in.occlusionTexture.strength);
  out.alphaCutoff = float(in.alphaCutoff);
  out.doubleSided = in.doubleSided;
  const int alphaMode = choiceIndex(in.alphaMode, {"OPAQUE", "MASK", "BLEND"});
  if (alphaMode < 0)
    return ctx.error(
        ErrorId::gltf_material_invalid, at + "/alphaMode",
        "unknown alphaMode '" + in.alphaMode + "'; expected 'OPAQUE', 'MASK' or 'BLEND'");
  out.alphaMode = AlphaMode(alphaMode);
  auto strength =
      number(ctx, at + "/extensions/KHR_materials_emissive_strength/emissiveStrength", 1.0f);
  if (!strength) return strength.errors();
  if (strength.value() < 0.0f)
    return ctx.error(ErrorId::gltf_material_invalid,
                     at + "/extensions/KHR_materials_emissive_strength",
                     "emissiveStrength must not be negative");
  out.emissiveStrength = strength.value();
  return Ok{};
}

// The five texture slots of material `i`.
Status readTextureSlots(const Context& ctx, Scene& scene, size_t i, Material& out) {
  const tinygltf::Material& in = ctx.model->materials[i];
  const std::string at = ptr("materials", i);
  const std::string pbr = at + "/pbrMetallicRoughness";
  const tinygltf::PbrMetallicRoughness& mr = in.pbrMetallicRoughness;
  struct Slot {
    TextureRef* ref;
    int index, texCoord;
    std::string info;
    bool color;
  };
  const Slot slots[] = {
      {&out.baseColorTexture, mr.baseColorTexture.index, mr.baseColorTexture.texCoord,
       pbr + "/baseColorTexture", true},
      {&out.metallicRoughnessTexture, mr.metallicRoughnessTexture.index,
       mr.metallicRoughnessTexture.texCoord, pbr + "/metallicRoughnessTexture", false},
      {&out.normalTexture, in.normalTexture.index, in.normalTexture.texCoord, at + "/normalTexture",
       false},
      {&out.occlusionTexture, in.occlusionTexture.index, in.occlusionTexture.texCoord,
       at + "/occlusionTexture", false},
      {&out.emissiveTexture, in.emissiveTexture.index, in.emissiveTexture.texCoord,
       at + "/emissiveTexture", true},
  };
  for (const Slot& s : slots) {
    auto ref = textureRef(ctx, scene, s.index, s.texCoord, s.info, s.color);
    if (!ref) return ref.errors();
    *s.ref = ref.value();
  }
  return Ok{};
}

}  // namespace

Status convertMaterials(const Context& ctx, Scene& scene) {
  auto samplers = convertSamplers(ctx);
  if (!samplers) return samplers.errors();
  if (Status s = convertTextures(ctx, samplers.value(), scene); !s) return s;
  scene.materials.resize(ctx.model->materials.size());
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    if (Status s = readFactors(ctx, i, scene.materials[i]); !s) return s;
    if (Status s = readTextureSlots(ctx, scene, i, scene.materials[i]); !s) return s;
  }
  return Ok{};
}

}  // namespace fx::scene::detail
