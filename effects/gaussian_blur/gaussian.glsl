// One direction (BLUR_DIR) of the separable Gaussian. gauss_weights[0..gauss_radius] come from
// the `computed` gaussian uniform, normalised so w[0] + 2 * sum(w[1..r]) = 1. Integer taps through
// fx_fetch (clamp-to-edge) keep the result equal to the double-precision reference up to fp32
// rounding; bilinear tap pairs would halve the taps but drift on some GPUs (docs/gl-notes.md).
vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 sum = gauss_weights[0] * fx_fetch(src, pixel);
  for (int k = 1; k <= gauss_radius; ++k) {
    ivec2 d = k * BLUR_DIR;
    sum += gauss_weights[k] * (fx_fetch(src, pixel - d) + fx_fetch(src, pixel + d));
  }
  return sum;
}
