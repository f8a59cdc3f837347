// The 10 third-party models in ../shared/gltf-samples: each loads with the counts of the
// README's smoke test, and each model's special feature reaches the scene model.
#include <glm/gtc/matrix_transform.hpp>

#include "tests/scene/scene_test_util.h"

using namespace fx;
using namespace fx::scene;
using namespace fx::scene::test;

namespace {

struct Expected {
  const char* file;
  size_t nodes, meshes, materials, textures, cameras, skins, animations, lights;
};

// The README's line: nodes/meshes/materials/textures/cameras/skins/animations/lights.
const Expected kModels[] = {
    {"Box/Box.gltf", 2, 1, 1, 0, 0, 0, 0, 0},
    {"BoxTextured/BoxTextured.gltf", 2, 1, 1, 1, 0, 0, 0, 0},
    {"BoxAnimated/BoxAnimated.gltf", 4, 2, 2, 0, 0, 0, 1, 0},
    {"Cameras/Cameras.gltf", 3, 1, 0, 0, 2, 0, 0, 0},
    {"SimpleSkin/SimpleSkin.gltf", 3, 1, 0, 0, 0, 1, 1, 0},
    {"FlightHelmet/FlightHelmet.gltf", 6, 6, 6, 15, 0, 0, 0, 0},
    {"Fox/Fox.glb", 26, 1, 1, 1, 0, 1, 3, 0},
    {"KenneyAlien/alien.glb", 8, 6, 5, 0, 0, 0, 0, 0},
    {"CornellBox/CornellBox.glb", 4, 4, 5, 0, 0, 0, 0, 0},
    {"DepthOfFieldExample/DepthOfFieldExample.glb", 17, 16, 3, 5, 0, 0, 0, 1},
};

bool allFinite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

TEST_CASE("samples: all 10 models load with the README's counts") {
  if (!haveSamples()) return;
  for (const Expected& e : kModels) {
    const std::string file = e.file;
    CAPTURE(file);
    auto r = loadSample(e.file);
    REQUIRE_MESSAGE(r.ok(), errorText(r));
    const Scene& s = r.value();
    CHECK(s.nodes.size() == e.nodes);
    CHECK(s.meshes.size() == e.meshes);
    CHECK(s.materials.size() == e.materials);
    CHECK(s.textures.size() == e.textures);
    CHECK(s.cameras.size() == e.cameras);
    CHECK(s.skins.size() == e.skins);
    CHECK(s.animations.size() == e.animations);
    CHECK(s.lights.size() == e.lights);
    CHECK_MESSAGE(s.warnings.empty(), s.warnings.front());
    // Every file has something to shade, finite bounds and a usable default camera.
    CHECK(!s.draws.empty());
    CHECK(s.masks.empty());
    CHECK(allFinite(s.boundsMin));
    CHECK(allFinite(s.boundsMax));
    CHECK(glm::all(glm::lessThanEqual(s.boundsMin, s.boundsMax)));
    CHECK(glm::length(s.boundsMax - s.boundsMin) > 0.5f);
    CHECK(s.defaultCamera.znear > 0.0f);
    CHECK(s.defaultCamera.zfar > s.defaultCamera.znear);
    for (const Mesh& m : s.meshes)
      for (const Primitive& p : m.primitives) {
        CHECK(p.indices.size() % 3 == 0);
        CHECK(p.normals.size() == p.positions.size());
        for (uint32_t i : p.indices) REQUIRE(i < p.positions.size());
      }
    for (const TextureImage& im : s.images) {
      CHECK(im.pixels.width > 0);
      CHECK(im.pixels.rgba.size() == size_t(im.pixels.width) * size_t(im.pixels.height) * 4);
      CHECK((im.usedAsColor || im.usedAsData));
    }
  }
}

TEST_CASE("samples: Box's matrix node and default material factors") {
  if (!haveSamples()) return;
  const Scene s = requireSample("Box/Box.gltf");
  // Node 0 holds a matrix that turns +Z up into +Y up; node 1 (the mesh) is its child.
  CHECK(s.nodes[0].hasMatrix);
  CHECK(s.nodes[1].parent == 0);
  REQUIRE(s.draws.size() == 1);
  CHECK(s.draws[0].node == 1);
  CHECK(s.materials[0].baseColorFactor.r == doctest::Approx(0.8));
  CHECK(s.materials[0].metallicFactor == 0.0f);
  const FrameTransforms f = evaluate(s, 0.0);
  CHECK(near(f.world[1], s.nodes[0].matrix));
  // The unit box turned by the matrix stays a unit box centred on the origin.
  CHECK(near(s.boundsMin, glm::vec3(-0.5f)));
  CHECK(near(s.boundsMax, glm::vec3(0.5f)));
  CHECK(s.lights.empty());
  CHECK(s.ambient.r == doctest::Approx(0.1));
}

TEST_CASE("samples: BoxTextured's data-URI PNG, sampler and UVs") {
  if (!haveSamples()) return;
  const Scene s = requireSample("BoxTextured/BoxTextured.gltf");
  REQUIRE(s.images.size() == 1);
  CHECK(s.images[0].pixels.width == 211);
  CHECK(s.images[0].pixels.height == 211);
  CHECK(s.images[0].bits == 8);
  CHECK(s.images[0].usedAsColor);
  CHECK_FALSE(s.images[0].usedAsData);
  CHECK(s.textures[0].sampler.wrapS == Wrap::repeat);
  CHECK(s.textures[0].sampler.minFilter == Filter::nearest_mipmap_linear);  // the file's 9986
  CHECK(s.textures[0].sampler.magFilter == Filter::linear);
  CHECK(s.materials[0].baseColorTexture.texture == 0);
  const Primitive& p = s.meshes[0].primitives[0];
  CHECK(p.uv0.size() == p.positions.size());
  // The image is not blank: its pixels vary.
  float lo = 1, hi = 0;
  for (float v : s.images[0].pixels.rgba) lo = std::min(lo, v), hi = std::max(hi, v);
  CHECK(hi - lo > 0.5f);
}

TEST_CASE("samples: Cameras.gltf's perspective and orthographic cameras") {
  if (!haveSamples()) return;
  const Scene s = requireSample("Cameras/Cameras.gltf");
  REQUIRE(s.cameras.size() == 2);
  const Camera& persp = s.cameras[0];
  const Camera& ortho = s.cameras[1];
  CHECK(persp.type == Camera::Type::perspective);
  CHECK(persp.yfov == doctest::Approx(0.7));
  CHECK(persp.aspectRatio == doctest::Approx(1.0));
  CHECK(persp.znear == doctest::Approx(0.01));
  CHECK(persp.zfar == doctest::Approx(100));
  CHECK(ortho.type == Camera::Type::orthographic);
  CHECK(persp.node == 1);
  CHECK(ortho.node == 2);

  // glTF's projection matrices: perspective with the file's aspect ratio 1 whatever the viewport.
  const glm::mat4 P = projection(persp, 16.0f / 9.0f);
  const float f = 1.0f / std::tan(0.35f);
  CHECK(P[0][0] == doctest::Approx(f));
  CHECK(P[1][1] == doctest::Approx(f));
  CHECK(P[2][2] == doctest::Approx((100.0 + 0.01) / (0.01 - 100.0)));
  CHECK(P[3][2] == doctest::Approx(2.0 * 100.0 * 0.01 / (0.01 - 100.0)));
  CHECK(P[2][3] == -1.0f);
  CHECK(P[3][3] == 0.0f);
  // It matches GLM's own perspective for the same numbers.
  CHECK(near(P, glm::perspective(0.7f, 1.0f, 0.01f, 100.0f), 1e-4f));

  // Orthographic: xmag = ymag = 1 on a square viewport; ymag kept and xmag widened on 2:1.
  const glm::mat4 O = projection(ortho, 0.0f);
  CHECK(O[0][0] == doctest::Approx(1.0));
  CHECK(O[1][1] == doctest::Approx(1.0));
  CHECK(O[2][2] == doctest::Approx(2.0 / (0.01 - 100.0)));
  CHECK(O[3][2] == doctest::Approx((100.0 + 0.01) / (0.01 - 100.0)));
  CHECK(O[3][3] == 1.0f);
  CHECK(projection(ortho, 2.0f)[0][0] == doctest::Approx(0.5));

  // Both cameras sit at their nodes' translation (0.5, 0.5, 3).
  const FrameTransforms frame = evaluate(s, 0.0);
  CHECK(near(glm::vec3(cameraWorld(persp, frame)[3]), glm::vec3(0.5f, 0.5f, 3.0f)));
  CHECK(near(glm::vec3(cameraWorld(ortho, frame)[3]), glm::vec3(0.5f, 0.5f, 3.0f)));
  // The mesh has no material: the default one applies.
  CHECK(s.meshes[0].primitives[0].material == -1);
  CHECK(kDefaultMaterial.metallicFactor == 1.0f);
  CHECK(kDefaultMaterial.baseColorFactor == glm::vec4(1.0f));
}

TEST_CASE("samples: CornellBox's emitter reaches emissive strength 100") {
  if (!haveSamples()) return;
  const Scene s = requireSample("CornellBox/CornellBox.glb");
  const Material& light = s.materials[0];
  CHECK(light.name == "Emitter_Light_temp");
  CHECK(light.emissiveFactor == glm::vec3(1.0f));
  CHECK(light.emissiveStrength == 100.0f);
  CHECK(light.doubleSided);
  for (size_t i = 1; i < s.materials.size(); ++i) CHECK(s.materials[i].emissiveStrength == 1.0f);
  // No lights in the file: the default light and the larger ambient term.
  CHECK(s.lights.empty());
  CHECK(s.defaultLight.type == Light::Type::directional);
  CHECK(s.defaultLight.intensity > 0.0f);
}

TEST_CASE("samples: DepthOfFieldExample gets generated tangents and its required light") {
  if (!haveSamples()) return;
  const Scene s = requireSample("DepthOfFieldExample/DepthOfFieldExample.glb");
  REQUIRE(s.lights.size() == 1);
  const Light& sun = s.lights[0];
  CHECK(sun.type == Light::Type::directional);
  CHECK(sun.name == "Sun");
  CHECK(sun.intensity == 6830.0f);
  REQUIRE(sun.node >= 0);
  CHECK(s.nodes[size_t(sun.node)].name == "Sun");
  CHECK(s.ambient.r == doctest::Approx(0.03));
  // The sun shines down: its local -Z in world space has a negative y.
  const glm::vec3 dir = -glm::vec3(lightWorld(sun, evaluate(s, 0.0))[2]);
  CHECK(dir.y < -0.5f);

  CHECK(s.materials[1].name == "Lava");
  CHECK(s.materials[1].emissiveStrength == 20.0f);
  CHECK(s.images[size_t(s.textures[size_t(s.materials[1].emissiveTexture.texture)].image)]
            .usedAsColor);
  size_t generated = 0;
  for (const Mesh& m : s.meshes)
    for (const Primitive& p : m.primitives) {
      const Material& mat = p.material >= 0 ? s.materials[size_t(p.material)] : kDefaultMaterial;
      if (mat.normalTexture.texture < 0) continue;
      // The file has normal maps but no TANGENT: every such primitive gets unit tangents,
      // perpendicular to the normals, with a handedness of +-1.
      CHECK(p.generatedTangents);
      REQUIRE(p.tangents.size() == p.positions.size());
      for (size_t v = 0; v < p.tangents.size(); ++v) {
        const glm::vec3 t(p.tangents[v]);
        CHECK(glm::length(t) == doctest::Approx(1.0).epsilon(1e-4));
        CHECK(std::fabs(glm::dot(t, p.normals[v])) < 1e-4f);
        CHECK(std::fabs(p.tangents[v].w) == 1.0f);
      }
      ++generated;
    }
  CHECK(generated > 0);
}

TEST_CASE("samples: FlightHelmet's external images, BLEND lens and file tangents") {
  if (!haveSamples()) return;
  const Scene s = requireSample("FlightHelmet/FlightHelmet.gltf");
  size_t blend = 0;
  for (const Material& m : s.materials)
    if (m.alphaMode == AlphaMode::blend) {
      ++blend;
      CHECK(m.name == "LensesMat");
    }
  CHECK(blend == 1);
  size_t color = 0, data = 0;
  for (const TextureImage& im : s.images) {
    // Bevy's copy downscaled every texture to 512x512, except the lens normal map (32x32).
    const bool lensNormal = im.uri == "FlightHelmet_Materials_LensesMat_Normal.png";
    CHECK(im.pixels.width == (lensNormal ? 32 : 512));
    color += im.usedAsColor;
    data += im.usedAsData;
  }
  CHECK(color == 5);  // a base colour per material
  CHECK(data == 10);  // normal and occlusion-roughness-metal
  for (const Mesh& m : s.meshes)
    for (const Primitive& p : m.primitives) {
      CHECK_FALSE(p.generatedTangents);
      CHECK(p.tangents.size() == p.positions.size());
    }
}

TEST_CASE("samples: Fox lists its three animations and skins 24 joints") {
  if (!haveSamples()) return;
  const Scene s = requireSample("Fox/Fox.glb");
  REQUIRE(s.animations.size() == 3);
  CHECK(s.animations[0].name == "Survey");
  CHECK(s.animations[1].name == "Walk");
  CHECK(s.animations[2].name == "Run");
  for (const Animation& a : s.animations) CHECK(a.duration > 0.0f);
  REQUIRE(s.skins.size() == 1);
  CHECK(s.skins[0].joints.size() == 24);
  REQUIRE(s.draws.size() == 1);
  CHECK(s.draws[0].skin == 0);
  // Fox spans about 155 units: the bounds (skinned at t = 0) say so.
  const float extent = glm::length(s.boundsMax - s.boundsMin);
  CHECK(extent > 100.0f);
  CHECK(extent < 300.0f);
  // Playing one animation loops over its own duration.
  CHECK(playbackDuration(s, {1, true}) == s.animations[1].duration);
  CHECK(playbackDuration(s) ==
        std::max({s.animations[0].duration, s.animations[1].duration, s.animations[2].duration}));
}

TEST_CASE("samples: alien.glb's three-level hierarchy and 18 primitives") {
  if (!haveSamples()) return;
  const Scene s = requireSample("KenneyAlien/alien.glb");
  size_t prims = 0;
  for (const Mesh& m : s.meshes) prims += m.primitives.size();
  CHECK(prims == 18);
  int deepest = 0;
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    int depth = 0;
    for (int p = s.nodes[i].parent; p >= 0; p = s.nodes[size_t(p)].parent) ++depth;
    deepest = std::max(deepest, depth);
  }
  CHECK(deepest == 2);
  // Parents come before children in nodeOrder.
  std::vector<int> pos(s.nodes.size());
  for (size_t k = 0; k < s.nodeOrder.size(); ++k) pos[size_t(s.nodeOrder[k])] = int(k);
  for (size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].parent >= 0) CHECK(pos[size_t(s.nodes[i].parent)] < pos[i]);
}

