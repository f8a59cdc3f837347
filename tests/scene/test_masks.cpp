// Masks: geometry marked with extras.fx_mask (on a node, inherited by its subtree, or on a mesh)
// becomes a named list of world-space triangles and is left out of the shaded draws.
#include <algorithm>
#include <filesystem>

#include "tests/scene/scene_test_util.h"

using namespace fx;
using namespace fx::scene;
using namespace fx::scene::test;

namespace {

const Mask* findMask(const Scene& s, const std::string& name) {
  for (const Mask& m : s.masks)
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace

TEST_CASE("masks: a node with extras.fx_mask is a mask, not a shaded mesh") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  g["nodes"] = {
      {{"name", "shaded"}, {"mesh", 0}},
      {{"name", "window"},
       {"mesh", 0},
       {"translation", {0, 0, -2}},
       {"extras", {{"fx_mask", "window"}}}},
  };
  g["scenes"][0]["nodes"] = {0, 1};
  auto r = loadGltf(writeGltf(scratchDir("mask"), "mask.gltf", g, b));
  REQUIRE_MESSAGE(r.ok(), errorText(r));
  const Scene& s = r.value();
  REQUIRE(s.draws.size() == 1);
  CHECK(s.draws[0].node == 0);
  REQUIRE(s.masks.size() == 1);
  const Mask& m = s.masks[0];
  CHECK(m.name == "window");
  REQUIRE(m.parts.size() == 1);
  CHECK(m.parts[0].node == 1);
  CHECK(s.nodes[1].mask == "window");
  // World-space triangle at t = 0: the mesh's three corners moved by the node's translation.
  REQUIRE(m.triangles.size() == 3);
  CHECK(near(m.triangles[0], glm::vec3(0, 0, -2)));
  CHECK(near(m.triangles[1], glm::vec3(1, 0, -2)));
  CHECK(near(m.triangles[2], glm::vec3(0, 1, -2)));
  // The bounds are those of the shaded triangle only.
  CHECK(near(s.boundsMin, glm::vec3(0, 0, 0)));
  CHECK(near(s.boundsMax, glm::vec3(1, 1, 0)));
}

TEST_CASE("masks: mesh marks, subtree inheritance and parts of one name") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  g["meshes"].push_back(g["meshes"][0]);
  g["meshes"][1]["extras"] = {{"fx_mask", "door"}};
  g["nodes"] = {
      {{"mesh", 0}},                              // 0 shaded
      {{"mesh", 1}, {"translation", {3, 0, 0}}},  // 1 door (mesh)
      {{"children", {3}}, {"extras", {{"fx_mask", "group"}}}, {"scale", {2, 2, 2}}},  // 2
      {{"mesh", 0}},                                       // 3 inherits group
      {{"mesh", 0}, {"extras", {{"fx_mask", "window"}}}},  // 4
      {{"mesh", 0}, {"extras", {{"fx_mask", "window"}}}, {"translation", {0, 5, 0}}},  // 5
      {{"mesh", 0}, {"extras", {{"other", 1}}}},                                       // 6 shaded
  };
  g["scenes"][0]["nodes"] = {0, 1, 2, 4, 5, 6};
  auto r = loadGltf(writeGltf(scratchDir("mask2"), "mask2.gltf", g, b));
  REQUIRE_MESSAGE(r.ok(), errorText(r));
  const Scene& s = r.value();
  std::vector<int> shaded;
  for (const Draw& d : s.draws) shaded.push_back(d.node);
  std::sort(shaded.begin(), shaded.end());
  CHECK(shaded == std::vector<int>{0, 6});
  REQUIRE(s.masks.size() == 3);
  const Mask* door = findMask(s, "door");
  const Mask* group = findMask(s, "group");
  const Mask* window = findMask(s, "window");
  REQUIRE(door);
  REQUIRE(group);
  REQUIRE(window);
  CHECK(near(door->triangles[0], glm::vec3(3, 0, 0)));
  REQUIRE(group->parts.size() == 1);
  CHECK(group->parts[0].node == 3);
  CHECK(near(group->triangles[1], glm::vec3(2, 0, 0)));  // the parent's scale applies
  CHECK(window->parts.size() == 2);
  CHECK(window->triangles.size() == 6);
}

TEST_CASE("masks: an animated mask follows its node") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  g["nodes"] = {{{"mesh", 0}}, {{"mesh", 0}, {"extras", {{"fx_mask", "moving"}}}}};
  g["scenes"][0]["nodes"] = {0, 1};
  const int t = b.add(std::vector<float>{0, 1});
  const int v = b.add(std::vector<float>{0, 0, 0, 10, 0, 0});
  g["accessors"].push_back(
      {{"bufferView", t}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"}});
  g["accessors"].push_back(
      {{"bufferView", v}, {"componentType", 5126}, {"count", 2}, {"type", "VEC3"}});
  g["animations"] = {
      {{"samplers", {{{"input", 1}, {"output", 2}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}}}}}};
  auto r = loadGltf(writeGltf(scratchDir("mask3"), "mask3.gltf", g, b));
  REQUIRE_MESSAGE(r.ok(), errorText(r));
  const Scene& s = r.value();
  REQUIRE(s.masks.size() == 1);
  const std::vector<glm::vec3> at = maskTriangles(s, s.masks[0], evaluate(s, 0.5));
  REQUIRE(at.size() == 3);
  CHECK(near(at[0], glm::vec3(5, 0, 0)));
  CHECK(near(s.masks[0].triangles[0], glm::vec3(0, 0, 0)));
}

TEST_CASE("masks: the default scene's four openings") {
  const std::string path = std::string(FXGRAPH_SOURCE_DIR) + "/assets/scenes/default.gltf";
  if (!std::filesystem::exists(path)) {
    MESSAGE("skipped: " << path << " is not there yet");
    return;
  }
  auto r = loadGltf(path);
  REQUIRE_MESSAGE(r.ok(), errorText(r));
  const Scene& s = r.value();
  for (const char* name : {"window", "circle", "triangle", "lshape"}) {
    CAPTURE(name);
    const Mask* m = findMask(s, name);
    REQUIRE(m);
    CHECK(!m->triangles.empty());
    for (const Mask::Part& p : m->parts)
      for (const Draw& d : s.draws) CHECK(d.node != p.node);
  }
  CHECK(!s.draws.empty());
}
