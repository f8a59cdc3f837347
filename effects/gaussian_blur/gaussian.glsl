// One direction (BLUR_DIR) of the separable Gaussian. gauss_weights[0..gauss_radius] come from
// the `computed` gaussian uniform, normalised so w[0] + 2 * sum(w[1..r]) = 1. Integer taps through
// fx_fetch (clamp-to-edge) keep the result equal to the double-precision reference up to fp32
// rounding. Other effects borrow this shader with only `src`, BLUR_DIR and `gauss`; they get
// exactly that. gaussian_blur itself declares the quality parameters `taps`, `truncation` and
// `sigma` (docs/effects/gaussian_blur.md): their enum constants (TAPS_EXACT, ...) switch the
// quality code on, so a borrower that declares no `taps` compiles only the plain blur. Its
// half-resolution passes define GAUSS_HALF and read the computed `gauss_half` kernel, of
// sigma / 2.
#ifdef GAUSS_HALF
#define GAUSS_WEIGHTS gauss_half_weights
#define GAUSS_RADIUS gauss_half_radius
#define GAUSS_SIGMA (0.5 * sigma)
#else
#define GAUSS_WEIGHTS gauss_weights
#define GAUSS_RADIUS gauss_radius
#define GAUSS_SIGMA sigma
#endif

#ifdef TAPS_EXACT
// The radius: GAUSS_RADIUS = ceil(3 sigma), or for 4sigma ceil(4 sigma) capped at 63 (the
// identity, radius 0, stays 0).
int gaussRadius() {
  if (truncation == TRUNCATION_3SIGMA || GAUSS_RADIUS == 0) return GAUSS_RADIUS;
  return min(63, int(ceil(4.0 * GAUSS_SIGMA)));
}

// Tap k's weight on the computed kernel's scale: w[k] = exp(-k^2 / (2 sigma^2)) / S with
// w[0] = 1 / S, so a tap past ceil(3 sigma) weighs w[0] times its exponential. The callers
// divide by the sum of the weights they used, which renormalises.
float gaussWeight(int k) {
  if (k <= GAUSS_RADIUS) return GAUSS_WEIGHTS[k];
  return GAUSS_WEIGHTS[0] * exp(-0.5 * float(k * k) / (GAUSS_SIGMA * GAUSS_SIGMA));
}
#endif

vec4 effect(vec2 uv, ivec2 pixel) {
#ifdef TAPS_EXACT
#ifndef GAUSS_HALF
  if (truncation != TRUNCATION_3SIGMA || taps != TAPS_EXACT)
#endif
  {
    int radius = gaussRadius();
    float w0 = GAUSS_WEIGHTS[0], wsum = w0;
    vec4 sum = w0 * fx_fetch(src, pixel);
#ifndef FX_TILED
    // Linear taps: the pair k, k + 1 is one bilinear fetch at k + w[k+1] / (w[k] + w[k+1])
    // texels, weight w[k] + w[k+1]; the last tap of an odd radius pairs with a zero weight and
    // lands on its texel centre. Shared memory has no bilinear filter, so a tiled pass (below)
    // sums the integer taps instead: the same sum, from the tile.
    if (taps == TAPS_LINEAR) {
      vec2 centre = vec2(pixel) + 0.5;
      for (int k = 1; k <= radius; k += 2) {
        float w1 = gaussWeight(k);
        float w2 = k < radius ? gaussWeight(k + 1) : 0.0;
        float w = w1 + w2;
        vec2 d = (float(k) + w2 / w) * vec2(BLUR_DIR);
        sum += w * (fx_sample(src, (centre - d) * src_size.zw) +
                    fx_sample(src, (centre + d) * src_size.zw));
        wsum += 2.0 * w;
      }
      return sum / wsum;
    }
#endif
    for (int k = 1; k <= radius; ++k) {
      float w = gaussWeight(k);
      ivec2 d = k * BLUR_DIR;
      sum += w * (fx_fetch(src, pixel - d) + fx_fetch(src, pixel + d));
      wsum += 2.0 * w;
    }
    return sum / wsum;
  }
#endif
  vec4 sum = gauss_weights[0] * fx_fetch(src, pixel);
  for (int k = 1; k <= gauss_radius; ++k) {
    ivec2 d = k * BLUR_DIR;
    sum += gauss_weights[k] * (fx_fetch(src, pixel - d) + fx_fetch(src, pixel + d));
  }
  return sum;
}