TEST_CASE("samples: the default camera frames the bounds and the default light shines down") {
  if (!haveSamples()) return;
  for (const char* file : {"Box/Box.gltf", "Fox/Fox.glb", "CornellBox/CornellBox.glb"}) {
    CAPTURE(std::string(file));
    const Scene s = requireSample(file);
    const Camera& c = s.defaultCamera;
    CHECK(c.node == -1);
    CHECK(c.yfov == doctest::Approx(glm::radians(45.0)));
    const glm::mat4 viewProj = projection(c, 1.0f) * glm::inverse(cameraWorld(c, evaluate(s, 0)));
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 p((corner & 1 ? s.boundsMax : s.boundsMin).x,
                        (corner & 2 ? s.boundsMax : s.boundsMin).y,
                        (corner & 4 ? s.boundsMax : s.boundsMin).z);
      const glm::vec4 clip = viewProj * glm::vec4(p, 1);
      const glm::vec3 ndc = glm::vec3(clip) / clip.w;
      CHECK(clip.w > 0.0f);
      CHECK(glm::all(glm::lessThanEqual(glm::abs(ndc), glm::vec3(1.0f))));
    }
    const glm::vec3 along = -glm::vec3(lightWorld(s.defaultLight, evaluate(s, 0))[2]);
    CHECK(near(along, glm::normalize(glm::vec3(-0.4f, -1.0f, -0.6f))));
  }
}

TEST_CASE("samples: decodeImages = false keeps image sizes without pixels") {
  if (!haveSamples()) return;
  auto r = loadSample("FlightHelmet/FlightHelmet.gltf", {false, false});
  REQUIRE_MESSAGE(r.ok(), errorText(r));
  for (const TextureImage& im : r->images) {
    CHECK(im.pixels.width > 0);
    CHECK(im.pixels.rgba.empty());
  }
}
