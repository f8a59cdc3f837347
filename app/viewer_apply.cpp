#include "app/viewer_apply.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace fx::viewer {
namespace {

// Beside the real file would put it in the user's tree (and their watchers'); the writer makes
// every path relative to wherever it goes, so a temp folder works.
std::string tempChainPath() {
  return (std::filesystem::temp_directory_path() /
          ("fxgraph-viewer-" + std::to_string(::getpid()) + ".json"))
      .string();
}

void report(ViewerState& s, const Status& st, const std::string& temp) {
  s.errors.clear();
  for (const Error& e : st.errors()) {
    std::string line = e.str();
    // Errors in the chain itself name the temp copy; show the user's file instead.
    if (!temp.empty())
      for (size_t at = line.find(temp); at != std::string::npos; at = line.find(temp))
        line.replace(at, temp.size(), s.chainPath);
    s.errors.push_back(line);
  }
}

void succeeded(ViewerState& s) {
  s.errors.clear();
  s.warnings.clear();
  for (const effect::Warning& w : s.renderer.warnings()) s.warnings.push_back(w.str());
  s.timing.clear();
}

}  // namespace

bool loadFromDisk(ViewerState& s) {
  if (Status st = s.model.load(s.chainPath); !st) {
    report(s, st, "");
    return false;
  }
  s.settings.renderer.camera = s.camera;
  if (Status st = s.renderer.load(s.chainPath, s.settings); !st) {
    report(s, st, "");
    return false;
  }
  succeeded(s);
  return true;
}

bool applyModel(ViewerState& s) {
  const auto start = std::chrono::steady_clock::now();
  const std::string temp = tempChainPath();
  if (Status st = s.model.save(temp); !st) {
    report(s, st, temp);
    return false;
  }
  gl::RenderSettings settings = s.settings.render;
  if (gl::SceneRenderer* scene = s.renderer.sceneRenderer()) {
    settings.scene = scene;
    settings.width = s.renderer.width();
    settings.height = s.renderer.height();
  }
  const Status st = s.renderer.chain().load(temp, settings);
  std::error_code ec;
  std::filesystem::remove(temp, ec);
  if (!st) {
    report(s, st, temp);
    return false;
  }
  succeeded(s);
  char text[48];
  std::snprintf(
      text, sizeof text, "applied in %.1f ms",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  s.status = text;
  return true;
}

void saveModel(ViewerState& s) {
  if (Status st = s.model.save(s.chainPath); !st) {
    report(s, st, "");
    return;
  }
  s.status = "saved";
}

std::vector<std::string> watchedFiles(ViewerState& s) {
  std::vector<std::string> files = s.renderer.chain().chain().files;
  files.push_back(s.chainPath);
  return files;
}

}  // namespace fx::viewer
