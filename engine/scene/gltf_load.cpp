// loadGltf: read the file, check its JSON (with locations), let tinygltf load buffers and
// images through confined file callbacks, then convert its model into ours step by step.
// Nothing throws out of here: tinygltf's and our own exceptions become errors.
#include <filesystem>
#include <sstream>

#include "engine/scene/gltf_internal.h"

namespace fx::scene {

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    // tinygltf quotes whole data URIs in some messages: keep them readable.
    if (line.size() > 160) line = line.substr(0, 157) + "...";
    if (!line.empty()) out.push_back("glTF: " + line);
  }
  return out;
}

// " ('file.png')" for an image with a file URI, else "".
std::string imageFile(const detail::Context& ctx, int image) {
  std::optional<json::Node> uri = ctx.node(detail::ptr("images", size_t(image)) + "/uri");
  if (!uri || !uri->isString()) return "";
  const std::string s = uri->value().get<std::string>();
  return s.rfind("data:", 0) == 0 ? "" : " ('" + s + "')";
}

Result<Scene> load(const std::string& path, const LoadOptions& options) {
  auto src = detail::readSource(path);
  if (!src) return src.errors();
  auto doc = json::Document::parse(src->jsonText, path);
  if (!doc) return doc.errors();

  Scene scene;
  scene.file = path;
  detail::Context ctx;
  ctx.path = path;
  std::error_code ec;
  const auto folder = std::filesystem::absolute(path, ec).parent_path();
  ctx.root = std::filesystem::weakly_canonical(folder, ec).string();
  if (ec)
    return makeError(ErrorId::gltf_load_failed, SourceLoc{path},
                     "cannot resolve the asset's folder: " + ec.message());
  ctx.doc = &doc.value();
  ctx.options = options;
  ctx.binary = src->binary;
  ctx.fileBytes = src->bytes.size();
  ctx.warnings = &scene.warnings;
  if (Status s = detail::precheck(ctx); !s) return s.errors();

  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(detail::confinedFs(&ctx.root));
  detail::ImageDecoding decoding;
  decoding.decode = options.decodeImages;
  loader.SetImageLoader(&detail::decodeImage, &decoding);
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = src->binary
                      ? loader.LoadBinaryFromMemory(&model, &err, &warn, src->bytes.data(),
                                                    unsigned(src->bytes.size()), ctx.root)
                      : loader.LoadASCIIFromString(&model, &err, &warn, src->jsonText.data(),
                                                   unsigned(src->jsonText.size()), ctx.root);
  for (const std::string& w : lines(warn)) ctx.warn(w);
  if (ok)  // tinygltf also reports some problems it loads past (GLB padding) as errors
    for (const std::string& e : lines(err)) ctx.warn(e);
  if (!ok && !decoding.failures.empty()) {  // at the image, naming its file
    Errors errors;
    for (const detail::ImageDecoding::Failure& f : decoding.failures)
      errors.push_back(
          ctx.error(ErrorId::gltf_image_invalid, detail::ptr("images", size_t(f.image)),
                    "image " + std::to_string(f.image) + imageFile(ctx, f.image) + " " + f.why));
    return errors;
  }
  if (!ok) {
    Errors errors;
    for (const std::string& e : lines(err))
      errors.push_back(makeError(ErrorId::gltf_load_failed, SourceLoc{path}, e));
    if (errors.empty())
      errors.push_back(makeError(ErrorId::gltf_load_failed, SourceLoc{path},
                                 "tinygltf could not load the file and gave no reason"));
    return errors;
  }
  ctx.model = &model;

  using Step = Status (*)(const detail::Context&, Scene&);
  const Step steps[] = {&detail::convertImages,           &detail::convertMaterials,
                        &detail::convertMeshes,           &detail::convertNodes,
                        &detail::convertCamerasAndLights, &detail::convertSkins,
                        &detail::convertAnimations,       &detail::buildInstances};
  for (Step step : steps)
    if (Status s = step(ctx, scene); !s) return s.errors();
  detail::computeBoundsAndDefaults(scene);
  return scene;
}

}  // namespace

Result<Scene> loadGltf(const std::string& path, const LoadOptions& options) {
  try {
    return load(path, options);
  } catch (const std::bad_alloc&) {
    return makeError(ErrorId::gltf_load_failed, SourceLoc{path},
                     "out of memory while loading the scene");
  } catch (const std::exception& e) {
    return makeError(ErrorId::gltf_load_failed, SourceLoc{path},
                     std::string("cannot load the scene: ") + e.what());
  } catch (...) {
    return makeError(ErrorId::gltf_load_failed, SourceLoc{path},
                     "cannot load the scene: unknown failure");
  }
}

}  // namespace fx::scene
