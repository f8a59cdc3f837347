// Getting the edited chain onto the GPU through the engine's hot reload. ViewerReload is the
// viewer's gl::ReloadTarget: it renders the chain model from memory (not the file on disk, and
// through no temporary file), so in-memory edits, files changed on disk (effects, textures, the
// chain, the scene) and the camera choice all go through one gl::HotReloader, which keeps the
// last good state on a broken edit and holds the errors the error panel shows. Errors and
// warnings name the user's chain file, at its lines.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/viewer_state.h"
#include "engine/gl/hot_reload.h"

namespace fx::viewer {

class ViewerReload : public gl::ReloadTarget {
 public:
  // What the next HotReloader::reloadNow() stands for.
  enum class Next {
    edit,   // the model changed in memory: the chain again (uniforms only if that is all)
    disk,   // F5: re-read the chain file, then load chain and scene again
    scene,  // the camera choice changed: load the scene again with the model's chain
  };
  explicit ViewerReload(ViewerState& s) : s_(s) {}
  void next(Next n) { next_ = n; }

  [[nodiscard]] gl::ChainRenderer& chainRenderer() override { return s_.renderer.chain(); }
  [[nodiscard]] Status reload(const gl::ReloadRequest& request, bool* uniformsOnly) override;
  // The renderer's: the chain file, the scene's files, an input image.
  [[nodiscard]] std::vector<std::string> extraFiles() const override {
    return s_.renderer.extraFiles();
  }
  [[nodiscard]] gl::ExecutorOptions executorOptions() const override {
    return s_.renderer.executorOptions();
  }
  // The running chain's warnings (clamped parameters), at the user's lines.
  [[nodiscard]] const std::vector<effect::Warning>& warnings() const { return warnings_; }

 private:
  [[nodiscard]] Status load(const gl::ReloadRequest& request, bool* uniformsOnly);
  [[nodiscard]] Status render(const gl::ReloadRequest& request, bool* uniformsOnly);
  // Errors in written_ at the user's lines.
  [[nodiscard]] Errors userLines(Errors errors) const;

  ViewerState& s_;
  Next next_ = Next::disk;
  bool modelLoaded_ = false;  // the chain file was read once: later, only edits change it
  bool loaded_ = false;       // a full load succeeded: later edits reload on it
  std::optional<json::Document> written_;  // the model as the renderer last read it
  std::vector<effect::Warning> warnings_;
};

// Runs one HotReloader step and reports it: the status line, warnings, timing reset.
// `what` names it in the status line ("" for a file change: the file's name).
void reported(ViewerState& s, const ViewerReload& target, const gl::HotReloadResult& r, double ms,
              const std::string& what);
// Writes the model to s.chainPath.
void saveModel(ViewerState& s);

}  // namespace fx::viewer
