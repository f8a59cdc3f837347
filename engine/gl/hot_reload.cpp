#include "engine/gl/hot_reload.h"

#include <algorithm>
#include <utility>

#include "engine/core/image.h"
#include "engine/effect/cube_lut.h"
#include "engine/effect/program_structure.h"

namespace fx::gl {

bool ReloadRequest::touches(const std::vector<std::string>& files) const {
  return std::any_of(files.begin(), files.end(), [&](const std::string& f) {
    return std::find(changed.begin(), changed.end(), FileWatcher::normalize(f)) != changed.end();
  });
}

Status reloadChain(ChainRenderer& renderer, effect::ExpandedChain chain,
                   const std::string& chainPath, const RenderSettings& settings,
                   bool allowUniformsOnly, bool* uniformsOnly) {
  *uniformsOnly = false;
  // A prepare costs a frame or more on llvmpipe; a changed default or chain value needs none.
  if (allowUniformsOnly && !renderer.plan().passes.empty() &&
      effect::sameStructure(chain, renderer.chain())) {
    renderer.updateUniforms(std::move(chain));
    *uniformsOnly = true;
    return Ok{};
  }
  return renderer.load(std::move(chain), chainPath, settings);
}

Status ChainFileTarget::reload(const ReloadRequest& request, bool* uniformsOnly) {
  *uniformsOnly = false;
  Result<effect::ExpandedChain> chain = ChainRenderer::expand(source_, settings_);
  if (!chain) return chain.errors();
  return reloadChain(renderer_, std::move(chain.value()), source_.path(), settings_,
                     !request.texturesChanged && !request.touches(renderer_.sourceFiles()),
                     uniformsOnly);
}

std::vector<std::string> ChainFileTarget::extraFiles() const {
  std::vector<std::string> files = {source_.path()};
  for (std::string& f : renderer_.sourceFiles()) files.push_back(std::move(f));
  return files;
}

ExecutorOptions ChainFileTarget::executorOptions() const { return executorOptionsFor(settings_); }

HotReloader::HotReloader(ReloadTarget& target, FileWatchOptions watch)
    : target_(target), watcher_(watch) {}

Status HotReloader::load() {
  (void)run({});
  if (!errors_.empty()) return errors_;
  return Ok{};
}

void HotReloader::rewatch() {
  // The last good chain's files, the target's, and the files the errors point at (a file that
  // failed to parse may not be in the last good set yet, e.g. a new include).
  std::vector<std::string> files = target_.chainRenderer().chain().files;
  for (std::string& f : target_.extraFiles()) files.push_back(std::move(f));
  for (const Error& e : errors_)
    if (!e.loc.file.empty() && e.loc.file.front() != '<') files.push_back(e.loc.file);
  (void)watcher_.watch(files);  // fails only when inotify is required; polling needs nothing
}

Status HotReloader::invalidateTextures(const std::vector<std::string>& changed, bool* any) {
  Errors errors;
  std::vector<std::string> paths;
  for (const effect::TextureAsset& t : target_.chainRenderer().chain().textures) {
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
      const Errors located = atNamingSite(readable.errors(), t.path, t.namedAt);
      errors.insert(errors.end(), located.begin(), located.end());
      continue;
    }
    paths.push_back(t.path);
  }
  if (!errors.empty()) return errors;
  for (const std::string& p : paths) target_.chainRenderer().executor().invalidateTexture(p);
  *any = !paths.empty();
  return Ok{};
}

HotReloadResult HotReloader::run(const std::vector<std::string>& changed) {
  HotReloadResult r;
  r.changed = changed;
  r.reloaded = true;
  ++reloads_;
  ChainRenderer& renderer = target_.chainRenderer();
  const uint64_t compilesBefore = renderer.executor().stats().programCompiles;
  bool invalidated = false;
  Status st = running_ ? invalidateTextures(r.changed, &invalidated) : Status(Ok{});
  if (st) st = target_.reload({r.changed, invalidated}, &r.uniformsOnly);
  if (st) {
    errors_.clear();
    running_ = true;
  } else {
    errors_ = st.errors();
    r.ok = false;
    r.uniformsOnly = false;
    // Invalidated textures left the running plan with deleted names: re-prepare it, which
    // uploads them again from files already checked to decode.
    if (invalidated && running_)
      (void)renderer.executor().prepare(renderer.plan(), renderer.chain(),
                                        target_.executorOptions());
  }
  r.programCompiles = renderer.executor().stats().programCompiles - compilesBefore;
  rewatch();
  return r;
}

HotReloadResult HotReloader::reload(const std::vector<std::string>& changedPaths) {
  std::vector<std::string> changed;
  for (const std::string& p : changedPaths) changed.push_back(FileWatcher::normalize(p));
  if (changed.empty()) return {};
  return run(changed);
}

HotReloadResult HotReloader::reloadNow() { return run({}); }

HotReloadResult HotReloader::update() { return reload(watcher_.poll()); }

}  // namespace fx::gl
