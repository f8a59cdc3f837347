// What the passes of ssao share: the quality table and the largest value rg16f holds for the
// linear depth the gtao pass hands to the denoise (an infinite far plane's fx_far is 1e6).
#ifndef SSAO_COMMON_GLSL
#define SSAO_COMMON_GLSL

const float SSAO_PI = 3.14159265358979;
const float SSAO_MAX_DEPTH = 65000.0;

// Slices and steps per side of each slice for the quality enum.
ivec2 ssao_slices_steps(int q) {
  if (q == QUALITY_LOW) return ivec2(2, 3);
  if (q == QUALITY_HIGH) return ivec2(4, 6);
  if (q == QUALITY_ULTRA) return ivec2(8, 8);
  return ivec2(3, 4);
}

#endif
