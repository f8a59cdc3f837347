// The view distance of every pixel from scene.depth (effects/common/camera.glsl): from the eye
// along the view ray, fx_far for the sky. Finite everywhere.
#include "../common/camera.glsl"

vec4 effect(vec2 uv, ivec2 pixel) {
  return vec4(fx_view_distance(uv, fx_fetch(depth, pixel).r), 0.0, 0.0, 1.0);
}
