// Shared-memory tiling (engine/effect/chain_tile.h) changes where a pass reads its input, never
// what it computes: a tiled pass renders the bits of the same pass run with --no-tile, at odd
// sizes where the last tiles hang over the image edge, down to 1x1, at radius 0 and at the
// largest radius the parameter allows, as the head of a fused run, under forced shapes, and when
// it reads outside the tile it loaded. The fragment mode never tiles; the blur tests compare both
// modes with their references (test_gaussian_blur.cpp, test_box_blur.cpp), the compute one tiled.
#include <cmath>
#include <cstring>

#include "engine/effect/chain_tile.h"
#include "tests/effects/effect_harness.h"
#include "tests/expanded_lookup.h"

namespace {

using fx::effect::ComputeShape;
using fx::effect::ExpandedChain;
using fx::effect::PassMode;

ExpandedChain expandTiling(const std::string& effects, bool tile,
                           std::optional<ComputeShape> shape = {}, bool fp32 = false) {
  fx::effect::ExpandOptions options;
  options.tile = tile;
  options.shape = shape;
  options.fp32 = fp32;
  const std::string text = R"({"effect_path": [")" + fx::test::repoPath("tests/effects") +
                           R"("], "output_format": "rgba32f", "effects": [)" + effects + "]}";
  auto chain = fx::test::chainFromText(text, options);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  return std::move(chain.value());
}

std::string noteOf(const ExpandedChain& chain, const std::string& pass) {
  return fx::test::pass(chain, pass).tileNote;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

fx::Image renderTiling(const ExpandedChain& chain, const fx::Image& input) {
  auto r = fx::test::renderChain(chain, input, PassMode::compute);
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  return r->output;
}

// Bit-equal, with any NaN equal to any NaN (their payloads are not part of a result).
bool sameBitsOrBothNaN(const fx::Image& a, const fx::Image& b) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size()) return false;
  for (size_t i = 0; i < a.rgba.size(); ++i)
    if (!(std::isnan(a.rgba[i]) && std::isnan(b.rgba[i])) &&
        std::memcmp(&a.rgba[i], &b.rgba[i], sizeof(float)) != 0)
      return false;
  return true;
}

// Renders `effects` tiled and untiled over `input` and checks the bits agree and that `pass`
// really ran tiled.
void checkTiledMatches(const std::string& effects, const std::string& pass, const fx::Image& input,
                       std::optional<ComputeShape> shape = {}) {
  const ExpandedChain tiled = expandTiling(effects, true, shape);
  REQUIRE_MESSAGE(startsWith(noteOf(tiled, pass), "tiled along"), noteOf(tiled, pass));
  CHECK(sameBitsOrBothNaN(renderTiling(tiled, input),
                          renderTiling(expandTiling(effects, false, shape), input)));
}

const char* kGaussian = R"({"effect": "gaussian_blur", "params": {"sigma": %s}})";

std::string gaussian(const char* sigma) {
  char buf[128];
  std::snprintf(buf, sizeof buf, kGaussian, sigma);
  return buf;
}

std::string box(int radius) {
  return R"({"effect": "box_blur", "params": {"iterations": 2, "radius": )" +
         std::to_string(radius) + "}}";
}

}  // namespace

