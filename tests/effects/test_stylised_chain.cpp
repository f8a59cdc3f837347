// assets/chains/stylised.json: the stylised effects together expand in the documented order and
// render finite display values in both modes, with film grain that moves from frame to frame.
#include "tests/effects/color_test_util.h"
#include "tests/expanded_lookup.h"

TEST_CASE("chains: stylised.json expands, and renders finite display values in both modes") {
  const std::string path = fx::test::repoPath("assets/chains/stylised.json");
  auto chain = fx::effect::loadAndExpandChain(path, {fx::test::repoPath("effects")});
  REQUIRE_MESSAGE(chain.ok(), fx::errorText(chain));
  CHECK(chain->warnings.empty());
  // neon with geometry 1: its geometry pass (edge's silhouettes and creases), the edge strength,
  // the lines, the two halves of the glow and the composite.
  for (const char* pass :
       {"bloom/extract", "neon/geometry[0]", "neon/edge", "neon/lines", "neon/glow_h",
        "neon/glow_v", "neon/neon", "chromatic_aberration/aberration", "vignette/vignette",
        "film_grain/grain", "tonemap/tonemap", "posterize/posterize"})
    CHECK_MESSAGE(fx::test::findProgram(chain.value(), pass) != nullptr, pass);
  // A small HDR stand-in for the scene keeps llvmpipe quick: magnitudes from 0.01 to 8.
  const fx::Image input = fx::test::logNoiseImage(160, 90, 81, 0.01, 8.0);
  fx::test::sequenceEachMode(chain.value(), {input, input},
                             [](fx::effect::PassMode, const std::vector<fx::Image>& out) {
                               for (const fx::Image& img : out) {
                                 bool inRange = true;
                                 double sum = 0;
                                 for (size_t k = 0; k < img.rgba.size(); ++k) {
                                   inRange &= img.rgba[k] >= 0.0f && img.rgba[k] <= 1.0f;
                                   if (k % 4 != 3) sum += img.rgba[k];
                                 }
                                 CHECK(inRange);  // false for NaN too
                                 const double mean = sum / (double(img.rgba.size()) * 0.75);
                                 CHECK((mean > 0.05 && mean < 0.95));
                               }
                               CHECK(out[0].rgba != out[1].rgba);  // the grain moved
                             });
}
