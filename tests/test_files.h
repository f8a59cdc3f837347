// Files in tests: the source tree's path (the build passes it as FXGRAPH_SOURCE_DIR), a whole
// file read as bytes, and a file written with its folders.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fx::test {

// The source tree, for fixtures, assets and effects addressed from the repository's root.
inline const std::string kRepo = FXGRAPH_SOURCE_DIR;

// A missing file reads as the empty string: the caller's check on the text then fails and names
// the file.
inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to `path` as bytes, creating the folders on the way.
inline void writeFile(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace fx::test
