#include "bloom_common.glsl"

// Soft-knee threshold (the quadratic knee of Unity's post-processing stack): below
// threshold - k nothing passes, above threshold + k the excess br - threshold passes, and in
// between a parabola joins the two; k = knee * threshold. The colour is scaled by
// contribution / brightness, so hue is kept.
vec4 effect(vec2 uv, ivec2 pixel) {
  vec3 c = bloom_sanitize(fx_fetch(src, pixel).rgb);
  float br = max(c.r, max(c.g, c.b));
  float k = threshold * knee;
  float soft = clamp(br - threshold + k, 0.0, 2.0 * k);
  soft = soft * soft / (4.0 * k + 1e-5);
  float contribution = max(soft, br - threshold) / max(br, 1e-5);
  return vec4(c * contribution, 0.0);
}
