// An input image as a chain's scene.color (--input, the chain's "input", or pixels from memory):
// the SceneSource of a chain without a scene. Its size is the default render size; before a
// prepare it is resampled to the plan's size and uploaded as the executor's scene.color.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/image.h"
#include "engine/gl/scene_pass.h"
#include "engine/graph/format.h"

namespace fx::gl {

class ImageSource final : public SceneSource {
 public:
  // Pixels held in memory (`path` ""), or those of the file `path`. `format`: the texture's.
  ImageSource(Image image, std::string path, graph::Format format)
      : image_(std::move(image)), path_(std::move(path)), format_(format) {}
  // Reads an image file (PNG, HDR, PFM) into linear values; with `size`, resampled to it as the
  // file is decoded (the render size, when the caller knows it: loadImage says why).
  [[nodiscard]] static Result<std::unique_ptr<ImageSource>> load(const std::string& path,
                                                                 graph::Format format,
                                                                 ImageSize size = {});

  [[nodiscard]] int defaultWidth() const override { return image_.width; }
  [[nodiscard]] int defaultHeight(int) const override { return image_.height; }
  // The image file; none for pixels given in memory.
  [[nodiscard]] std::vector<std::string> files() const override;
  void attach(Executor& executor, const graph::Plan& plan) override;

 private:
  Image image_;
  std::string path_;
  graph::Format format_;
};

}  // namespace fx::gl
