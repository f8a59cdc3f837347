#include "tools/fxgraph/gpu_args.h"

namespace fx::cli {

gl::RenderSettings GpuArgs::settings() const {
  gl::RenderSettings s;
  s.input = input;
  s.width = size.width;
  s.height = size.height;
  s.expand.mode = mode == "compute"    ? effect::PassMode::compute
                  : mode == "fragment" ? effect::PassMode::fragment
                                       : effect::PassMode::auto_;
  s.expand.fp32 = precision == "fp32";
  if (auto shape = effect::parseComputeShape(computeShape)) s.expand.shape = *shape;
  s.expand.fuse = !noFuse;
  s.expand.tile = !noTile;
  s.expand.levels = !noLevels;
  s.alias = alias;
  return s;
}

void addGpuOptions(CLI::App& app, GpuArgs& args) {
  app.add_option("--input", args.input,
                 "Input image (PNG, HDR or PFM) used as the scene colour instead of a scene")
      ->type_name("IMAGE");
  addSizeOption(app, args.size,
                "Render size; default: the input image's size, or with a scene 1920 wide at its "
                "camera's aspect");
  app.add_option("--mode", args.mode,
                 "Run every pass as compute or as fragment (default auto: compute, fragment "
                 "where a pass needs it)")
      ->check(CLI::IsMember({"auto", "compute", "fragment"}));
  app.add_option("--precision", args.precision,
                 "fp16 (the effects' own formats) or fp32 (16-bit float intermediates promoted)")
      ->check(CLI::IsMember({"fp16", "fp32"}));
  addNoFuseFlag(app, args.noFuse);
  addNoTileFlag(app, args.noTile);
  addNoLevelsFlag(app, args.noLevels);
  addAliasOption(app, args.alias);
  app.add_option("--compute-shape", args.computeShape,
                 "Workgroup size and pixels per thread of every compute pass, GXxGY[xP], e.g. "
                 "32x8x2 (default " +
                     effect::computeShapeName(effect::kDefaultComputeShape) +
                     ", tiled passes the tile table's; docs/benchmarks.md has the measurements)")
      ->check([](const std::string& v) {
        return effect::parseComputeShape(v) ? std::string()
                                            : "expected GXxGY or GXxGYxP: at most 1024 threads, "
                                              "P from 1 to 8";
      })
      ->type_name("SHAPE");
}

gl::SceneRenderSettings SceneArgs::settings(const GpuArgs& gpu) const {
  gl::SceneRenderSettings s;
  s.render = gpu.settings();
  s.scene = scene;
  s.renderer.camera = camera;
  s.renderer.ambient = ambient;
  return s;
}

void addSceneOptions(CLI::App& app, SceneArgs& args) {
  app.add_option("--scene", args.scene,
                 "glTF scene (.gltf or .glb) rendered as the scene buffers; default: the "
                 "chain's \"scene\", unless --input is given")
      ->type_name("FILE");
  app.add_option("--camera", args.camera,
                 "Index of the scene's camera (default: its first camera, else a camera that "
                 "frames the scene)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  app.add_option("--time", args.time,
                 "Animation time of the first frame in seconds; each next frame is 1/60 s later")
      ->type_name("T");
  app.add_option("--ambient", args.ambient,
                 "Constant ambient radiance lighting every surface (docs/shading.md); default: "
                 "the scene's, 0.03 with the file's lights and 0.1 without")
      ->check(CLI::Range(0.0, 1000.0))
      ->type_name("L");
}

}  // namespace fx::cli
