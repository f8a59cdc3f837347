// FXAA-style edge-directed anti-aliasing, written from the published description (T. Lottes,
// "FXAA", NVIDIA white paper 2009, and the FXAA 3.11 quality algorithm, 2011; see
// docs/effects/fxaa.md). Every read is an integer fetch and every filter an explicit weight, so
// the double-precision reference in tests/reference/fxaa.h follows the same steps.
#include "../common/color.glsl"

// Display-referred luma: luminance clipped to [0, 1] and sRGB-encoded. Non-finite pixels read as
// `fallback` (the centre's luma), so they neither trigger nor stop an edge.
float lumaAt(ivec2 p, float fallback) {
  float l = fx_luminance(fx_fetch(src, p).rgb);
  return fx_is_finite(l) ? fx_srgb_oetf(clamp(l, 0.0, 1.0)) : fallback;
}

// The end-of-edge search's step lengths in pixels; integers, so every tap is a texel.
int stepLength(int k) { return k < 4 ? 1 : k < 6 ? 2 : k < 8 ? 4 : 8; }

vec4 effect(vec2 uv, ivec2 pixel) {
  vec4 c = fx_fetch(src, pixel);
  if (!fx_is_finite(fx_luminance(c.rgb))) return c;
  float lM = lumaAt(pixel, 0.0);
  float lN = lumaAt(pixel + ivec2(0, 1), lM), lS = lumaAt(pixel + ivec2(0, -1), lM);
  float lE = lumaAt(pixel + ivec2(1, 0), lM), lW = lumaAt(pixel + ivec2(-1, 0), lM);
  float hi = max(lM, max(max(lN, lS), max(lE, lW)));
  float lo = min(lM, min(min(lN, lS), min(lE, lW)));
  float range = hi - lo;
  // 1. Enough local contrast? Otherwise the pixel is left as it is.
  if (range < max(edge_threshold_min, hi * edge_threshold)) return c;

  float lNW = lumaAt(pixel + ivec2(-1, 1), lM), lNE = lumaAt(pixel + ivec2(1, 1), lM);
  float lSW = lumaAt(pixel + ivec2(-1, -1), lM), lSE = lumaAt(pixel + ivec2(1, -1), lM);
  // 2. Sub-pixel aliasing: how far the centre is from the 3x3 low-pass (cross weighted 2,
  // corners 1), relative to the contrast, through a smoothstep and squared.
  float lowpass = (2.0 * (lN + lS + lE + lW) + lNW + lNE + lSW + lSE) / 12.0;
  float sub = clamp(abs(lowpass - lM) / range, 0.0, 1.0);
  sub = (-2.0 * sub + 3.0) * sub * sub;
  float subOffset = sub * sub * subpix;

  // 3. The edge's orientation: second differences across rows (a horizontal edge) against
  // across columns (a vertical one), the centre's row and column counted twice.
  float horizontal = abs(lNW - 2.0 * lW + lSW) + 2.0 * abs(lN - 2.0 * lM + lS) +
                     abs(lNE - 2.0 * lE + lSE);
  float vertical = abs(lNW - 2.0 * lN + lNE) + 2.0 * abs(lW - 2.0 * lM + lE) +
                   abs(lSW - 2.0 * lS + lSE);
  bool horz = horizontal >= vertical;
  // 4. The side: the neighbour across the edge with the steeper gradient.
  float l1 = horz ? lS : lW, l2 = horz ? lN : lE;
  float g1 = abs(l1 - lM), g2 = abs(l2 - lM);
  bool first = g1 >= g2;
  ivec2 across = horz ? ivec2(0, first ? -1 : 1) : ivec2(first ? -1 : 1, 0);
  ivec2 along = horz ? ivec2(1, 0) : ivec2(0, 1);
  float lSide = first ? l1 : l2;
  float gradient = 0.25 * max(g1, g2);
  float edgeMean = 0.5 * (lM + lSide);

  // 5. Walk along the edge between this row and the neighbour's (the mean of the two pixels:
  // what a bilinear tap half-way would read) until the luma leaves the edge's mean by a quarter
  // of the gradient, in both directions.
  float endN = 0.0, endP = 0.0;
  int distN = 0, distP = 0;
  bool doneN = false, doneP = false;
  for (int k = 0; k < search_steps; ++k) {
    int len = stepLength(k);
    if (!doneN) {
      distN += len;
      ivec2 q = pixel - distN * along;
      endN = 0.5 * (lumaAt(q, lM) + lumaAt(q + across, lSide)) - edgeMean;
      doneN = abs(endN) >= gradient;
    }
    if (!doneP) {
      distP += len;
      ivec2 q = pixel + distP * along;
      endP = 0.5 * (lumaAt(q, lM) + lumaAt(q + across, lSide)) - edgeMean;
      doneP = abs(endP) >= gradient;
    }
    if (doneN && doneP) break;
  }
  // 6. The nearer end decides: the blend is 0.5 at an end and 0 half-way between the ends, and
  // only where the centre's luma lies on the far side of the edge's mean from that end's (else
  // this pixel is the edge's inside corner and stays).
  bool nearN = distN < distP;
  float dist = float(min(distN, distP));
  float endLuma = nearN ? endN : endP;
  bool good = ((lM - edgeMean) < 0.0) != (endLuma < 0.0);
  float edgeOffset = good ? 0.5 - dist / float(distN + distP) : 0.0;
  float offset = max(edgeOffset, subOffset);

  // 7. Blend towards the neighbour across the edge (a non-finite one is not blended in).
  vec4 side = fx_fetch(src, pixel + across);
  if (!fx_is_finite(fx_luminance(side.rgb))) return c;
  return vec4(c.rgb + offset * (side.rgb - c.rgb), c.a);
}
