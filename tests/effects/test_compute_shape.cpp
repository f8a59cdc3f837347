// The compute shape (engine/effect/compute_shape.h) changes how threads map to pixels, never
// what a pass computes: every shape renders the same bits as the default, at odd sizes where the
// last workgroup is partly outside the image, down to 1x1, and with passes several pixels a
// thread. The chain mixes pointwise passes, a 25-tap Gaussian and bloom's pyramid, whose small
// levels are narrower than one workgroup.
#include <cstring>

#include "engine/effect/compute_shape.h"
#include "tests/effects/effect_harness.h"

namespace {

using fx::effect::ComputeShape;
using fx::effect::PassMode;

const char* kChain = R"({"effects": [
  {"effect": "negative", "params": {"amount": 0.5}},
  {"effect": "gaussian_blur", "params": {"sigma": 2.0}},
  {"effect": "bloom", "params": {"levels": 4}},
  {"effect": "tonemap"}
]})";

fx::Image renderComputeShape(const ComputeShape& shape, const fx::Image& input) {
  fx::effect::ExpandOptions options;
  options.shape = shape;
  auto chain = fx::test::chainFromText(kChain, options);
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  for (const fx::effect::PassProgram& p : chain->programs) CHECK(p.shape == shape);
  auto r = fx::test::renderChain(chain.value(), input, PassMode::compute);
  REQUIRE_MESSAGE(r.ok(), fx::errorText(r));
  for (const fx::gl::PassInfo& p : r->passes) CHECK(p.mode == PassMode::compute);
  return r->output;
}

bool sameBits(const fx::Image& a, const fx::Image& b) {
  return a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size() &&
         std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0;
}

}  // namespace

TEST_CASE("every compute shape renders the default shape's bits, odd sizes and 1x1 included") {
  const ComputeShape shapes[] = {{16, 16, 1}, {32, 8, 1}, {32, 8, 2}, {16, 16, 4},
                                 {64, 4, 3},  {1, 1, 1},  {7, 5, 8}};
  for (const auto& item : {std::pair{67, 45}, std::pair{1, 1}, std::pair{130, 3}}) {
    const auto& w = std::get<0>(item);
    const auto& h = std::get<1>(item);
    const fx::Image input = fx::test::noiseImage(w, h, 11, 0.0f, 4.0f);
    const fx::Image expected = renderComputeShape(fx::effect::kDefaultComputeShape, input);
    for (const ComputeShape& s : shapes) {
      INFO("size " << w << "x" << h << ", shape " << fx::effect::computeShapeName(s));
      CHECK(sameBits(renderComputeShape(s, input), expected));
    }
  }
}
