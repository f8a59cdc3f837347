// A two-colour tint across the screen whose hues turn with time; multiplies the scene.
// tests/reference/tint.h mirrors this.
#include "../common/color.glsl"

// The colour `c` with its HSL hue advanced by `degrees` (wrapped into [0, 360)).
vec3 advance_hue(vec3 c, float degrees) {
  vec3 hsl = fx_rgb_to_hsl(clamp(c, 0.0, 1.0));
  hsl.x = fx_wrap_hue(hsl.x + degrees);
  return fx_hsl_to_rgb(hsl);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 s = fx_fetch(src, pixel);
  float turn = fx_wrap_hue(hue_speed * fx_time);
  vec3 a = advance_hue(color_a, turn), b = advance_hue(color_b, turn);
  // t runs from 0 to 1 across the screen along the direction `angle` (uv space, 0 = left to
  // right, 90 = bottom to top); the corners the direction points from and to get 0 and 1.
  float r = radians(angle);
  vec2 d = vec2(cos(r), sin(r));
  float t = clamp(0.5 + dot(uv - 0.5, d) / (abs(d.x) + abs(d.y)), 0.0, 1.0);
  vec3 tint = mix(a, b, t);  // linear RGB
  return vec4(s.rgb * mix(vec3(1.0), tint, amount), s.a);
}
