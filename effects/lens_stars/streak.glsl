// Pass STREAK_PASS (0, 1, 2) of Kawase's streak filter for direction fx_iteration of
// fx_iterations, at half resolution: b = 3, 4 or 5 taps (quality) spaced b^STREAK_PASS pixels
// apart along the direction, tap s weighted by a^(b^STREAK_PASS s), a = exp(-2 / streak_length) per
// half-resolution pixel, normalised. Three passes make every offset 0 .. b^3 - 1 exactly once
// (its base-b digits), so the streak's weights are a^t / sum(a^t): a one-sided exponential whose
// weights sum to 1. A pixel gathers from the pixels ahead of it, so light runs backwards along
// the direction. Pass 2 also adds the streaks of the directions before it (acc).
const float LENS_PI = 3.14159265358979;

vec4 effect(vec2 uv, ivec2 pixel) {
  int b = quality == QUALITY_LOW ? 3 : quality == QUALITY_HIGH ? 5 : 4;
  float spacing = STREAK_PASS == 0 ? 1.0 : STREAK_PASS == 1 ? float(b) : float(b * b);
  float theta = radians(angle) + 2.0 * LENS_PI * float(fx_iteration) / float(fx_iterations);
  vec2 dir_step = vec2(cos(theta), sin(theta)) * spacing * src_size.zw;
  float a = exp(-2.0 / streak_length);
  vec3 sum = vec3(0.0);
  float wsum = 0.0;
  for (int s = 0; s < b; ++s) {
    float w = pow(a, spacing * float(s));
    sum += w * fx_sample(src, uv + float(s) * dir_step).rgb;
    wsum += w;
  }
  vec3 c = sum / wsum;
#if STREAK_PASS == 2
  if (fx_iteration > 0) c += fx_fetch(acc, pixel).rgb;
#endif
  return vec4(c, 0.0);
}
