// Animation and skinning on the CPU: BoxAnimated's keyframes, SimpleSkin's joint matrices, each
// interpolation mode against hand-computed values, looping, and which animations play.
#include "engine/scene/animation_sample.h"
#include "tests/scene/scene_test_util.h"

using namespace fx;
using namespace fx::scene;
using namespace fx::scene::test;

namespace {

glm::vec3 translationOf(const glm::mat4& m) { return glm::vec3(m[3]); }

AnimSampler sampler(Interpolation i, std::vector<float> times, std::vector<glm::vec4> values) {
  AnimSampler s;
  s.interpolation = i;
  s.times = std::move(times);
  s.values = std::move(values);
  return s;
}

glm::vec4 axisAngle(glm::vec3 axis, float angle) {  // quaternion as x, y, z, w
  return glm::vec4(std::sin(angle / 2) * glm::normalize(axis), std::cos(angle / 2));
}

}  // namespace

TEST_CASE("animation: BoxAnimated moves its outer node along the file's keyframes") {
  if (!haveSamples()) return;
  const Scene s = requireSample("BoxAnimated/BoxAnimated.gltf");
  REQUIRE(s.animations.size() == 1);
  CHECK(s.animations[0].duration == doctest::Approx(3.708329916));
  // Keys of the translation of node 0 (accessors 8 and 9): t = 0, 1.25, 2.5, 3.7083 with
  // y = 0, 2.52, 2.52, 0.
  CHECK(near(translationOf(evaluate(s, 0.0).world[0]), glm::vec3(0.0f)));
  CHECK(near(translationOf(evaluate(s, 1.25).world[0]), glm::vec3(0, 2.52f, 0)));
  CHECK(near(translationOf(evaluate(s, 0.625).world[0]), glm::vec3(0, 1.26f, 0)));  // halfway
  const float u = (3.0f - 2.5f) / (3.708329916f - 2.5f);
  CHECK(near(translationOf(evaluate(s, 3.0).world[0]), glm::vec3(0, 2.52f * (1 - u), 0)));
  // The child box (node 3) rides along, the inner box (node 2) under node 1 too.
  CHECK(near(translationOf(evaluate(s, 1.25).world[2]), glm::vec3(0, 2.52f, 0)));

  // Rotation of node 2 (accessors 6 and 7): from identity at 1.25 s to 180 degrees about x at
  // 2.5 s; halfway it is 90 degrees, so the box's +y points along +z (or -z: the shorter arc is
  // through w < 0 here, which is the same rotation as +90).
  const glm::mat4 mid = evaluate(s, 1.875).world[2];
  const glm::vec3 y = glm::normalize(glm::vec3(mid * glm::vec4(0, 1, 0, 0)));
  CHECK(std::fabs(y.y) < 1e-5f);
  CHECK(std::fabs(std::fabs(y.z) - 1.0f) < 1e-5f);
  // Before its first key (t = 1.25) the rotation holds the first value: identity.
  CHECK(near(glm::mat3(evaluate(s, 0.5).world[2]), glm::mat3(1.0f)));

  // Looping over the duration; a negative time (t - dt at t = 0) wraps to the end.
  const double d = s.animations[0].duration;
  CHECK(near(evaluate(s, d + 0.625).world[0], evaluate(s, 0.625).world[0], 1e-4f));
  CHECK(near(evaluate(s, -0.1).world[0], evaluate(s, d - 0.1).world[0], 1e-4f));
  // Not looping: clamped to the last key.
  CHECK(near(translationOf(evaluate(s, 10.0, {-1, false}).world[0]), glm::vec3(0.0f)));
  CHECK(near(translationOf(evaluate(s, 1.25, {0, false}).world[0]), glm::vec3(0, 2.52f, 0)));
  // An animation index that does not exist plays nothing: the rest pose.
  CHECK(near(translationOf(evaluate(s, 1.25, {5, true}).world[0]), glm::vec3(0.0f)));
}

