// fxgraph render CHAIN [--scene FILE] [--camera N] [--time T] [--input IMAGE] [--size WxH]
//                      [--frames N] [--out FILE.png] [--out-float FILE.pfm] [--hdr FILE.hdr]
//                      [--mode compute|fragment] [--precision fp16|fp32] [--resource NAME]
//
// Renders headless through EGL: no display, no window. The scene pass renders --scene or the
// chain's "scene"; with neither, or with --input, the input image is the scene colour.
#include <unistd.h>

#include <cstdio>
#include <memory>

#include "engine/core/image.h"
#include "engine/gl/context.h"
#include "engine/gl/scene/scene_chain_renderer.h"
#include "tools/fxgraph/command.h"
#include "tools/fxgraph/gpu_args.h"
#include "tools/fxgraph/plan_input.h"

namespace fx::cli {
namespace {

struct RenderArgs {
  std::string chain;
  GpuArgs gpu;
  SceneArgs scene;
  int frames = 1;
  std::string out, outFloat, hdr, resource = "output";
};

void progress(int done, int total) {
  static const bool tty = isatty(fileno(stderr));
  if (!tty || total < 10) return;
  constexpr int kWidth = 40;
  const int filled = done * kWidth / total;
  std::fprintf(stderr, "\r[%.*s%*s] %d/%d", filled, "########################################",
               kWidth - filled, "", done, total);
  if (done == total) std::fputc('\n', stderr);
}

int run(const RenderArgs& args) {
  auto context = gl::HeadlessContext::create();
  if (!context) return reportErrors(context.errors());
  gl::SceneChainRenderer renderer;
  if (Status st = renderer.load(args.chain, args.scene.settings(args.gpu)); !st)
    return reportChainFailure(
        effect::ChainSource::file(args.chain),
        [&](const effect::Chain& chain) { return renderer.wantedScene(chain); }, st.errors());
  for (const auto& w : renderer.warnings()) std::fprintf(stderr, "%s\n", w.str().c_str());
  if (renderer.scene())  // already "file: warning: message"
    for (const std::string& w : renderer.scene()->warnings) std::fprintf(stderr, "%s\n", w.c_str());

  const double dt = 1.0 / 60.0;
  for (int f = 0; f < args.frames; ++f) {
    renderer.renderFrame(args.scene.time + f * dt, dt);
    progress(f + 1, args.frames);
  }
  gl::Executor& ex = renderer.executor();
  const std::string& what = args.resource;
  const bool wantFloat = !args.outFloat.empty() || !args.hdr.empty();
  const int index = ex.plan().findResource(what);
  const graph::PlanResource* res = index >= 0 ? &ex.plan().resources[size_t(index)] : nullptr;
  const bool bytes = res && res->format == graph::Format::rgba8;
  // The file has the resource's size, which differs from the render's for a scaled resource.
  const int width = res ? res->width : renderer.width();
  const int height = res ? res->height : renderer.height();
  // An rgba8 resource holds 8-bit values: the float files get them as they are, in [0, 1].
  if (wantFloat && bytes)
    std::fprintf(stderr,
                 "fxgraph: warning: '%s' is rgba8, so --out-float and --hdr write its 8-bit "
                 "values, clamped to [0, 1]; name a float resource with --resource (see "
                 "`fxgraph plan CHAIN`) for unclamped values\n",
                 what.c_str());
  Image floats;
  if (wantFloat || (!args.out.empty() && what != graph::kOutput)) {
    auto img = ex.readImage(what);
    if (!img) return reportErrors(img.errors());
    floats = std::move(img.value());
  }
  std::string out = args.out;
  if (out.empty() && !wantFloat) out = "out.png";
  if (!out.empty()) {
    Status st = Ok{};
    if (bytes) {
      auto px = ex.readRgba8(what);
      if (!px) return reportErrors(px.errors());
      st = savePng(out, width, height, px->data(), true);
    } else {
      if (floats.rgba.empty()) floats = ex.readImage(what).value();
      st = savePng(out, floats, false);
    }
    if (!st) return reportErrors(st.errors());
    // A float resource goes into the PNG as linear values clamped to [0, 1], not encoded to
    // sRGB: what the pass computed, as a debugging view; the message says so.
    std::printf("wrote %s (%dx%d, %s after %d frame%s%s)\n", out.c_str(), width, height,
                what.c_str(), args.frames, args.frames == 1 ? "" : "s",
                bytes ? "" : "; linear values clamped to [0, 1], not sRGB-encoded");
  }
  if (!args.outFloat.empty()) {
    if (Status st = savePfm(args.outFloat, floats); !st) return reportErrors(st.errors());
    std::printf("wrote %s\n", args.outFloat.c_str());
  }
  if (!args.hdr.empty()) {
    if (Status st = saveHdr(args.hdr, floats); !st) return reportErrors(st.errors());
    std::printf("wrote %s\n", args.hdr.c_str());
  }
  return kOk;
}

}  // namespace

Command registerRender(CLI::App& root) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* app =
      root.add_subcommand("render", "Render a chain headless through EGL to image files");
  app->add_option("CHAIN", args->chain, "Chain file (docs/effect-format.md)")->required();
  addGpuOptions(*app, args->gpu);
  addSceneOptions(*app, args->scene);
  app->add_option("--frames", args->frames, "Frames to run, so feedback effects converge")
      ->check(CLI::Range(1, 1000000));
  app->add_option("--out", args->out, "PNG of the result (default out.png)")
      ->type_name("FILE.png")
      // The other formats have options of their own; a PNG named .pfm would mislead.
      ->check([](const std::string& v) {
        const bool png = v.size() >= 4 && v.compare(v.size() - 4, 4, ".png") == 0;
        return png ? std::string()
                   : "--out writes a PNG and needs a .png name: use --out-float FILE.pfm or "
                     "--hdr FILE.hdr for floats";
      });
  app->add_option("--out-float", args->outFloat, "Exact fp32 PFM of the result")
      ->type_name("FILE.pfm");
  app->add_option("--hdr", args->hdr, "Radiance HDR of the result")->type_name("FILE.hdr");
  app->add_option("--resource", args->resource,
                  "Write this plan resource instead of 'output' (see `fxgraph plan CHAIN`); a "
                  "float one goes into --out's PNG as linear values clamped to [0, 1], not "
                  "sRGB-encoded");
  return Command{app, [args] { return run(*args); }};
}

}  // namespace fx::cli
