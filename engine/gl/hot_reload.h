// Hot reload, headless (the viewer, tests, benchmarks). A HotReloader watches every file the
// running chain read (ExpandedChain::files) plus its target's own files (the chain file, a
// scene's glTF, .bin and images, an input image) and, on a change, has the target reload:
//   - a texture or LUT: re-uploaded (checked on the CPU first, so a half-written image keeps
//     the old one) by a new prepare;
//   - GLSL, an include, effect or chain JSON: re-expanded. When only parameter values changed
//     (effect::sameStructure) the uniforms are refreshed and nothing is prepared; otherwise it
//     re-prepares, and the program cache (keyed by full source) compiles only changed programs;
//   - a scene file (SceneChainRenderer): the scene is loaded again, then the chain on it.
// A broken edit keeps the last good state running and its errors (file:line:col) stay in
// errors() until a good save recovers. The watch set follows each reload.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/file_watch.h"
#include "engine/gl/chain_renderer.h"

namespace fx::gl {

struct ReloadRequest {
  std::vector<std::string> changed;  // normalised paths (FileWatcher::normalize); empty: a load
  bool texturesChanged = false;      // changed textures were dropped: only a prepare uploads them
  // One of `files` (any spelling) changed.
  [[nodiscard]] bool touches(const std::vector<std::string>& files) const;
};

// What a HotReloader reloads: a chain file (ChainFileTarget), a chain on a glTF scene
// (SceneChainRenderer), the viewer's edited chain.
class ReloadTarget {
 public:
  virtual ~ReloadTarget() = default;
  [[nodiscard]] virtual ChainRenderer& chainRenderer() = 0;
  // Loads again for `request`; a failure must keep the running state. *uniformsOnly: only
  // uniform values were refreshed (no prepare).
  [[nodiscard]] virtual Status reload(const ReloadRequest& request, bool* uniformsOnly) = 0;
  // Files to watch besides the running chain's own (ExpandedChain::files).
  [[nodiscard]] virtual std::vector<std::string> extraFiles() const = 0;
  // The options the running plan was prepared with (to prepare it again, see HotReloader).
  [[nodiscard]] virtual ExecutorOptions executorOptions() const = 0;
};

// ChainRenderer::load of a new expansion, except that with `allowUniformsOnly` and a running
// chain that differs from it only in parameter values, the uniforms are refreshed instead of
// re-preparing (*uniformsOnly). `chain` must have been expanded with `settings`, those the
// running chain was loaded with. A change to the running source's files (an input image) needs
// a load: pass allowUniformsOnly false.
[[nodiscard]] Status reloadChain(ChainRenderer& renderer, effect::ExpandedChain chain,
                                 const std::string& chainPath, const RenderSettings& settings,
                                 bool allowUniformsOnly, bool* uniformsOnly);

// A chain (a file, or one held in memory) on a ChainRenderer, with the same settings every time.
class ChainFileTarget : public ReloadTarget {
 public:
  ChainFileTarget(ChainRenderer& renderer, effect::ChainSource source, RenderSettings settings)
      : renderer_(renderer), source_(std::move(source)), settings_(std::move(settings)) {}
  ChainFileTarget(ChainRenderer& renderer, std::string chainPath, RenderSettings settings)
      : ChainFileTarget(renderer, effect::ChainSource::file(std::move(chainPath)),
                        std::move(settings)) {}
  [[nodiscard]] ChainRenderer& chainRenderer() override { return renderer_; }
  [[nodiscard]] Status reload(const ReloadRequest& request, bool* uniformsOnly) override;
  // The chain's path and the running source's files.
  [[nodiscard]] std::vector<std::string> extraFiles() const override;
  [[nodiscard]] ExecutorOptions executorOptions() const override;

 private:
  ChainRenderer& renderer_;
  effect::ChainSource source_;
  RenderSettings settings_;
};

struct HotReloadResult {
  bool reloaded = false;             // something changed and a reload ran
  bool ok = true;                    // it succeeded; false: the last good state keeps running
  bool uniformsOnly = false;         // only parameter values changed: nothing was prepared
  std::vector<std::string> changed;  // normalised paths (FileWatcher::normalize)
  uint64_t programCompiles = 0;      // programs this reload compiled
};

class HotReloader {
 public:
  // `target` must outlive the reloader.
  explicit HotReloader(ReloadTarget& target, FileWatchOptions watch = {});

  // The first load. Files are watched even when it fails, so the fix loads by itself.
  [[nodiscard]] Status load();
  // Non-blocking: reloads when watched files changed (once debounced). Call once per frame.
  [[nodiscard]] HotReloadResult update();
  // Reloads as if `changed` (any spelling) had changed; update() calls it. Nothing changed:
  // nothing runs.
  [[nodiscard]] HotReloadResult reload(const std::vector<std::string>& changed);
  // Reloads now although no file changed (the target's input changed in memory: the viewer's
  // edits), with the same error keeping and watching as a file change.
  [[nodiscard]] HotReloadResult reloadNow();

  // The errors of the last failed (re)load; empty once a reload succeeds. For an error panel.
  [[nodiscard]] const Errors& errors() const { return errors_; }
  // A good state has loaded and is the one rendering.
  [[nodiscard]] bool running() const { return running_; }
  [[nodiscard]] uint64_t reloads() const { return reloads_; }
  [[nodiscard]] ChainRenderer& renderer() { return target_.chainRenderer(); }
  [[nodiscard]] FileWatcher& watcher() { return watcher_; }

 private:
  [[nodiscard]] HotReloadResult run(const std::vector<std::string>& changed);
  // Drops the changed textures from the executor's cache (*any: some were); fails, dropping
  // none, when one cannot be decoded yet.
  [[nodiscard]] Status invalidateTextures(const std::vector<std::string>& changed, bool* any);
  void rewatch();

  ReloadTarget& target_;
  FileWatcher watcher_;
  Errors errors_;
  bool running_ = false;
  uint64_t reloads_ = 0;
};

}  // namespace fx::gl
