#include "app/viewer_apply.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace fx::viewer {
namespace {

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

}  // namespace

// Beside the real file would put it in the user's tree (and their watchers'); the writer makes
// every path relative to wherever it goes, so a temp folder works. One name per process: the
// scene renderer re-reads it on later reloads.
ViewerReload::ViewerReload(ViewerState& s)
    : s_(s),
      temp_((std::filesystem::temp_directory_path() /
             ("fxgraph-viewer-" + std::to_string(::getpid()) + ".json"))
                .string()) {}

ViewerReload::~ViewerReload() {
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
}

Errors ViewerReload::userPaths(Errors errors) const {
  // Errors in the chain itself name the temp copy; show the user's file instead.
  for (Error& e : errors) {
    if (e.loc.file == temp_) e.loc.file = s_.chainPath;
    replaceAll(e.message, temp_, s_.chainPath);
  }
  return errors;
}

Status ViewerReload::reload(const gl::ReloadRequest& request, bool* uniformsOnly) {
  const Status st = load(request, uniformsOnly);
  next_ = Next::edit;
  if (!st) return userPaths(st.errors());
  return st;
}

Status ViewerReload::load(const gl::ReloadRequest& request, bool* uniformsOnly) {
  *uniformsOnly = false;
  const bool chainChanged =
      std::find(request.changed.begin(), request.changed.end(),
                FileWatcher::normalize(s_.chainPath)) != request.changed.end();
  if (next_ == Next::disk || chainChanged || !modelLoaded_) {
    if (Status st = s_.model.load(s_.chainPath); !st) return st;  // re-reads the effects too
    modelLoaded_ = true;
  } else if (!request.changed.empty()) {
    s_.model.library().clear();  // effect files changed: their declarations may have too
  }
  if (Status st = s_.model.save(temp_); !st) return st;
  const gl::SceneRenderer* before = s_.renderer.sceneRenderer();
  Status st = Ok{};
  if (!loaded_ || next_ != Next::edit) {
    s_.settings.renderer.camera = s_.camera;
    st = s_.renderer.load(temp_, s_.settings);
    loaded_ = loaded_ || st.ok();
  } else {
    st = s_.renderer.reload(request, uniformsOnly);
  }
  // A new scene renderer starts at the file's camera: keep the mouse camera the user set.
  if (st && s_.orbit && s_.renderer.sceneRenderer() != before)
    s_.renderer.sceneRenderer()->setCustomCamera(s_.orbit->toCamera());
  return st;
}

std::vector<std::string> ViewerReload::extraFiles() const {
  std::vector<std::string> files = s_.renderer.sceneFiles();
  files.push_back(s_.chainPath);
  return files;
}

void reported(ViewerState& s, const gl::HotReloadResult& r, double ms, const std::string& what) {
  if (!r.reloaded) return;
  if (!r.ok) {
    s.status = "reload failed: last good state kept";
    return;
  }
  s.errors.clear();
  s.warnings.clear();
  for (const effect::Warning& w : s.renderer.warnings()) s.warnings.push_back(w.str());
  if (!r.uniformsOnly) s.timing.clear();  // the passes may have changed
  std::string name = what;
  if (name.empty() && !r.changed.empty())
    name = "live reload of " + std::filesystem::path(r.changed.front()).filename().string();
  char text[160];
  std::snprintf(text, sizeof text, "%s: applied in %.1f ms%s", name.c_str(), ms,
                r.uniformsOnly ? " (uniforms only)" : "");
  s.status = text;
}

void saveModel(ViewerState& s) {
  if (Status st = s.model.save(s.chainPath); !st) {
    for (const Error& e : st.errors()) s.errors.push_back(e.str());
    return;
  }
  s.status = "saved";
}

}  // namespace fx::viewer
