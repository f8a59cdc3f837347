#include "engine/gl/image_source.h"

#include "engine/core/image_resize.h"
#include "engine/gl/executor.h"

namespace fx::gl {

Result<std::unique_ptr<ImageSource>> ImageSource::load(const std::string& path,
                                                       graph::Format format, ImageSize size) {
  Result<Image> image = loadImage(path, ColorSpace::srgb_to_linear, size);
  if (!image) return image.errors();
  return std::make_unique<ImageSource>(std::move(image.value()), path, format);
}

std::vector<std::string> ImageSource::files() const {
  if (path_.empty()) return {};
  return {path_};
}

void ImageSource::attach(Executor& executor, const graph::Plan& plan) {
  if (image_.width != plan.width || image_.height != plan.height)
    executor.setImportImage(graph::kSceneColor, resizeBilinear(image_, plan.width, plan.height),
                            format_);
  else
    executor.setImportImage(graph::kSceneColor, image_, format_);
  executor.setSceneRenderer(nullptr);
}

}  // namespace fx::gl
