// Several masks in one stencil, the screen bounds that confine masked passes, chain-declared
// masks and area entries, on the default scene at 640x360 (mask_test_util.h).
#include "engine/effect/program_structure.h"
#include "engine/effect/region_bounds.h"
#include "tests/scene_gl/mask_test_util.h"

using namespace fx::test::masks;

namespace {

// The bounding box (GL pixels, y up) of the flagged pixels of a top-row-first flag image.
fx::PixelRect flaggedBounds(const std::vector<bool>& flags) {
  fx::PixelRect r{kMaskW, kMaskH, 0, 0};
  for (int y = 0; y < kMaskH; ++y)
    for (int x = 0; x < kMaskW; ++x)
      if (flags[size_t(kMaskH - 1 - y) * kMaskW + size_t(x)])
        r = {std::min(r.x0, x), std::min(r.y0, y), std::max(r.x1, x + 1), std::max(r.y1, y + 1)};
  return r;
}

const fx::effect::ExpandedChain::Region& region(Run& run, size_t i) {
  return run.r.chain().chain().regions.at(i);
}

}  // namespace

TEST_CASE("scene_gl: three masks in one stencil carry three different effects") {
  auto masked = render("mask_three", R"({"effect": "negative", "mask": "window"},
    {"effect": "negative", "params": {"amount": 0.5}, "mask": "circle"},
    {"effect": "negative", "params": {"amount": 0.25}, "mask": "lshape"})");
  const fx::graph::Plan& plan = masked->r.plan();
  int maskPasses = 0;
  for (const fx::graph::PlanPass& p : plan.passes)
    maskPasses += p.kind == fx::graph::PassKind::mask;
  CHECK(maskPasses == 1);
  const char* masks[3] = {"window", "circle", "lshape"};
  const float planes[3] = {-5.5f, -11.0f, -11.0f};
  const char* amounts[3] = {"1", "0.5", "0.25"};
  std::vector<bool> anyMask(size_t(kMaskW) * kMaskH, false);
  for (int m = 0; m < 3; ++m) {
    CHECK(region(*masked, size_t(m)).stencil == m + 1);
    auto full =
        render(std::string("full_negative_") + std::to_string(m),
               std::string(R"({"effect": "negative", "params": {"amount": )") + amounts[m] + "}}");
    const std::vector<bool> ref = visibleMask(*masked, masks[m], planes[m]);
    size_t expected = 0, wrong = 0;
    for (size_t px = 0; px < ref.size(); ++px) {
      if (!ref[px]) continue;
      anyMask[px] = true;
      ++expected;
      wrong += !samePixel(masked->out, full->out, px);
    }
    MESSAGE(std::string(masks[m]) << ": " << expected << " pixels, " << wrong
                                  << " not its effect's");
    CHECK(expected > 500);
    CHECK(wrong <= kEdgeTolerance);
  }
  size_t outside = 0;
  for (size_t px = 0; px < anyMask.size(); ++px)
    outside += !anyMask[px] && !samePixel(masked->out, masked->color, px);
  CHECK(outside <= kEdgeTolerance);
}

TEST_CASE("scene_gl: a masked blur runs inside the mask's bounds grown by its footprint") {
  auto masked = render("mask_blur_bounds",
                       R"({"effect": "gaussian_blur", "params": {"sigma": 3}, "mask": "window"})");
  const fx::PixelRect rect = masked->r.executor().regionRects().at(0);
  // The window is in plain view: its bounds are its visible pixels' bounds, give or take the
  // pixels whose centres the polygon's edges just miss.
  const fx::PixelRect visible = flaggedBounds(visibleMask(*masked, "window", -5.5f));
  MESSAGE("bounds " << rect.x0 << "," << rect.y0 << ".." << rect.x1 << "," << rect.y1
                    << ", visible " << visible.x0 << "," << visible.y0 << ".." << visible.x1 << ","
                    << visible.y1);
  CHECK(rect.x0 <= visible.x0);
  CHECK(rect.y0 <= visible.y0);
  CHECK(rect.x1 >= visible.x1);
  CHECK(rect.y1 >= visible.y1);
  CHECK(visible.x0 - rect.x0 <= 1);
  CHECK(visible.y0 - rect.y0 <= 1);
  CHECK(rect.x1 - visible.x1 <= 1);
  CHECK(rect.y1 - visible.y1 <= 1);
  // gaussian_blur's footprint 5 + 4 sigma = 17 pixels around it for both blur passes, the rectangle
  // itself for the composite; the plan shows the same.
  fx::graph::Plan plan = masked->r.plan();
  fx::effect::annotateBounds(plan, masked->r.chain().chain(), masked->r.executor().regionRects());
  const fx::PixelRect grown = fx::growRect(rect, 17, kMaskW, kMaskH);
  for (const char* pass : {"gaussian_blur/h", "gaussian_blur/v"}) {
    const fx::graph::PlanPass& p = plan.passes.at(size_t(plan.findPass(pass)));
    REQUIRE(p.bounds);
    CHECK(*p.bounds == grown);
  }
  const fx::graph::PlanPass& comp =
      plan.passes.at(size_t(plan.findPass("gaussian_blur/composite")));
  REQUIRE(comp.bounds);
  CHECK(*comp.bounds == rect);
  CHECK(grown.width() * grown.height() < kMaskW * kMaskH / 10);
}

