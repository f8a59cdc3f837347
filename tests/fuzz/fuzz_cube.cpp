// .cube LUT files (engine/effect/cube_lut.h): parse, then look up the corners and a NaN.
#include <cmath>

#include "engine/effect/cube_lut.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto lut = fx::effect::parseCube(fx::fuzz::text(data, size), "fuzz.cube");
  fx::fuzz::consume(lut);
  if (!lut) return 0;
  for (double v : {-1.0, 0.0, 0.5, 1.0, 2.0, double(NAN)})
    (void)fx::effect::sampleCube(lut.value(), v, 1.0 - v, v);
  return 0;
}