TEST_CASE("animation: SimpleSkin's joint matrices are identity in the bind pose and move") {
  if (!haveSamples()) return;
  const Scene s = requireSample("SimpleSkin/SimpleSkin.gltf");
  REQUIRE(s.skins.size() == 1);
  const Skin& skin = s.skins[0];
  REQUIRE(skin.joints == std::vector<int>{1, 2});
  REQUIRE(s.draws.size() == 1);
  CHECK(s.draws[0].skin == 0);

  // At t = 0 the animation's rotation is identity: the bind pose. Then every joint matrix
  // world(joint) * inverseBind is the identity, and skinned positions equal the mesh's.
  const FrameTransforms rest = evaluate(s, 0.0);
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    CHECK(near(rest.joints[0][j], glm::mat4(1.0f)));
    CHECK(near(skin.inverseBindMatrices[j] * rest.world[size_t(skin.joints[j])], glm::mat4(1.0f)));
  }
  const Primitive& prim = s.meshes[0].primitives[0];
  const std::vector<glm::vec3> bind = worldPositions(s.draws[0], prim, rest);
  for (size_t i = 0; i < bind.size(); ++i) CHECK(near(bind[i], prim.positions[i]));

  // At t = 1 s joint 2 (node 2) is turned 90 degrees about z around its origin (0, 1, 0).
  const FrameTransforms f = evaluate(s, 1.0);
  CHECK(near(f.joints[0][0], glm::mat4(1.0f)));
  CHECK_FALSE(near(f.joints[0][1], glm::mat4(1.0f), 1e-2f));
  CHECK(near(glm::vec3(f.joints[0][1] * glm::vec4(0, 2, 0, 1)), glm::vec3(-1, 1, 0), 2e-3f));
  // The file has no normals, so the loader unwelded the vertices for flat normals: find them
  // by position. (-0.5, 2, 0) is bound to joint 1 only: it swings to (-1, 0.5, 0);
  // (-0.5, 1, 0) is half on each joint.
  const std::vector<glm::vec3> moved = worldPositions(s.draws[0], prim, f);
  const glm::vec3 half = 0.5f * glm::vec3(-0.5f, 1, 0) + 0.5f * glm::vec3(0, 0.5f, 0);
  size_t top = 0, middle = 0;
  for (size_t i = 0; i < prim.positions.size(); ++i) {
    if (near(prim.positions[i], glm::vec3(-0.5f, 2, 0))) {
      CHECK(near(moved[i], glm::vec3(-1.0f, 0.5f, 0.0f), 2e-3f));
      ++top;
    }
    if (near(prim.positions[i], glm::vec3(-0.5f, 1, 0))) {
      CHECK(near(moved[i], half, 2e-3f));
      ++middle;
    }
  }
  CHECK(top > 0);
  CHECK(middle > 0);
  // The previous frame for velocity is just another evaluation.
  CHECK_FALSE(near(evaluate(s, 1.0 - 1.0 / 60).joints[0][1], f.joints[0][1], 1e-4f));
}

TEST_CASE("animation: STEP holds the earlier key") {
  const AnimSampler s =
      sampler(Interpolation::step, {0, 1, 2},
              {glm::vec4(1, 0, 0, 0), glm::vec4(2, 0, 0, 0), glm::vec4(3, 0, 0, 0)});
  CHECK(sampleAt(s, false, -1.0f).x == 1.0f);
  CHECK(sampleAt(s, false, 0.99f).x == 1.0f);
  CHECK(sampleAt(s, false, 1.0f).x == 2.0f);
  CHECK(sampleAt(s, false, 1.5f).x == 2.0f);
  CHECK(sampleAt(s, false, 5.0f).x == 3.0f);
}

TEST_CASE("animation: LINEAR lerps vectors and slerps rotations along the shorter arc") {
  const AnimSampler v =
      sampler(Interpolation::linear, {1, 3}, {glm::vec4(0, 0, 0, 0), glm::vec4(4, -2, 8, 0)});
  CHECK(glm::vec3(sampleAt(v, false, 1.5f)) == glm::vec3(1, -0.5f, 2));
  const glm::vec4 q0(0, 0, 0, 1), q90 = axisAngle({0, 1, 0}, glm::radians(90.0f));
  const glm::vec4 q45 = axisAngle({0, 1, 0}, glm::radians(45.0f));
  const AnimSampler r = sampler(Interpolation::linear, {0, 1}, {q0, q90});
  CHECK(glm::length(sampleAt(r, true, 0.5f) - q45) < 1e-5f);
  // -q90 is the same rotation; the shorter arc still passes through 45 degrees (up to sign).
  const AnimSampler flipped = sampler(Interpolation::linear, {0, 1}, {q0, -q90});
  const glm::vec4 mid = sampleAt(flipped, true, 0.5f);
  CHECK(std::fabs(std::fabs(glm::dot(mid, q45)) - 1.0f) < 1e-5f);
  // A quarter of the way: 22.5 degrees, not a normalised lerp.
  CHECK(glm::length(sampleAt(r, true, 0.25f) - axisAngle({0, 1, 0}, glm::radians(22.5f))) < 1e-5f);
}