TEST_CASE("scene_gl: a mask declared in the chain changes exactly its projected polygon") {
  // An L-shaped patch just above the floor, in front of the partition wall.
  const std::vector<glm::vec3> corners = {{-1.5f, 0.01f, -2.0f}, {0.5f, 0.01f, -2.0f},
                                          {0.5f, 0.01f, -2.5f},  {-1.0f, 0.01f, -2.5f},
                                          {-1.0f, 0.01f, -4.0f}, {-1.5f, 0.01f, -4.0f}};
  std::string polygon;
  for (const glm::vec3& c : corners)
    polygon += std::string(polygon.empty() ? "" : ", ") + "[" + std::to_string(c.x) + ", " +
               std::to_string(c.y) + ", " + std::to_string(c.z) + "]";
  auto masked = renderWithMasks("mask_chain", R"({"effect": "negative", "mask": "patch"})",
                                R"({"patch": {"polygons": [[)" + polygon + "]]}}");
  auto full = render("full_negative", R"({"effect": "negative"})");
  // Ear clipping of the L into 4 triangles, as the reference's own fan would get it wrong.
  std::vector<float> xyz;
  std::vector<fx::Vec3f> points;
  for (const glm::vec3& c : corners) points.push_back({c.x, c.y, c.z});
  REQUIRE(fx::triangulatePolygon(points, &xyz));
  std::vector<glm::vec3> tris;
  for (size_t i = 0; i + 2 < xyz.size(); i += 3) tris.push_back({xyz[i], xyz[i + 1], xyz[i + 2]});
  size_t hidden = 0;
  const std::vector<bool> ref = projectedMask(
      *masked, tris, [](const glm::vec3& w) { return w.y <= 0.011f; }, &hidden);
  const Counts c = compare(*masked, masked->color, full->out, ref);
  MESSAGE("patch: " << c.changed << " changed, " << c.expected << " in the CPU reference ("
                    << hidden << " hidden), " << c.mismatched << " differ");
  checkMasked(c, 1000);
}

TEST_CASE("scene_gl: an area entry changes exactly the screen rectangle of its world box") {
  auto masked = render("area_negative",
                       R"({"effect": "negative", "area": {"center": [0, 1.5, -8], "size": 1}})");
  auto full = render("full_negative", R"({"effect": "negative"})");
  // The expected rectangle, from the box's 8 corners (all in front of the camera).
  const fx::gl::SceneView view =
      masked->r.sceneRenderer()->view(0.0, float(kMaskW) / float(kMaskH));
  float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 p(k & 1 ? 0.5f : -0.5f, 1.5f + (k & 2 ? 0.5f : -0.5f),
                      -8.0f + (k & 4 ? 0.5f : -0.5f));
    const glm::vec4 c = view.viewProj * glm::vec4(p, 1.0f);
    REQUIRE(c.w > 0);
    const float sx = (c.x / c.w * 0.5f + 0.5f) * kMaskW, sy = (c.y / c.w * 0.5f + 0.5f) * kMaskH;
    x0 = std::min(x0, sx), x1 = std::max(x1, sx), y0 = std::min(y0, sy), y1 = std::max(y1, sy);
  }
  const fx::PixelRect expect{int(std::floor(x0)), int(std::floor(y0)), int(std::ceil(x1)),
                             int(std::ceil(y1))};
  CHECK(masked->r.executor().regionRects().at(0) == expect);
  std::vector<bool> ref(size_t(kMaskW) * kMaskH, false);
  for (int y = expect.y0; y < expect.y1; ++y)
    for (int x = expect.x0; x < expect.x1; ++x)
      ref[size_t(kMaskH - 1 - y) * kMaskW + size_t(x)] = true;
  const Counts c = compare(*masked, masked->color, full->out, ref);
  MESSAGE("area: " << expect.width() << "x" << expect.height() << " at " << expect.x0 << ","
                   << expect.y0 << ", " << c.changed << " changed");
  checkMasked(c, 400, 0);
}

