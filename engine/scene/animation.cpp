// Keyframe sampling per glTF 2.0 Appendix C: STEP holds the earlier key, LINEAR lerps vectors
// and slerps rotations along the shorter arc, CUBICSPLINE is the Hermite spline with the keys'
// tangents scaled by the interval length (rotations renormalised). Before the first key and
// after the last, the end values hold.
#include <algorithm>
#include <cmath>

#include "engine/scene/animation_sample.h"

namespace fx::scene {

namespace {

glm::vec4 slerp(glm::vec4 a, glm::vec4 b, float u) {
  float d = glm::dot(a, b);
  if (d < 0.0f) {  // q and -q are the same rotation: take the shorter way
    b = -b;
    d = -d;
  }
  if (d > 0.9995f) return glm::normalize(a + u * (b - a));  // nearly parallel: lerp is exact enough
  const float theta = std::acos(std::min(d, 1.0f));
  const float s = std::sin(theta);
  return (std::sin((1.0f - u) * theta) / s) * a + (std::sin(u * theta) / s) * b;
}

glm::vec4 normalizeOr(glm::vec4 q) {
  const float len = glm::length(q);
  return len > 0.0f ? q / len : glm::vec4(0, 0, 0, 1);
}

}  // namespace

glm::vec4 sampleAt(const AnimSampler& s, bool rotation, float t) {
  const size_t keys = s.times.size();
  const bool cubic = s.interpolation == Interpolation::cubicspline;
  auto value = [&](size_t k) { return cubic ? s.values[3 * k + 1] : s.values[k]; };
  if (keys == 0) return rotation ? glm::vec4(0, 0, 0, 1) : glm::vec4(0.0f);
  if (keys == 1 || t <= s.times.front()) return rotation ? normalizeOr(value(0)) : value(0);
  if (t >= s.times.back()) return rotation ? normalizeOr(value(keys - 1)) : value(keys - 1);

  // The interval [times[k], times[k+1]) holding t.
  const size_t k =
      size_t(std::upper_bound(s.times.begin(), s.times.end(), t) - s.times.begin()) - 1;
  const float t0 = s.times[k], t1 = s.times[k + 1];
  const float td = t1 - t0;
  const float u = td > 0.0f ? (t - t0) / td : 0.0f;
  switch (s.interpolation) {
    case Interpolation::step: return value(k);
    case Interpolation::linear:
      return rotation ? slerp(value(k), value(k + 1), u) : glm::mix(value(k), value(k + 1), u);
    case Interpolation::cubicspline: {
      const glm::vec4 p0 = value(k), p1 = value(k + 1);
      const glm::vec4 m0 = td * s.values[3 * k + 2];    // out-tangent of key k
      const glm::vec4 m1 = td * s.values[3 * (k + 1)];  // in-tangent of key k+1
      const float u2 = u * u, u3 = u2 * u;
      const glm::vec4 v = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 +
                          (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
      return rotation ? normalizeOr(v) : v;
    }
  }
  return value(k);
}

float playbackDuration(const Scene& scene, const Playback& playback) {
  if (playback.animation >= 0)
    return size_t(playback.animation) < scene.animations.size()
               ? scene.animations[size_t(playback.animation)].duration
               : 0.0f;
  float longest = 0.0f;
  for (const Animation& a : scene.animations) longest = std::max(longest, a.duration);
  return longest;
}

float timelineTime(const Scene& scene, double t, const Playback& playback) {
  const double period = playbackDuration(scene, playback);
  if (!(period > 0.0) || !std::isfinite(t)) return 0.0f;
  if (!playback.loop) return float(std::clamp(t, 0.0, period));
  double local = std::fmod(t, period);
  if (local < 0.0) local += period;  // t - dt before 0 wraps to the end of the loop
  return float(local);
}

}  // namespace fx::scene
