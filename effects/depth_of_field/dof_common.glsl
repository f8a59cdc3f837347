// Shared by the depth_of_field passes: the signed circle of confusion (CoC) of a depth, the
// sanitising of colour for the blurred layers, and the ring pattern of the bokeh gather.
#ifndef FX_DOF_COMMON_GLSL
#define FX_DOF_COMMON_GLSL

#include "../common/color.glsl"
#include "../common/camera.glsl"

// The half-resolution tile of the near-field dilation, in half-resolution pixels. It must be at
// least the largest CoC radius in those pixels (max_radius / 2 <= 16), so that the 3x3
// neighbourhood of tiles holds every near pixel whose disc can reach a pixel of the centre tile.
const int kDofTile = 16;

// Signed CoC radius in pixels of an image `height` pixels tall, at window depth d of scene.depth:
// negative in front of the focus (near field), positive behind it (far field), clamped to
// +-max_radius scaled from the full-resolution height to `height`.
float dof_coc(float d, float height, float fullHeight) {
  // fx_linear_depth is finite for every d (the far plane for d >= 1 and NaN); the floor keeps
  // the thin lens's 1 / z finite for an orthographic camera whose near plane is at 0.
  float z = max(fx_linear_depth(d), 1e-6);
  float c;  // in full-resolution pixels
  if (mode == MODE_MANUAL) {
    // Full blur at and before near_start, sharp from near_end to far_start, full blur at and
    // beyond far_end, linear in between.
    float n = clamp((near_end - z) / max(near_end - near_start, 1e-6), 0.0, 1.0);
    float f = clamp((z - far_start) / max(far_end - far_start, 1e-6), 0.0, 1.0);
    c = max_radius * (f - n);
  } else {
    // Thin lens (e.g. Potmesil and Chakravarty 1981): a point at distance z is imaged as a disc
    // of diameter A f |z - zf| / (z (zf - f)) on the sensor, with the aperture A = f / N, the
    // focal length f and the focus distance zf (all in metres). The radius in pixels is half
    // that over the sensor height, times the image height in pixels.
    float f = focal_length * 1e-3;
    float zf = max(focus_distance, 1.001 * f);
    float diameter = (f / f_number) * f * (z - zf) / (z * (zf - f));
    c = 0.5 * diameter / (sensor_height * 1e-3) * fullHeight;
  }
  return clamp(c, -max_radius, max_radius) * (height / fullHeight);
}

// Colour for the blurred layers: non-finite channels count as 0 and the rest is clamped to the
// rgba16f range, so that one bad pixel cannot spread NaN or Inf over a bokeh disc.
vec3 dof_sanitize(vec3 c) { return fx_sanitize(c, vec3(0.0)); }

// The gather's ring count for `quality`: low 2, medium 3, high 5 rings, that is (2K + 1)^2 = 25,
// 49 and 121 samples. Ring k of K holds 8k samples at radius R k / (K + 1/2): every sample then
// stands for the same area of the disc of radius R, pi R^2 / (2K + 1)^2 (the centre's disc and
// each ring's annulus between radii (k -+ 1/2) R / (K + 1/2)).
int dof_rings() { return quality == QUALITY_LOW ? 2 : quality == QUALITY_MEDIUM ? 3 : 5; }

// Ring k of `rings`: the first sample's offset in units of the radius and the rotation from one
// sample to the next (cos, sin of 2 pi / 8k), so the loop turns a vector instead of calling cos
// and sin per sample (the rounding over at most 40 turns is about 1e-6). Odd rings start half a
// step round so that samples of neighbouring rings do not line up.
void dof_ring(int k, int rings, out vec2 first, out vec2 turn) {
  float step = 6.28318530718 / float(8 * k);
  float start = 0.5 * step * float(k & 1);
  first = vec2(cos(start), sin(start)) * (float(k) / (float(rings) + 0.5));
  turn = vec2(cos(step), sin(step));
}

vec2 dof_turn(vec2 v, vec2 turn) {
  return vec2(v.x * turn.x - v.y * turn.y, v.x * turn.y + v.y * turn.x);
}

// How much of a sample whose disc has radius r reaches a pixel at distance `dist`: 1 inside,
// 0 outside, a one-pixel ramp across the edge (scatter as gather, Jimenez 2014).
float dof_coverage(float r, float dist) { return clamp(r - dist + 0.5, 0.0, 1.0); }

#endif
