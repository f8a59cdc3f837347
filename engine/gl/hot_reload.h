// Hot reload for a ChainRenderer, headless (the viewer, `fxgraph render --watch`, tests).
// Watches every file the chain read (ExpandedChain::files) and, on a change, reloads:
//   - a texture or LUT: re-uploads it (checked on the CPU first, so a half-written image keeps
//     the old one) and re-prepares;
//   - GLSL, an include, effect or chain JSON: re-expands and re-prepares. The program cache is
//     keyed by full source, so only programs whose source changed are compiled.
// A broken edit keeps the last good state running and its errors (file:line:col) stay in
// errors() until a good save recovers. The watch set follows each successful reload.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/file_watch.h"
#include "engine/gl/chain_renderer.h"

namespace fx::gl {

struct HotReloadResult {
  bool reloaded = false;             // something changed and a reload ran
  bool ok = true;                    // it succeeded; false: the last good state keeps running
  std::vector<std::string> changed;  // normalised paths (FileWatcher::normalize)
  uint64_t programCompiles = 0;      // programs this reload compiled
};

class HotReloader {
 public:
  // `renderer` must outlive the reloader; `settings` are reused for every reload.
  HotReloader(ChainRenderer& renderer, std::string chainPath, RenderSettings settings,
              FileWatchOptions watch = {});

  // The first load. Files are watched even when it fails, so the fix loads by itself.
  [[nodiscard]] Status load();
  // Non-blocking: reloads when watched files changed (once debounced). Call once per frame.
  [[nodiscard]] HotReloadResult update();
  // Reloads as if `changed` (any spelling) had changed; update() calls it.
  [[nodiscard]] HotReloadResult reload(const std::vector<std::string>& changed);

  // The errors of the last failed (re)load; empty once a reload succeeds. For an error panel.
  [[nodiscard]] const Errors& errors() const { return errors_; }
  // A good state has loaded and is the one rendering.
  [[nodiscard]] bool running() const { return running_; }
  [[nodiscard]] uint64_t reloads() const { return reloads_; }
  [[nodiscard]] ChainRenderer& renderer() { return renderer_; }
  [[nodiscard]] FileWatcher& watcher() { return watcher_; }

 private:
  [[nodiscard]] Status loadChain();
  // Drops the changed textures from the executor's cache (*any: some were); fails, dropping
  // none, when one cannot be decoded yet.
  [[nodiscard]] Status invalidateTextures(const std::vector<std::string>& changed, bool* any);
  void rewatch();

  ChainRenderer& renderer_;
  std::string chainPath_;
  RenderSettings settings_;
  FileWatcher watcher_;
  Errors errors_;
  bool running_ = false;
  uint64_t reloads_ = 0;
};

}  // namespace fx::gl
