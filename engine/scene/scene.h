// The scene model: a glTF 2.0 file loaded into plain structs, with no GL in sight, plus animation
// and skinning evaluated on the CPU (docs/scene.md). The GL renderer consumes this model.
//
//   auto scene = fx::scene::loadGltf("assets/scenes/default.gltf");
//   if (!scene) return scene.errors();                 // "file:line:col: error: message"
//   fx::scene::FrameTransforms now  = fx::scene::evaluate(*scene, t);
//   fx::scene::FrameTransforms prev = fx::scene::evaluate(*scene, t - dt);   // for velocity
//   for (const fx::scene::Draw& d : scene->draws) ... now.world[d.node] or now.joints[d.skin]
//
// Every index is into the matching vector of Scene; -1 means "none". Matrices are column-major
// (glm), units are the file's (metres by convention), +Y up, right-handed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/core/error.h"
#include "engine/core/image.h"

namespace fx::scene {

// ---- Geometry -------------------------------------------------------------------------------

// One triangle list. Every attribute array is either empty or has positions.size() entries.
struct Primitive {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;    // always filled: the file's, or generated (flat by default)
  std::vector<glm::vec4> tangents;   // xyz + handedness w; the file's, or generated when the
                                     // material has a normal map; else empty
  std::vector<glm::vec2> uv0, uv1;   // TEXCOORD_0/1, normalised ints already divided out
  std::vector<glm::vec4> colors;     // COLOR_0 (RGB gets alpha 1); empty when absent
  std::vector<glm::u16vec4> joints;  // JOINTS_0, indices into the skin's joints
  std::vector<glm::vec4> weights;    // WEIGHTS_0, renormalised to sum to 1
  std::vector<uint32_t> indices;     // triangle list, 3 per triangle, always present
  int material = -1;                 // -1: kDefaultMaterial
  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // object space, of the (unskinned) positions
  bool generatedNormals = false, generatedTangents = false;
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;  // triangles, strips and fans; points and lines are skipped
  std::string mask;                   // extras.fx_mask of the mesh: every instance is a mask
};

// ---- Materials and textures ------------------------------------------------------------------

// Values are glTF's (and GL's) enums, so a renderer can pass them straight through.
enum class Filter : uint16_t {
  nearest = 9728,
  linear = 9729,
  nearest_mipmap_nearest = 9984,
  linear_mipmap_nearest = 9985,
  nearest_mipmap_linear = 9986,
  linear_mipmap_linear = 9987,
};
enum class Wrap : uint16_t { repeat = 10497, clamp_to_edge = 33071, mirrored_repeat = 33648 };

// A file's sampler; an absent filter becomes linear (mag) and linear_mipmap_linear (min).
struct Sampler {
  Filter magFilter = Filter::linear;
  Filter minFilter = Filter::linear_mipmap_linear;
  Wrap wrapS = Wrap::repeat, wrapT = Wrap::repeat;
};

// A decoded image. `pixels` holds the file's values as stored (8-bit /255, 16-bit /65535): no
// colour conversion, so a renderer can upload colour images as sRGB textures losslessly.
struct TextureImage {
  std::string name, uri;     // uri: the file name, "data:" or "bufferView N" (for messages)
  fx::Image pixels;          // RGBA, top row first (flip for GL, see engine/core/image.h)
  int bits = 8;              // 8 or 16 per channel in the file
  bool usedAsColor = false;  // sampled as base colour or emissive: sRGB-encoded
  bool usedAsData = false;   // sampled as normal, metallic-roughness or occlusion: linear
};

struct Texture {
  int image = -1;
  Sampler sampler;  // the file's sampler, or the defaults above
};

// A material's use of a texture.
struct TextureRef {
  int texture = -1;             // -1: no texture
  int texCoord = 0;             // which UV set (0 or 1), after KHR_texture_transform's override
  glm::mat3 uvTransform{1.0f};  // KHR_texture_transform: uv' = (M * vec3(uv, 1)).xy
};

enum class AlphaMode : uint8_t { opaque, mask, blend };

// Metallic-roughness PBR, with glTF's defaults.
struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  TextureRef baseColorTexture;  // sRGB
  float metallicFactor = 1.0f, roughnessFactor = 1.0f;
  TextureRef metallicRoughnessTexture;  // B = metallic, G = roughness
  TextureRef normalTexture;
  float normalScale = 1.0f;
  TextureRef occlusionTexture;  // R
  float occlusionStrength = 1.0f;
  glm::vec3 emissiveFactor{0.0f};
  TextureRef emissiveTexture;     // sRGB
  float emissiveStrength = 1.0f;  // KHR_materials_emissive_strength; multiply with the factor
  AlphaMode alphaMode = AlphaMode::opaque;
  float alphaCutoff = 0.5f;  // AlphaMode::mask only
  bool doubleSided = false;
};

