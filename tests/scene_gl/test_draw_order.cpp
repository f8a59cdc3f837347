// The scene pass draws opaque surfaces front to back (engine/gl/scene/scene_render_frame.cpp), so
// that the depth test rejects hidden fragments before they are shaded. Two quads face the camera:
// a far one that covers the view and a small near one. Whichever the file lists first, the
// samples that pass the depth test are one per pixel; drawn in the file's order, the far quad
// first, the near quad's pixels would pass twice.
#include <glad/gl.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/scene/scene_test_util.h"
#include "tests/scene_gl/scene_gl_util.h"

namespace {

constexpr int kOrderW = 64, kOrderH = 32;

// A quad of half-size `s` at depth `z`, facing +z, as mesh `mesh` of `g`.
void addQuad(nlohmann::json& g, fx::scene::test::BufferBuilder& b, float z, float s) {
  const std::vector<float> pos = {-s, -s, z, s, -s, z, s, s, z, -s, s, z};
  const std::vector<float> nrm = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const std::vector<uint32_t> idx = {0, 1, 2, 0, 2, 3};
  const int first = int(g["accessors"].size());
  g["accessors"].push_back({{"bufferView", b.add(pos)},
                            {"componentType", 5126},
                            {"count", 4},
                            {"type", "VEC3"},
                            {"min", {-s, -s, z}},
                            {"max", {s, s, z}}});
  g["accessors"].push_back(
      {{"bufferView", b.add(nrm)}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
  g["accessors"].push_back(
      {{"bufferView", b.add(idx)}, {"componentType", 5125}, {"count", 6}, {"type", "SCALAR"}});
  g["meshes"].push_back(
      {{"primitives",
        {{{"attributes", {{"POSITION", first}, {"NORMAL", first + 1}}}, {"indices", first + 2}}}}});
}

// The two quads and a camera at z = 3; `nearFirst` lists the near quad's node first.
std::string quadsScene(bool nearFirst) {
  fx::scene::test::BufferBuilder b;
  nlohmann::json g = {{"asset", {{"version", "2.0"}}},
                      {"scene", 0},
                      {"accessors", nlohmann::json::array()},
                      {"meshes", nlohmann::json::array()}};
  addQuad(g, b, -2.0f, 20.0f);  // mesh 0: far, covers the view
  addQuad(g, b, 0.0f, 0.5f);    // mesh 1: near
  g["nodes"] = {{{"mesh", 0}}, {{"mesh", 1}}, {{"camera", 0}, {"translation", {0, 0, 3}}}};
  g["cameras"] = {
      {{"type", "perspective"}, {"perspective", {{"yfov", 0.9}, {"znear", 0.1}, {"zfar", 50}}}}};
  g["scenes"] = {{{"nodes", nearFirst ? nlohmann::json{1, 0, 2} : nlohmann::json{0, 1, 2}}}};
  return fx::scene::test::writeGltf(fx::scene::test::scratchDir("draw_order"),
                                    nearFirst ? "near_first.gltf" : "far_first.gltf", g, b);
}

struct OrderedFrame {
  uint64_t samplesPassed = 0;
  fx::Image color;
};

// One frame of `scene`, counting the samples that pass the depth test in it. The chain has no
// effects, and its present pass is a compute pass, so every sample counted is the scene pass's.
OrderedFrame renderCounted(const std::string& scene) {
  fx::test::glContext();
  fx::gl::SceneChainRenderer r;
  fx::gl::SceneRenderSettings s = fx::test::untimedSettings(kOrderW, kOrderH);
  s.scene = scene;
  const fx::Status st = r.load(fx::test::probeChain({}), s);
  REQUIRE_MESSAGE(st.ok(), fx::errorText(st));
  GLuint query = 0;
  glGenQueries(1, &query);
  glBeginQuery(GL_SAMPLES_PASSED, query);
  r.renderFrame(0.0, 1.0 / 60.0);
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint64 samples = 0;
  glGetQueryObjectui64v(query, GL_QUERY_RESULT, &samples);
  glDeleteQueries(1, &query);
  auto color = r.executor().readImage(fx::graph::kSceneColor);
  REQUIRE(color.ok());
  return {uint64_t(samples), std::move(color.value())};
}

}  // namespace

TEST_CASE("scene_gl: opaque surfaces are drawn front to back, one passing sample per pixel") {
  const OrderedFrame farFirst = renderCounted(quadsScene(false));
  const OrderedFrame nearFirst = renderCounted(quadsScene(true));
  CHECK(farFirst.samplesPassed == uint64_t(kOrderW) * kOrderH);
  CHECK(nearFirst.samplesPassed == farFirst.samplesPassed);
  CHECK(farFirst.color.rgba == nearFirst.color.rgba);
}