TEST_CASE("animation: CUBICSPLINE is the spec's Hermite form with interval-scaled tangents") {
  // Keys at t = 0 and 2: value 0 with out-tangent 3, value 1 with in-tangent 0.5 (per second).
  // Per key the values are in-tangent, value, out-tangent.
  const AnimSampler s = sampler(Interpolation::cubicspline, {0, 2},
                                {glm::vec4(9), glm::vec4(0), glm::vec4(3, 0, 0, 0),
                                 glm::vec4(0.5f, 0, 0, 0), glm::vec4(1, 0, 0, 0), glm::vec4(9)});
  // u = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125; m0 = 2 * 3, m1 = 2 * 0.5.
  CHECK(sampleAt(s, false, 1.0f).x == doctest::Approx(0.125 * 6 + 0.5 - 0.125 * 1));
  // u = 0.25: h10 = 0.140625, h01 = 0.15625, h11 = -0.046875.
  CHECK(sampleAt(s, false, 0.5f).x == doctest::Approx(0.140625 * 6 + 0.15625 - 0.046875));
  // The ends are the key values, not the tangents.
  CHECK(sampleAt(s, false, 0.0f).x == 0.0f);
  CHECK(sampleAt(s, false, 2.0f).x == 1.0f);
  CHECK(sampleAt(s, false, 7.0f).x == 1.0f);
  // Rotations come out normalised.
  const glm::vec4 q90 = axisAngle({0, 0, 1}, glm::radians(90.0f));
  const AnimSampler r = sampler(Interpolation::cubicspline, {0, 1},
                                {glm::vec4(0), glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 1, 0),
                                 glm::vec4(0, 0, 1, 0), q90, glm::vec4(0)});
  CHECK(glm::length(sampleAt(r, true, 0.3f)) == doctest::Approx(1.0));
}

TEST_CASE("animation: a file's STEP and CUBICSPLINE channels, and the earlier animation wins") {
  BufferBuilder b;
  nlohmann::json g = triangleGltf(b);
  g["nodes"] = {{{"mesh", 0}}, {{"mesh", 0}, {"translation", {5, 0, 0}}}};
  g["scenes"][0]["nodes"] = {0, 1};
  auto accessor = [&](const std::vector<float>& v, const char* type, int count) {
    g["accessors"].push_back(
        {{"bufferView", b.add(v)}, {"componentType", 5126}, {"count", count}, {"type", type}});
    return int(g["accessors"].size()) - 1;
  };
  const int times = accessor({0, 2}, "SCALAR", 2);
  const int stepValues = accessor({0, 0, 0, 0, 7, 0}, "VEC3", 2);
  // CUBICSPLINE: in, value, out per key.
  const int cubicValues = accessor({0, 0, 0, 0, 0, 0, 3, 0, 0,  //
                                    0.5f, 0, 0, 1, 0, 0, 0, 0, 0},
                                   "VEC3", 6);
  const int other = accessor({0, 0, 0, 0, 0, -4}, "VEC3", 2);
  g["animations"] = {
      {{"name", "cubic"},
       {"samplers",
        {{{"input", times}, {"output", cubicValues}, {"interpolation", "CUBICSPLINE"}}}},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}},
      {{"name", "step"},
       {"channels",
        {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
         {{"sampler", 1}, {"target", {{"node", 1}, {"path", "translation"}}}}}},
       {"samplers",
        {{{"input", times}, {"output", stepValues}, {"interpolation", "STEP"}},
         {{"input", times}, {"output", other}}}}},
  };
  auto r = loadGltf(writeGltf(scratchDir("anim"), "anim.gltf", g, b));
  REQUIRE_MESSAGE(r.ok(), errorText(r));
  const Scene& s = r.value();
  REQUIRE(s.animations.size() == 2);
  CHECK(s.animations[0].samplers[0].interpolation == Interpolation::cubicspline);
  CHECK(s.animations[1].samplers[0].interpolation == Interpolation::step);

  // All animations play: node 0 follows "cubic" (the earlier one wins over "step"), node 1
  // follows "step"'s second (LINEAR) sampler.
  CHECK(evaluate(s, 1.0).world[0][3].x == doctest::Approx(0.125 * 6 + 0.5 - 0.125 * 1));
  CHECK(near(translationOf(evaluate(s, 1.0).world[1]), glm::vec3(0, 0, -2)));
  // Playing "step" alone: node 0 holds key 0 until t = 2 (the loop wraps at 2 to key 0 again).
  CHECK(evaluate(s, 1.9, {1, true}).world[0][3].y == 0.0f);
  CHECK(evaluate(s, 2.0, {1, false}).world[0][3].y == 7.0f);
  CHECK(evaluate(s, 2.0, {1, true}).world[0][3].y == 0.0f);
}
