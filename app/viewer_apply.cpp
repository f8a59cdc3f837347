#include "app/viewer_apply.h"

#include <cstdio>
#include <filesystem>

namespace fx::viewer {

Errors ViewerReload::userLines(Errors errors) const {
  if (written_)
    for (Error& e : errors) e.loc = s_.model.userLoc(e.loc, *written_);
  return errors;
}

Status ViewerReload::reload(const gl::ReloadRequest& request, bool* uniformsOnly) {
  const Status st = load(request, uniformsOnly);
  next_ = Next::edit;
  return st;
}

Status ViewerReload::load(const gl::ReloadRequest& request, bool* uniformsOnly) {
  *uniformsOnly = false;
  if (next_ == Next::disk || request.touches({s_.chainPath}) || !modelLoaded_) {
    // The user's file: its errors are at its own lines already.
    if (Status st = s_.model.load(s_.chainPath); !st) return st;  // re-reads the effects too
    modelLoaded_ = true;
  } else if (!request.changed.empty()) {
    s_.model.library().clear();  // effect files changed: their declarations may have too
  }
  const Status st = render(request, uniformsOnly);
  if (!st) return st;
  warnings_.clear();
  for (const effect::Warning& w : s_.renderer.warnings())
    warnings_.push_back({s_.model.userLoc(w.loc, *written_), w.message});
  return st;
}

// The model, from memory, on the renderer.
Status ViewerReload::render(const gl::ReloadRequest& request, bool* uniformsOnly) {
  auto doc = s_.model.document();
  if (!doc) return doc.errors();  // at the model's entries: the user's lines already
  written_ = doc.value();
  const effect::ChainSource source = effect::ChainSource::document(std::move(doc.value()));
  const gl::SceneRenderer* before = s_.renderer.sceneRenderer();
  Status st = Ok{};
  if (!loaded_ || next_ != Next::edit) {
    s_.settings.renderer.camera = s_.camera;
    st = s_.renderer.load(source, s_.settings);
    loaded_ = loaded_ || st.ok();
  } else {
    s_.renderer.setSource(source);
    st = s_.renderer.reload(request, uniformsOnly);
  }
  // A new scene renderer starts at the file's camera: keep the mouse camera the user set.
  if (st && s_.orbit && s_.renderer.sceneRenderer() != before)
    s_.renderer.sceneRenderer()->setCustomCamera(s_.orbit->toCamera());
  if (!st) return userLines(st.errors());
  return st;
}

void reported(ViewerState& s, const ViewerReload& target, const gl::HotReloadResult& r, double ms,
              const std::string& what) {
  if (!r.reloaded) return;
  // The status line starts with the user's chain file: the one the viewer renders and saves.
  const std::string chain = std::filesystem::path(s.chainPath).filename().string();
  if (!r.ok) {
    s.status = chain + ": reload failed: last good state kept";
    return;
  }
  s.errors.clear();
  s.warnings.clear();
  for (const effect::Warning& w : target.warnings()) s.warnings.push_back(w.str());
  if (!r.uniformsOnly) s.timing.clear();  // the passes may have changed
  std::string name = what;
  if (name.empty() && !r.changed.empty())
    name = "live reload of " + std::filesystem::path(r.changed.front()).filename().string();
  char text[160];
  std::snprintf(text, sizeof text, "%s, %s: applied in %.1f ms%s", chain.c_str(), name.c_str(), ms,
                r.uniformsOnly ? " (uniforms only)" : "");
  s.status = text;
}

void saveModel(ViewerState& s) {
  if (Status st = s.model.save(s.chainPath); !st) {
    for (const Error& e : st.errors()) s.errors.push_back(e.str());
    return;
  }
  s.status = "saved " + std::filesystem::path(s.chainPath).filename().string();
}

}  // namespace fx::viewer
