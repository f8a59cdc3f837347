// Shared by the mask and region tests: render chain entries on the default scene at 640x360,
// t = 0, and compare the result pixel by pixel with CPU references of the masks.
#pragma once

#include <glm/gtc/type_ptr.hpp>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/image.h"
#include "engine/core/polygon.h"
#include "tests/scene_gl/scene_gl_util.h"

namespace fx::test::masks {

constexpr int kMaskW = 640, kMaskH = 360;

struct Run {
  fx::gl::SceneChainRenderer r;
  fx::Image out, color, depth;
};

// Renders `effects` (chain JSON members) on the default scene at t = 0, with the chain's
// "masks" object `masks` when not empty.
inline std::unique_ptr<Run> renderWithMasks(const std::string& name, const std::string& effects,
                                            const std::string& masks) {
  fx::test::glContext();
  auto run = std::make_unique<Run>();
  const std::string chain = fx::test::writeScratch(
      name + ".json", "{\"output_format\": \"rgba16f\", " +
                          (masks.empty() ? "" : "\"masks\": " + masks + ", ") + "\"effects\": [" +
                          effects + "]}");
  fx::gl::SceneRenderSettings s = fx::test::untimedSettings(kMaskW, kMaskH);
  // A masked entry is a fusion barrier (engine/effect/chain_fuse.h): the full-screen references
  // that masked renders are compared with bit for bit run unfused too, rounding alike.
  s.render.expand.fuse = false;
  s.scene = fx::test::defaultScene();
  const fx::Status st = run->r.load(chain, s);
  REQUIRE_MESSAGE(st.ok(), (st.ok() ? "" : st.error().str()));
  run->r.renderFrame(0.0, 1.0 / 60.0);
  fx::gl::Executor& ex = run->r.executor();
  run->out = ex.readImage(fx::graph::kOutput).value();
  run->color = ex.readImage(fx::graph::kSceneColor).value();
  if (ex.plan().findResource(fx::graph::kSceneDepth) >= 0)
    run->depth = ex.readImage(fx::graph::kSceneDepth).value();
  return run;
}

inline std::unique_ptr<Run> render(const std::string& name, const std::string& effects) {
  return renderWithMasks(name, effects, "");
}

inline bool samePixel(const fx::Image& a, const fx::Image& b, size_t px) {
  for (size_t c = 0; c < 4; ++c)
    if (a.rgba[px * 4 + c] != b.rgba[px * 4 + c]) return false;
  return true;
}

// CPU reference, one flag per pixel (top row first): the pixel centre lies inside one of the
// projected world-space `triangles`, and `visible` accepts the scene surface's world position
// there (occlusion: is that surface at or behind the mask?). Counts the rejected ones in *hidden.
template <class Visible>
std::vector<bool> projectedMask(Run& run, const std::vector<glm::vec3>& triangles, Visible visible,
                                size_t* hidden = nullptr) {
  const fx::gl::SceneView view = run.r.sceneRenderer()->view(0.0, float(kMaskW) / float(kMaskH));
  const glm::mat4 inv = glm::inverse(view.viewProj);
  std::vector<glm::vec2> tri;
  for (const glm::vec3& v : triangles) {
    const glm::vec4 c = view.viewProj * glm::vec4(v, 1.0f);
    tri.push_back({(c.x / c.w * 0.5f + 0.5f) * kMaskW, (c.y / c.w * 0.5f + 0.5f) * kMaskH});
  }
  REQUIRE(!tri.empty());
  REQUIRE_MESSAGE(!run.depth.rgba.empty(), "the reference needs a chain that renders scene.depth");
  auto edge = [](glm::vec2 a, glm::vec2 b, glm::vec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
  };
  std::vector<bool> in(size_t(kMaskW) * kMaskH, false);
  for (int y = 0; y < kMaskH; ++y)
    for (int x = 0; x < kMaskW; ++x) {
      const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
      bool inside = false;
      for (size_t t = 0; t + 2 < tri.size() && !inside; t += 3) {
        const float e0 = edge(tri[t], tri[t + 1], p), e1 = edge(tri[t + 1], tri[t + 2], p),
                    e2 = edge(tri[t + 2], tri[t], p);
        inside = (e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0);
      }
      const size_t px = size_t(kMaskH - 1 - y) * kMaskW + size_t(x);
      if (!inside) continue;
      const float d = run.depth.rgba[px * 4];
      const glm::vec4 w =
          inv * glm::vec4(p.x / kMaskW * 2 - 1, p.y / kMaskH * 2 - 1, d * 2 - 1, 1.0f);
      in[px] = visible(glm::vec3(w) / w.w);
      if (hidden && !in[px]) ++*hidden;
    }
  return in;
}

// The same for a scene mask on a wall facing +z (towards the camera) at z = planeZ.
inline std::vector<bool> visibleMask(Run& run, const std::string& mask, float planeZ,
                                     size_t* hidden = nullptr) {
  std::vector<glm::vec3> triangles;
  for (const fx::scene::Mask& m : run.r.scene()->masks)
    if (m.name == mask) triangles.insert(triangles.end(), m.triangles.begin(), m.triangles.end());
  return projectedMask(
      run, triangles, [&](const glm::vec3& w) { return w.z <= planeZ + 1e-3f; }, hidden);
}

struct Counts {
  size_t changed = 0, expected = 0;
  size_t mismatched = 0;   // inside the reference but not the full effect's, or outside but changed
  size_t wrongInside = 0;  // changed, but not to the full effect's value
};

// `masked` against the unmasked chain value (`before`) and the full-screen effect (`full`).
inline Counts compare(const Run& masked, const fx::Image& before, const fx::Image& full,
                      const std::vector<bool>& expected) {
  Counts c;
  for (size_t px = 0; px < expected.size(); ++px) {
    const bool changed = !samePixel(masked.out, before, px);
    c.changed += changed;
    c.expected += expected[px];
    c.mismatched +=
        expected[px] ? !samePixel(masked.out, full, px) : !samePixel(masked.out, before, px);
    if (changed && !samePixel(masked.out, full, px)) ++c.wrongInside;
  }
  return c;
}

// Pixels whose CPU classification may differ from GL's rasterisation rules (pixel centres on
// an edge) or from the depth comparison at the pillar's silhouette.
constexpr size_t kEdgeTolerance = 8;

// The masked result matches: at least `minExpected` pixels in the reference, at most
// `tolerance` classified differently, and every changed pixel the full effect's.
inline void checkMasked(const Counts& c, size_t minExpected, size_t tolerance = kEdgeTolerance) {
  CHECK(c.expected > minExpected);
  CHECK(c.mismatched <= tolerance);
  CHECK(c.wrongInside == 0);
}

}  // namespace fx::test::masks