// glTF's default material, for primitives without one: white, metallic 1, roughness 1.
inline const Material kDefaultMaterial{};

// ---- Nodes, cameras, lights, skins ------------------------------------------------------------

struct Node {
  std::string name;
  int parent = -1;
  std::vector<int> children;
  int mesh = -1, skin = -1, camera = -1, light = -1;
  // The rest pose: TRS, or `matrix` when the file gives one (then TRS stay identity and no
  // animation may target the node).
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // glm order: w, x, y, z
  glm::vec3 scale{1.0f};
  bool hasMatrix = false;
  glm::mat4 matrix{1.0f};
  std::string mask;      // extras.fx_mask of this node or its nearest marked ancestor
  bool inScene = false;  // reachable from the default scene's roots
};

struct Camera {
  enum class Type : uint8_t { perspective, orthographic };
  std::string name;
  Type type = Type::perspective;
  float yfov = 0.7854f;             // perspective: vertical field of view, radians
  float aspectRatio = 0.0f;         // perspective: 0 = the viewport's
  float xmag = 1.0f, ymag = 1.0f;   // orthographic half-extents
  float znear = 0.1f, zfar = 0.0f;  // zfar 0: infinite (perspective only)
  int node = -1;          // the first node in the scene that carries it; -1 for the default
  glm::mat4 world{1.0f};  // camera-to-world when node is -1 (the default camera)
};

struct Light {
  enum class Type : uint8_t { directional, point, spot };
  std::string name;
  Type type = Type::directional;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;  // KHR_lights_punctual units: lux (directional), candela (point, spot)
  float range = 0.0f;      // 0: infinite
  float innerConeAngle = 0.0f, outerConeAngle = 0.7853982f;  // spot, radians
  int node = -1;          // the first node in the scene that carries it; -1 for the default
  glm::mat4 world{1.0f};  // light-to-world when node is -1; the light shines along local -Z
};

struct Skin {
  std::string name;
  std::vector<int> joints;                     // nodes
  std::vector<glm::mat4> inverseBindMatrices;  // one per joint (identity when the file has none)
  int skeleton = -1;
};

// ---- Animation --------------------------------------------------------------------------------

enum class Interpolation : uint8_t { linear, step, cubicspline };
enum class AnimPath : uint8_t { translation, rotation, scale };

struct AnimSampler {
  Interpolation interpolation = Interpolation::linear;
  std::vector<float> times;       // strictly increasing seconds
  std::vector<glm::vec4> values;  // vec3 in xyz, or quaternion x,y,z,w; CUBICSPLINE stores
                                  // in-tangent, value, out-tangent per key (3 per time)
};

struct AnimChannel {
  int node = -1;
  AnimPath path = AnimPath::translation;
  int sampler = -1;  // into the animation's samplers
};

struct Animation {
  std::string name;
  std::vector<AnimSampler> samplers;
  std::vector<AnimChannel> channels;  // morph-weight channels are dropped (no morph targets)
  float duration = 0.0f;              // the last key time of any sampler
};

// ---- The scene --------------------------------------------------------------------------------

// One shaded mesh instance: a node of the default scene with a mesh that is not a mask.
struct Draw {
  int node = -1, mesh = -1;
  int skin = -1;  // skinned: positions become sum(w_i * joints[skin][j_i] * p), world space
};