TEST_CASE("tiling: the plan says which passes run tiled, with what shape, and why others do not") {
  const ExpandedChain g = expandTiling(gaussian("2.0"), true);
  CHECK(noteOf(g, "gaussian_blur/h") ==
        "tiled along x, apron <= 60 px, 32x8x4 groups, 31744 B shared");
  CHECK(noteOf(g, "gaussian_blur/v") ==
        "tiled along y, apron <= 60 px, 16x16 groups, 17408 B shared");
  CHECK(g.programOf(0)->shape == fx::effect::tileShape(true, false));

  const ExpandedChain frag = fx::effect::withMode(g, PassMode::fragment);
  CHECK(noteOf(frag, "gaussian_blur/h") == "not tiled: it runs as a fragment pass");
  CHECK(noteOf(frag, "gaussian_blur/h").find("fragment") != std::string::npos);
  CHECK(startsWith(noteOf(fx::effect::withMode(frag, PassMode::compute), "gaussian_blur/h"),
                   "tiled along x"));
  CHECK(noteOf(expandTiling(gaussian("2.0"), false), "gaussian_blur/v") ==
        "not tiled: tiling is off (--no-tile)");
  // fp32 intermediates take twice the shared memory: the column pass's apron no longer fits.
  CHECK(noteOf(expandTiling(gaussian("2.0"), true, {}, true), "gaussian_blur/v") ==
        "not tiled: an apron of 60 px with 16x16 groups needs 34816 bytes of shared memory, more "
        "than the 32768 GL guarantees");
  CHECK(noteOf(expandTiling(box(3), true), "box_blur/box[1]") ==
        "tiled along x and y, apron <= 16 px, 16x16 groups, 18432 B shared");
  CHECK(
      noteOf(expandTiling(R"({"effect": "tile_helper_probe"})", true), "tile_helper_probe/probe") ==
      "not tiled: it passes 'src' to neighbour(), which has no fx_tile_t overload");
}

TEST_CASE("tiling: tiled blurs render the untiled bits at odd sizes, radius 0 and the largest") {
  for (const auto& item :
       {std::pair{67, 45}, std::pair{1, 1}, std::pair{130, 3}, std::pair{5, 90}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    const fx::Image input = fx::test::noiseImage(w, h, 21, -1.0f, 4.0f);
    for (const char* sigma : {"0.0", "2.0", "20.0"}) {
      INFO("gaussian sigma " << sigma << " at " << w << "x" << h);
      checkTiledMatches(gaussian(sigma), "gaussian_blur/v", input);
    }
    for (int radius : {0, 3, 16}) {
      INFO("box radius " << radius << " at " << w << "x" << h);
      checkTiledMatches(box(radius), "box_blur/box[1]", input);
    }
  }
}

TEST_CASE("tiling: reads past the declared radius and between texels come from the texture") {
  const fx::Image input = fx::test::noiseImage(70, 33, 5, 0.0f, 2.0f);
  for (int reach : {0, 3, 8}) {
    INFO("reach " << reach);
    checkTiledMatches(
        R"({"effect": "tile_probe", "params": {"reach": )" + std::to_string(reach) + "}}",
        "tile_probe/probe", input);
  }
}

TEST_CASE("tiling: a tiled pass heads a fused run, and forced compute shapes tile too") {
  const std::string chain =
      gaussian("3.0") + R"(, {"effect": "negative", "params": {"amount": 0.5}})";
  const ExpandedChain fused = expandTiling(chain, true);
  CHECK(startsWith(noteOf(fused, "gaussian_blur/v+negative/invert"), "tiled along y"));
  const fx::Image input = fx::test::noiseImage(77, 41, 8, 0.0f, 3.0f);
  checkTiledMatches(chain, "gaussian_blur/v+negative/invert", input);
  for (const ComputeShape& s :
       {ComputeShape{7, 5, 3}, ComputeShape{1, 1, 1}, ComputeShape{64, 4, 2}}) {
    INFO("shape " << fx::effect::computeShapeName(s));
    checkTiledMatches(gaussian("3.0"), "gaussian_blur/h", input, s);
  }
}

TEST_CASE("tiling: NaN, Inf and values past half range pass through the tile as through texels") {
  fx::Image input = fx::test::noiseImage(40, 23, 3, 0.0f, 1.0f);
  const float hard[] = {std::nanf(""), fx::test::kInf, -fx::test::kInf, 1e6f, -1e6f, 65504.0f,
                        7e4f};
  for (size_t k = 0; k < std::size(hard); ++k)
    input.pixel(int(3 + 5 * k), int(2 + 3 * k))[k % 4] = hard[k];
  checkTiledMatches(gaussian("2.0"), "gaussian_blur/v", input);
  checkTiledMatches(box(2), "box_blur/box[1]", input);
}
