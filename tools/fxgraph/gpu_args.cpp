#include "tools/fxgraph/gpu_args.h"

namespace fx::cli {

gl::RenderSettings GpuArgs::settings() const {
  gl::RenderSettings s;
  s.input = input;
  s.width = size.width;
  s.height = size.height;
  s.mode = mode == "compute"    ? effect::PassMode::compute
           : mode == "fragment" ? effect::PassMode::fragment
                                : effect::PassMode::auto_;
  s.fp32 = precision == "fp32";
  return s;
}

void addGpuOptions(CLI::App& app, GpuArgs& args) {
  app.add_option("--input", args.input, "Input image (PNG, HDR or PFM) used as the scene colour")
      ->type_name("IMAGE");
  addSizeOption(app, args.size, "Render size; default: the input image's size");
  app.add_option("--mode", args.mode,
                 "Run every pass as compute or as fragment (default auto: compute, fragment "
                 "where a pass needs it)")
      ->check(CLI::IsMember({"auto", "compute", "fragment"}));
  app.add_option("--precision", args.precision,
                 "fp16 (the effects' own formats) or fp32 (16-bit float intermediates promoted)")
      ->check(CLI::IsMember({"fp16", "fp32"}));
}

}  // namespace fx::cli
