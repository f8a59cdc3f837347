#include "engine/gl/hot_reload.h"

#include <algorithm>
#include <utility>

#include "engine/core/image.h"
#include "engine/effect/cube_lut.h"

namespace fx::gl {

HotReloader::HotReloader(ChainRenderer& renderer, std::string chainPath, RenderSettings settings,
                         FileWatchOptions watch)
    : renderer_(renderer),
      chainPath_(std::move(chainPath)),
      settings_(std::move(settings)),
      watcher_(watch) {}

Status HotReloader::load() {
  Status st = loadChain();
  rewatch();
  return st;
}

Status HotReloader::loadChain() {
  Status st = renderer_.load(chainPath_, settings_);
  if (st) {
    errors_.clear();
    running_ = true;
  } else {
    errors_ = st.errors();
  }
  return st;
}

void HotReloader::rewatch() {
  // The last good chain's files, the chain itself, and the files the errors point at (a file
  // that failed to parse may not be in the last good set yet, e.g. a new include).
  std::vector<std::string> files = renderer_.chain().files;
  files.push_back(chainPath_);
  // The input image is read by every load (not in ExpandedChain::files).
  if (settings_.inputImage.rgba.empty()) {
    const std::string input =
        !settings_.input.empty() ? settings_.input : renderer_.chain().inputImage;
    if (!input.empty() && !settings_.scene) files.push_back(input);
  }
  for (const Error& e : errors_)
    if (!e.loc.file.empty() && e.loc.file.front() != '<') files.push_back(e.loc.file);
  (void)watcher_.watch(files);  // fails only when inotify is required; polling needs nothing
}

Status HotReloader::invalidateTextures(const std::vector<std::string>& changed, bool* any) {
  Errors errors;
  std::vector<std::string> paths;
  for (const effect::TextureAsset& t : renderer_.chain().textures) {
    const std::string norm = FileWatcher::normalize(t.path);
    if (std::find(changed.begin(), changed.end(), norm) == changed.end()) continue;
    // Decode first: a half-written or deleted texture must not replace the running one.
    Status readable = Ok{};
    if (t.lut3d) {
      if (auto lut = effect::loadCube(t.path); !lut) readable = lut.errors();
    } else if (auto img = loadImage(t.path, ColorSpace::raw); !img) {
      readable = img.errors();
    }
    if (!readable) {
      errors.insert(errors.end(), readable.errors().begin(), readable.errors().end());
      continue;
    }
    paths.push_back(t.path);
  }
  if (!errors.empty()) return errors;
  for (const std::string& p : paths) renderer_.executor().invalidateTexture(p);
  *any = !paths.empty();
  return Ok{};
}

HotReloadResult HotReloader::reload(const std::vector<std::string>& changedPaths) {
  HotReloadResult r;
  for (const std::string& p : changedPaths) r.changed.push_back(FileWatcher::normalize(p));
  if (r.changed.empty()) return r;
  r.reloaded = true;
  ++reloads_;
  const uint64_t compilesBefore = renderer_.executor().stats().programCompiles;
  bool invalidated = false;
  Status st = running_ ? invalidateTextures(r.changed, &invalidated) : Status(Ok{});
  if (st) st = loadChain();
  if (!st) {
    errors_ = st.errors();
    r.ok = false;
    // Invalidated textures left the running plan with deleted names: re-prepare it, which
    // uploads them again from files already checked to decode.
    if (invalidated && running_) {
      ExecutorOptions options;
      options.force = settings_.mode;
      options.timers = settings_.timers;
      (void)renderer_.executor().prepare(renderer_.plan(), renderer_.chain(), options);
    }
  }
  r.programCompiles = renderer_.executor().stats().programCompiles - compilesBefore;
  rewatch();
  return r;
}

HotReloadResult HotReloader::update() { return reload(watcher_.poll()); }

}  // namespace fx::gl
