#include "engine/gl/scene/gltf_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/core/file_read.h"
#include "engine/core/file_watch.h"
#include "engine/core/json_scan.h"
#include "engine/core/limits.h"

namespace fx::gl {
namespace {

// glTF URIs are percent-encoded (a space is %20).
std::string decodeUri(const std::string& uri) {
  std::string out;
  for (size_t k = 0; k < uri.size(); ++k) {
    if (uri[k] == '%' && k + 2 < uri.size() && std::isxdigit(uint8_t(uri[k + 1])) &&
        std::isxdigit(uint8_t(uri[k + 2]))) {
      out += char(std::stoi(uri.substr(k + 1, 2), nullptr, 16));
      k += 2;
    } else {
      out += uri[k];
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> gltfFiles(const std::string& path) {
  std::vector<std::string> files = {FileWatcher::normalize(path)};
  // Read as every other file is (a regular file, within its size), so a directory, a FIFO or a
  // device given as the scene cannot throw, block or read forever here; the loader reports why.
  const Result<std::string> text = readRegularFile(path, limits::kGltfBufferBytes, "scene");
  if (!text || !json::precheckText(text.value(), path)) return files;
  const nlohmann::json doc = nlohmann::json::parse(text.value(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return files;  // .glb, or broken: the file alone
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  for (const char* key : {"buffers", "images"}) {
    auto list = doc.find(key);
    if (list == doc.end() || !list->is_array()) continue;
    for (const nlohmann::json& item : *list) {
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) continue;
      const std::string file = FileWatcher::normalize((dir / decodeUri(uri)).string());
      if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
    }
  }
  return files;
}

}  // namespace fx::gl
