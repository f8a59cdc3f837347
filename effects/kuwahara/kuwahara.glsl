// Kuwahara filters (docs/effects/kuwahara.md). Means and variances are accumulated shifted by
// the centre pixel K: with d = x - K, mean = K + S1 / W and variance = S2 / W - (S1 / W)^2. On a
// bright flat region d is small, so nothing cancels; the naive E[x^2] - E[x]^2 of values near
// 1000 loses everything below ~0.06 in fp32 (the float spacing at 1e6).
// effects/watercolour borrows this file and tensor.glsl for its abstraction, with the same
// parameter, computed uniform and sampler names (method, radius, sectors, sharpness, smoothing).
#include "../common/color.glsl"

#define MAX_SECTORS 16

// A non-finite tap is left out (weight 0), so one NaN cannot poison its neighbours.
bool finiteRgb(vec3 c) { return fx_is_finite(c.r) && fx_is_finite(c.g) && fx_is_finite(c.b); }

// Weighted, shifted sums of one region: W, S1 = sum w d and S2 = sum w d^2.
struct Moments {
  float w;
  vec3 s1, s2;
};

// Mean and total variance (r + g + b, never below 0) of a region.
vec3 regionMean(Moments m, vec3 k) { return k + m.s1 / m.w; }
float regionVariance(Moments m) {
  vec3 mean = m.s1 / m.w;
  vec3 v = max(m.s2 / m.w - mean * mean, vec3(0.0));
  return v.r + v.g + v.b;
}

// Classic: the four (r+1) x (r+1) squares that have the pixel as a corner; the least variance
// wins (the first on ties: lower-left, lower-right, upper-left, upper-right).
vec4 classic(ivec2 pixel, vec4 centre) {
  vec3 k = centre.rgb;
  float best = 0.0;
  vec3 result = k;
  for (int q = 0; q < 4; ++q) {
    ivec2 dir = ivec2((q & 1) == 0 ? -1 : 1, q < 2 ? -1 : 1);
    Moments m = Moments(0.0, vec3(0.0), vec3(0.0));
    for (int j = 0; j <= radius; ++j)
      for (int i = 0; i <= radius; ++i) {
        vec3 c = fx_fetch(src, pixel + dir * ivec2(i, j)).rgb;
        if (!finiteRgb(c)) continue;
        vec3 d = c - k;
        m.w += 1.0;
        m.s1 += d;
        m.s2 += d * d;
      }
    float v = regionVariance(m);
    if (q == 0 || v < best) {
      best = v;
      result = regionMean(m, k);
    }
  }
  return vec4(result, centre.a);
}

// log2(1 + 2^x) without overflow for any x (a softplus in base 2).
float softplus2(float x) { return max(x, 0.0) + log2(1.0 + exp2(-abs(x))); }

// The orientation t (unit, along the edge) and anisotropy A in [0, 1] of the smoothed structure
// tensor (E, F; F, G) (Kyprianidis et al. 2009, section 3). The gradient direction is the major
// eigenvector, (F, l1 - E) or, equivalently, (l1 - G, F) sign(F); each form is computed where
// it does not cancel (l1 - E = (G - E + root) / 2 cancels when E > G), and A = root / (E + G).
// A flat tensor is isotropic.
vec3 orientation(ivec2 pixel) {
  vec3 efg = fx_fetch(tensor, pixel).rgb;
  float e = efg.x, f = efg.y, g = efg.z;
  float root = sqrt((e - g) * (e - g) + 4.0 * f * f);
  vec2 grad = e >= g ? vec2(0.5 * (e - g + root), f) * (f < 0.0 ? -1.0 : 1.0)
                     : vec2(f, 0.5 * (g - e + root));
  float len = length(grad);
  if (!(len > 0.0) || !(e + g > 0.0)) return vec3(1.0, 0.0, 0.0);
  return vec3(grad.y / len, -grad.x / len, clamp(root / (e + g), 0.0, 1.0));
}

// Generalised (A = 0: a disc) and anisotropic Kuwahara. A tap at offset d maps to the unit disc
// by v = (d.t / a, d.n / b), with semi-axes a = r (1 + A) along the edge and b = r / (1 + A)
// across it (alpha = 1). Its weight is the radial bump (1 - |v|^2)^2 times the angular weights
// of the two sectors it falls between, cos^2 and sin^2 of N (theta - theta_k) / 4: smooth, and
// they sum to 1 over the sectors. The centre tap counts fully in every sector. Each sector's
// mean is weighted by 1 / (1 + (255 sigma_k)^q), normalised by the best sector's weight in
// log2 space so that no weight underflows.
vec4 sectorFilter(ivec2 pixel, vec4 centre, bool anisotropic) {
  vec3 k = centre.rgb;
  vec3 o = anisotropic ? orientation(pixel) : vec3(1.0, 0.0, 0.0);
  vec2 t = o.xy, n = vec2(-o.y, o.x);
  float aniso = anisotropic ? o.z : 0.0;
  float a = float(radius) * (1.0 + aniso), b = float(radius) / (1.0 + aniso);
  int reach = int(ceil(a));
  Moments m[MAX_SECTORS];
  for (int s = 0; s < sectors; ++s) m[s] = Moments(1.0, vec3(0.0), vec3(0.0));  // the centre
  float perSector = float(sectors) / 6.28318530717958648;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx == 0 && dy == 0) continue;
      vec2 d = vec2(dx, dy);
      vec2 v = vec2(dot(d, t) / a, dot(d, n) / b);
      float rho2 = dot(v, v);
      if (rho2 >= 1.0) continue;
      vec3 c = fx_fetch(src, pixel + ivec2(dx, dy)).rgb;
      if (!finiteRgb(c)) continue;
      float radial = (1.0 - rho2) * (1.0 - rho2);
      float pos = atan(v.y, v.x) * perSector;  // in sectors, (-N/2, N/2]
      pos += pos < 0.0 ? float(sectors) : 0.0;
      float lower = floor(pos);
      float frac = pos - lower;
      int s0 = int(lower) % sectors, s1 = (s0 + 1) % sectors;
      float c2 = cos(1.57079632679489662 * frac);
      float w0 = radial * c2 * c2, w1 = radial - w0;
      vec3 dd = c - k;
      m[s0].w += w0;
      m[s0].s1 += w0 * dd;
      m[s0].s2 += w0 * dd * dd;
      m[s1].w += w1;
      m[s1].s1 += w1 * dd;
      m[s1].s2 += w1 * dd * dd;
    }
  float q = sharpness, best = 1e30;
  float logw[MAX_SECTORS];
  for (int s = 0; s < sectors; ++s) {
    float sigma = sqrt(regionVariance(m[s]));
    logw[s] = softplus2(q * log2(max(255.0 * sigma, 1e-30)));  // log2(1 + (255 sigma)^q)
    best = min(best, logw[s]);
  }
  vec3 sum = vec3(0.0);
  float wsum = 0.0;
  for (int s = 0; s < sectors; ++s) {
    float w = exp2(best - logw[s]);
    sum += w * (m[s].s1 / m[s].w);
    wsum += w;
  }
  return vec4(k + sum / wsum, centre.a);
}

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 centre = fx_fetch(src, pixel);
  if (!finiteRgb(centre.rgb)) return centre;
  if (method == METHOD_CLASSIC) return classic(pixel, centre);
  return sectorFilter(pixel, centre, method == METHOD_ANISOTROPIC);
}
