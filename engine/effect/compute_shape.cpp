#include "engine/effect/compute_shape.h"

#include <cstdio>

namespace fx::effect {

std::optional<ComputeShape> parseComputeShape(const std::string& text) {
  ComputeShape s;
  int used = 0;
  const int whole = int(text.size());
  const bool two =
      std::sscanf(text.c_str(), "%dx%d%n", &s.groupX, &s.groupY, &used) == 2 && used == whole;
  const bool three =
      !two &&
      std::sscanf(text.c_str(), "%dx%dx%d%n", &s.groupX, &s.groupY, &s.pixelsX, &used) == 3 &&
      used == whole;
  if (!two && !three) return std::nullopt;
  if (two) s.pixelsX = 1;
  if (s.groupX < 1 || s.groupY < 1 || s.groupX * s.groupY > 1024 || s.pixelsX < 1 || s.pixelsX > 8)
    return std::nullopt;
  return s;
}

std::string computeShapeName(const ComputeShape& shape) {
  std::string s = std::to_string(shape.groupX) + "x" + std::to_string(shape.groupY);
  if (shape.pixelsX > 1) s += "x" + std::to_string(shape.pixelsX);
  return s;
}

}  // namespace fx::effect