TEST_CASE("scene_gl: an area behind the camera changes nothing") {
  auto masked = render("area_behind",
                       R"({"effect": "negative", "area": {"center": [0, 1.5, 30], "size": 1}})");
  CHECK(masked->r.executor().regionRects().at(0).empty());
  size_t changed = 0;
  for (size_t px = 0; px < size_t(kMaskW) * kMaskH; ++px)
    changed += !samePixel(masked->out, masked->color, px);
  CHECK(changed == 0);
}

TEST_CASE("scene_gl: a composite converts an rgba8 previous value exactly") {
  // tonemap writes rgba8 and the composite rgba16f: its compute copy converts every value.
  auto masked = render("mask_after_tonemap",
                       R"({"effect": "tonemap"}, {"effect": "negative", "mask": "window"})");
  // negative at amount 0 is an exact copy, so `before` quantises tonemap's result to rgba8 too.
  auto before = render("tonemap_only",
                       R"({"effect": "tonemap"}, {"effect": "negative", "params": {"amount": 0}})");
  auto full = render("tonemap_negative", R"({"effect": "tonemap"}, {"effect": "negative"})");
  const Counts c = compare(*masked, before->out, full->out, visibleMask(*masked, "window", -5.5f));
  checkMasked(c, 3800);
}

TEST_CASE("scene_gl: moving an area is a uniform update: the next frame uses the new box") {
  auto run = render("area_move_a",
                    R"({"effect": "negative", "area": {"center": [0, 1.5, -8], "size": 1}})");
  const fx::PixelRect before = run->r.executor().regionRects().at(0);
  const std::string moved = fx::test::writeScratch(
      "area_move_a.json",  // the same file, edited
      R"({"output_format": "rgba16f", "effects": [{"effect": "negative", "area": {"center": [1, 1.5, -8], "size": 2}}]})");
  fx::gl::RenderSettings settings;
  settings.scene = run->r.sceneRenderer();
  auto chain = fx::gl::ChainRenderer::expand(fx::effect::ChainSource::file(moved), settings);
  REQUIRE(chain.ok());
  REQUIRE(fx::effect::sameStructure(run->r.chain().chain(), chain.value()));
  const uint64_t compiles = run->r.executor().stats().programCompiles;
  run->r.chain().updateUniforms(std::move(chain.value()));
  run->r.renderFrame(0.0, 1.0 / 60.0);
  const fx::PixelRect after = run->r.executor().regionRects().at(0);
  CHECK(run->r.executor().stats().programCompiles == compiles);
  CHECK(after != before);
  CHECK(after.width() > before.width());
  CHECK(after.x0 > before.x0);
}

TEST_CASE("scene_gl: effects stack inside one mask, and one effect is full screen and masked") {
  // A masked chain renders scene.depth, which the reference needs.
  const std::vector<bool> window = visibleMask(
      *render("stack_ref", R"({"effect": "negative", "mask": "window"})"), "window", -5.5f);
  auto check = [&](const std::string& name, const std::string& masked, const std::string& inside,
                   const std::string& outside) {
    auto m = render(name, masked);
    auto in = render(name + "_in", inside);
    auto out = render(name + "_out", outside);
    size_t wrongIn = 0, wrongOut = 0, count = 0;
    for (size_t px = 0; px < window.size(); ++px) {
      count += window[px];
      (window[px] ? wrongIn : wrongOut) += !samePixel(m->out, window[px] ? in->out : out->out, px);
    }
    MESSAGE(name << ": " << count << " inside, " << wrongIn << " and " << wrongOut << " differ");
    CHECK(count > 3800);
    CHECK(wrongIn <= kEdgeTolerance);
    CHECK(wrongOut <= kEdgeTolerance);
  };
  // A blur then a negative, both in the window: inside is negative(blur(scene)).
  check(
      "stack",
      R"({"effect": "gaussian_blur", "mask": "window"}, {"effect": "negative", "mask": "window"})",
      R"({"effect": "gaussian_blur"}, {"effect": "negative"})",
      R"({"effect": "negative", "params": {"amount": 0}})");
  // A negative everywhere, then again in the window only.
  check("twice", R"({"effect": "negative"}, {"effect": "negative", "mask": "window"})",
        R"({"effect": "negative"}, {"effect": "negative"})", R"({"effect": "negative"})");
}
