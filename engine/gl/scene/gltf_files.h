// The files a glTF scene is read from, for hot reload to watch.
#pragma once

#include <string>
#include <vector>

namespace fx::gl {

// The glTF's own file plus the external (non-data:) buffer and image URIs of a .gltf, decoded
// and resolved against its folder, normalised. A file that does not parse gives itself alone.
[[nodiscard]] std::vector<std::string> gltfFiles(const std::string& path);

}  // namespace fx::gl
