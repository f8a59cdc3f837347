// Getting the edited chain onto the GPU through the engine's hot reload. ViewerReload is the
// viewer's gl::ReloadTarget: it renders the chain model (not the file on disk), so in-memory
// edits, files changed on disk (effects, textures, the chain, the scene) and the camera choice
// all go through one gl::HotReloader, which keeps the last good state on a broken edit and
// holds the errors the error panel shows.
#pragma once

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
  explicit ViewerReload(ViewerState& s);
  ~ViewerReload() override;
  void next(Next n) { next_ = n; }

  [[nodiscard]] gl::ChainRenderer& chainRenderer() override { return s_.renderer.chain(); }
  [[nodiscard]] Status reload(const gl::ReloadRequest& request, bool* uniformsOnly) override;
  // The chain file and the scene's files (not the temp copy the renderer reads).
  [[nodiscard]] std::vector<std::string> extraFiles() const override;
  [[nodiscard]] gl::ExecutorOptions executorOptions() const override {
    return s_.renderer.executorOptions();
  }

 private:
  [[nodiscard]] Status load(const gl::ReloadRequest& request, bool* uniformsOnly);
  [[nodiscard]] Errors userPaths(Errors errors) const;  // the temp copy's name -> the chain's

  ViewerState& s_;
  Next next_ = Next::disk;
  bool modelLoaded_ = false;  // the chain file was read once: later, only edits change it
  bool loaded_ = false;       // a full load succeeded (the renderer knows the temp path)
  std::string temp_;          // the model written out for the renderer
};

// Runs one HotReloader step and reports it: the status line, warnings, timing reset.
// `what` names it in the status line ("" for a file change: the file's name).
void reported(ViewerState& s, const gl::HotReloadResult& r, double ms, const std::string& what);
// Writes the model to s.chainPath.
void saveModel(ViewerState& s);

}  // namespace fx::viewer
