// The third-party glTF models in ../shared/gltf-samples (its README), for the scene tests.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

namespace fx::test {

inline std::string samplesDir() {
  return std::string(FXGRAPH_SOURCE_DIR) + "/../shared/gltf-samples";
}

// False (with a MESSAGE saying why) when the shared models are not there: tests then skip.
inline bool haveSamples() {
  if (std::filesystem::is_directory(samplesDir())) return true;
  MESSAGE("skipped: " << samplesDir() << " is absent (the 10 shared glTF models)");
  return false;
}

}  // namespace fx::test
