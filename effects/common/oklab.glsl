// Oklab (Björn Ottosson, "A perceptual color space for image processing", 2020,
// https://bottosson.github.io/posts/oklab/): linear sRGB <-> (L, a, b) with L in [0, 1] for
// [0, 1] input, L = 1 for white and a = b = 0 for greys. The matrices are the post's.
// tests/reference/posterize.h holds the same in double precision.
#ifndef FX_COMMON_OKLAB_GLSL
#define FX_COMMON_OKLAB_GLSL

// The real cube root, odd-symmetric: pow() is undefined for negative bases.
vec3 fx_cbrt(vec3 v) { return sign(v) * pow(abs(v), vec3(1.0 / 3.0)); }

vec3 fx_linear_to_oklab(vec3 c) {
  vec3 lms = vec3(dot(vec3(0.4122214708, 0.5363325363, 0.0514459929), c),
                  dot(vec3(0.2119034982, 0.6806995451, 0.1073969566), c),
                  dot(vec3(0.0883024619, 0.2817188376, 0.6299787005), c));
  lms = fx_cbrt(lms);
  return vec3(dot(vec3(0.2104542553, 0.7936177850, -0.0040720468), lms),
              dot(vec3(1.9779984951, -2.4285922050, 0.4505937099), lms),
              dot(vec3(0.0259040371, 0.7827717662, -0.8086757660), lms));
}

vec3 fx_oklab_to_linear(vec3 lab) {
  vec3 lms = vec3(dot(vec3(1.0, 0.3963377774, 0.2158037573), lab),
                  dot(vec3(1.0, -0.1055613458, -0.0638541728), lab),
                  dot(vec3(1.0, -0.0894841775, -1.2914855480), lab));
  lms = lms * lms * lms;
  return vec3(dot(vec3(4.0767416621, -3.3077115913, 0.2309699292), lms),
              dot(vec3(-1.2684380046, 2.6097574011, -0.3413193965), lms),
              dot(vec3(-0.0041960863, -0.7034186147, 1.7076147010), lms));
}

#endif
