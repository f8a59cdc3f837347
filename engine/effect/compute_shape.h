// How a compute pass maps threads to pixels: the workgroup's size and how many pixels each
// thread writes. The wrapper (glsl_wrap.cpp) generates main() from it and the executor
// dispatches from it, so the two cannot disagree. The default is chosen by measurement on the
// H100 (docs/benchmarks.md, "The copy path"); `--compute-shape` tries others.
#pragma once

#include <optional>
#include <string>

namespace fx::effect {

struct ComputeShape {
  int groupX = 8, groupY = 8;
  // Pixels each thread writes along x, one workgroup width apart, so that the threads of a
  // warp still store neighbouring pixels on every iteration.
  int pixelsX = 1;

  [[nodiscard]] int pixelsPerGroupX() const { return groupX * pixelsX; }
  // Workgroups covering `width` x `height` pixels.
  [[nodiscard]] int groupsX(int width) const {
    return (width + pixelsPerGroupX() - 1) / pixelsPerGroupX();
  }
  [[nodiscard]] int groupsY(int height) const { return (height + groupY - 1) / groupY; }
  bool operator==(const ComputeShape& o) const {
    return groupX == o.groupX && groupY == o.groupY && pixelsX == o.pixelsX;
  }
  bool operator!=(const ComputeShape& o) const { return !(*this == o); }
};

inline constexpr ComputeShape kDefaultComputeShape{};

// "16x16" or "32x8x2" (X x Y [x pixels per thread]). Null when malformed, when the group has
// more than 1024 threads (GL's guaranteed minimum of MAX_COMPUTE_WORK_GROUP_INVOCATIONS) or the
// pixels per thread are outside 1..8.
[[nodiscard]] std::optional<ComputeShape> parseComputeShape(const std::string& text);
[[nodiscard]] std::string computeShapeName(const ComputeShape& shape);

}  // namespace fx::effect
