// Keyframe sampling, shared by evaluate() and the animation tests.
#pragma once

#include "engine/scene/scene.h"

namespace fx::scene {

// A sampler's value at time t: a vec3 in xyz, or a unit quaternion (x, y, z, w) when `rotation`.
[[nodiscard]] glm::vec4 sampleAt(const AnimSampler& sampler, bool rotation, float t);

// The time on the animation timeline that evaluate() uses for scene time t: looped into
// [0, duration) (negative times wrap to the end) or clamped to [0, duration].
[[nodiscard]] float timelineTime(const Scene& scene, double t, const Playback& playback);

}  // namespace fx::scene