// A named mask: triangles that go to the stencil, never shaded. Parts keep their node so moving
// masks follow the animation (maskTriangles); `triangles` is the world-space list at t = 0.
struct Mask {
  std::string name;
  struct Part {
    int node = -1, mesh = -1, skin = -1;
  };
  std::vector<Part> parts;
  std::vector<glm::vec3> triangles;  // 3 vertices per triangle, world space, t = 0
};

struct Scene {
  std::string file;  // the path it was loaded from
  std::vector<Node> nodes;
  std::vector<int> roots;      // the default scene's root nodes
  std::vector<int> nodeOrder;  // every node, parents before children
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<TextureImage> images;
  std::vector<Camera> cameras;  // the file's cameras only
  std::vector<Light> lights;    // the file's lights only
  std::vector<Skin> skins;
  std::vector<Animation> animations;
  std::vector<Draw> draws;  // shaded instances (masks excluded)
  std::vector<Mask> masks;

  glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // world AABB of the draws at t = 0 (skinned too)
  Camera defaultCamera;     // frames the bounds (docs/scene.md); use it when `cameras` is empty
  Light defaultLight;       // use it when `lights` is empty
  glm::vec3 ambient{0.0f};  // constant ambient radiance: 0.03 with the file's lights, 0.1 with
                            // the default light, so every file is visible

  std::vector<std::string> warnings;  // tinygltf's and ours; the file still loaded
};

// ---- Loading ----------------------------------------------------------------------------------

struct LoadOptions {
  bool smoothNormals = false;  // generate smooth (area-weighted) normals instead of glTF's flat
  bool decodeImages = true;    // false: images keep their size and bits, but no pixels
};

// Loads a .gltf (external or data-URI buffers) or .glb. Every failure is an fx::Error naming the
// file, with the line:col of the offending JSON value where there is one. URIs are confined to
// the file's folder: no absolute paths, no "..", no schemes but data:, nothing else is opened.
[[nodiscard]] Result<Scene> loadGltf(const std::string& path, const LoadOptions& options = {});

// Required extensions the loader supports; any other in extensionsRequired is an error.
[[nodiscard]] const std::vector<std::string>& supportedExtensions();

// ---- Evaluation -------------------------------------------------------------------------------

// Which animations play. animation -1 plays all of them together on one timeline that loops
// over the longest; where two target the same node property, the earlier one wins.
struct Playback {
  int animation = -1;
  bool loop = true;  // false: clamp time to [0, duration]
};

struct FrameTransforms {
  std::vector<glm::mat4> local;                // per node
  std::vector<glm::mat4> world;                // per node
  std::vector<std::vector<glm::mat4>> joints;  // per skin, per joint: world(joint) * inverseBind
};

// The node transforms and joint matrices at time t (seconds). Evaluate t - dt for the previous
// frame's transforms (velocity).
[[nodiscard]] FrameTransforms evaluate(const Scene& scene, double t, const Playback& playback = {});

// The timeline length that evaluate() loops over for `playback`.
[[nodiscard]] float playbackDuration(const Scene& scene, const Playback& playback = {});

// The camera's (or light's) world matrix in a frame: its node's, or its fixed `world`.
[[nodiscard]] glm::mat4 cameraWorld(const Camera& camera, const FrameTransforms& frame);
[[nodiscard]] glm::mat4 lightWorld(const Light& light, const FrameTransforms& frame);

// glTF's projection matrices (clip z in [-1, 1]). A perspective camera uses `viewportAspect`
// when its own aspectRatio is 0; an orthographic one keeps ymag and widens xmag to the viewport.
[[nodiscard]] glm::mat4 projection(const Camera& camera, float viewportAspect);

// A mask's world-space triangles in a frame (skinned parts are skinned).
[[nodiscard]] std::vector<glm::vec3> maskTriangles(const Scene& scene, const Mask& mask,
                                                   const FrameTransforms& frame);

// World-space positions of a draw's primitive in a frame, skinned where the draw is.
[[nodiscard]] std::vector<glm::vec3> worldPositions(const Draw& draw, const Primitive& primitive,
                                                    const FrameTransforms& frame);

}  // namespace fx::scene
