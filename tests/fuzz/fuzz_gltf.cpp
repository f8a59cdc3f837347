// glTF and GLB scenes (engine/scene/scene.h), loaded as `fxgraph render --scene` loads them:
// the precheck of the JSON, then tinygltf through confined file callbacks, then the conversion.
// The input is written to a scratch folder as scene.glb when it starts with GLB's magic "glTF",
// else as scene.gltf; the folder holds a copy of the default scene's buffer (default.bin), so
// seeds made from assets/scenes/default.gltf keep their geometry.
#include <cstring>
#include <filesystem>

#include "engine/scene/scene.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string dir = [] {
    const std::string out = fx::fuzz::scratchDir() + "/scene";
    std::filesystem::create_directories(out);
    std::filesystem::copy_file(fx::fuzz::kSourceDir + "/assets/scenes/default.bin",
                               out + "/default.bin");
    return out;
  }();
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::string path = dir + (glb ? "/scene.glb" : "/scene.gltf");
  fx::fuzz::writeFile(path, data, size);
  fx::fuzz::consume(fx::scene::loadGltf(path));
  return 0;
}
