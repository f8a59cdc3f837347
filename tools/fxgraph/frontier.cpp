// fxgraph frontier SPEC [--size WxH] [--frames N] [--json] [--out-dir DIR]
//
// Speed against error (docs/speed-vs-error.md): for every setting of a spec (frontier_spec.h),
// on this GPU in this run, the median GPU time of its passes (the bench's method) and the error
// of the frame at the spec's time against the spec's reference, both read back from this GPU; then
// which settings are on the Pareto front of time against the spec's metric. On llvmpipe the errors
// are exact and the times are CPU wall times, not comparable with a GPU's.
#include <glad/gl.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/core/error_ids.h"
#include "engine/gl/chain_renderer.h"
#include "engine/gl/context.h"
#include "engine/gl/scene/scene_chain_renderer.h"
#include "tools/fxgraph/bench_measure.h"
#include "tools/fxgraph/command.h"
#include "tools/fxgraph/frontier_spec.h"

namespace fx::cli {
namespace {

struct FrontierArgs {
  std::string spec;
  SizeArg size;
  int frames = 30;
  bool json = false;
  std::string outDir;
};

struct SettingResult {
  std::string label;
  RunTiming timing;
  // The chain's passes and, apart, the scene pass: the same in every setting, so it is left out
  // of the time the settings are compared by.
  double ms = 0, sceneMs = 0;
  ImageError error;
  bool pareto = false;
};

gl::RenderSettings renderSettings(const FrontierSpec& spec, const FrontierSetting& s,
                                  bool reference, const Image& noise) {
  gl::RenderSettings rs;
  rs.width = spec.width;
  rs.height = spec.height;
  rs.expand.mode = s.mode.value_or(effect::PassMode::auto_);
  rs.expand.fuse = s.fuse.value_or(true);
  rs.expand.tile = s.tile.value_or(true);
  rs.expand.fp32 = reference || s.fp32.value_or(false);
  if (auto shape = effect::parseComputeShape(s.shape)) rs.expand.shape = *shape;
  rs.timers = true;
  if (spec.input.empty())
    rs.inputImage = noise;
  else
    rs.input = spec.input;
  return rs;
}

// Loads one setting, renders the frame at `time` (after the one before it) and reads the
// output, then (frames > 0) times it.
template <class Renderer, class Settings>
Status runOn(Renderer& r, const effect::ChainSource& source, const Settings& settings, double time,
             int frames, const std::string& label, Image* output, RunTiming* timing) {
  if (Status st = r.load(source, settings); !st) return st;
  // Two frames, so that velocity and history have a previous frame to differ from.
  r.renderFrame(time - 1 / 60.0, 1 / 60.0);
  r.renderFrame(time, 1 / 60.0);
  Result<Image> img = r.executor().readImage(graph::kOutput);
  if (!img) return img.errors();
  *output = std::move(img.value());
  if (frames > 0)
    *timing = measure(
        r.executor(), [&](double t) { r.renderFrame(time + t, 1 / 60.0); }, frames, label);
  return Ok{};
}

Status runSetting(const FrontierSpec& spec, const FrontierSetting& s, bool reference, int frames,
                  const Image& noise, Image* output, RunTiming* timing) {
  Result<std::string> text = settingChainText(spec, s, reference);
  if (!text) return text.errors();
  const effect::ChainSource source = effect::ChainSource::text(text.value(), spec.chainPath);
  const gl::RenderSettings rs = renderSettings(spec, s, reference, noise);
  if (spec.scene.empty()) {
    gl::ChainRenderer r;
    return runOn(r, source, rs, spec.time, frames, s.label, output, timing);
  }
  gl::SceneRenderSettings ss;
  ss.render = rs;
  ss.scene = spec.scene;
  gl::SceneChainRenderer r;
  return runOn(r, source, ss, spec.time, frames, s.label, output, timing);
}

double frontValue(const ImageError& e, FrontMetric metric) {
  switch (metric) {
    case FrontMetric::max_abs: return e.maxAbs;
    case FrontMetric::max_steps: return e.maxSteps;
    case FrontMetric::ssim: return 1.0 - e.ssim;
    case FrontMetric::rmse: break;
  }
  return e.rmse;
}

// A setting is on the front when no other is at least as fast and at least as accurate, and
// strictly better in one of the two.
void markPareto(std::vector<SettingResult>& results, FrontMetric metric) {
  for (SettingResult& a : results) {
    a.pareto = true;
    for (const SettingResult& b : results) {
      const double ta = a.ms, tb = b.ms;
      const double ea = frontValue(a.error, metric), eb = frontValue(b.error, metric);
      if (&a != &b && tb <= ta && eb <= ea && (tb < ta || eb < ea)) a.pareto = false;
    }
  }
}

// JSON has no infinity: an exact match's PSNR and a broken output's errors are written as null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json resultJson(const SettingResult& r, bool isDefault, bool isReference) {
  const ImageError& e = r.error;
  return {{"label", r.label},
          {"default", isDefault},
          {"reference", isReference},
          {"pareto", r.pareto},
          {"total_ms", r.ms},
          {"scene_ms", r.sceneMs},
          {"frame_ms", r.timing.frameMs},
          {"passes", r.timing.passes.size()},
          {"max_abs", number(e.maxAbs)},
          {"rmse", number(e.rmse)},
          {"psnr_db", number(e.psnr)},
          {"max_steps", e.maxSteps},
          {"over_one_step", e.overOneStep},
          {"ssim", e.ssim},
          {"non_finite", e.nonFinite}};
}

void printTable(const FrontierSpec& spec, const std::vector<SettingResult>& results) {
  std::printf("  %-28s %10s %10s %10s %10s %8s %6s %8s %8s  %s\n", "setting", "time ms", "max abs",
              "RMSE", "PSNR dB", "steps", ">1", "SSIM", "passes", "");
  for (size_t i = 0; i < results.size(); ++i) {
    const SettingResult& r = results[i];
    const ImageError& e = r.error;
    std::vector<std::string> marks;
    if (r.pareto) marks.push_back("front");
    if (int(i) == spec.defaultSetting) marks.push_back("default");
    if (int(i) == spec.referenceSetting) marks.push_back("reference in fp32");
    std::string joined;
    for (const std::string& m : marks) joined += (joined.empty() ? "" : ", ") + m;
    std::printf("  %-28s %10.4f %10.3g %10.3g %10.2f %8d %5.1f%% %8.5f %8zu  %s\n", r.label.c_str(),
                r.ms, e.maxAbs, e.rmse, e.psnr, e.maxSteps, 100.0 * e.overOneStep, e.ssim,
                r.timing.passes.size(), joined.c_str());
  }
}

Status writeOutput(const std::string& dir, const std::string& label, const Image& img) {
  std::string name;
  for (char ch : label) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  return savePfm(dir + "/" + name + ".pfm", img);
}

Result<Image> reference(const FrontierSpec& spec, const Image& noise) {
  if (spec.referenceSetting >= 0) {
    Image ref;
    RunTiming unused;
    const FrontierSetting& s = spec.settings[size_t(spec.referenceSetting)];
    if (Status st = runSetting(spec, s, true, 0, noise, &ref, &unused); !st) return st.errors();
    return ref;
  }
  Result<Image> img = loadImage(spec.referenceImage, ColorSpace::raw);
  if (!img) return img.errors();
  if (img->width != spec.width || img->height != spec.height)
    return makeError(ErrorId::frontier_reference_size, {spec.referenceImage, 0, 0},
                     "the reference is " + std::to_string(img->width) + "x" +
                         std::to_string(img->height) + ", the settings render " +
                         std::to_string(spec.width) + "x" + std::to_string(spec.height));
  return img;
}

int run(const FrontierArgs& args) {
  Result<FrontierSpec> read = readFrontierSpec(args.spec);
  if (!read) return reportErrors(read.errors());
  FrontierSpec spec = std::move(read.value());
  if (args.size.width > 0) {
    spec.width = args.size.width;
    spec.height = args.size.height;
  }
  auto context = gl::HeadlessContext::create({"auto", false});
  if (!context) return reportErrors(context.errors());
  const Image noise = noiseImage(spec.width, spec.height, spec.noise[0], spec.noise[1]);
  Result<Image> ref = reference(spec, noise);
  if (!ref) return reportErrors(ref.errors());
  std::vector<SettingResult> results;
  for (const FrontierSetting& s : spec.settings) {
    SettingResult r;
    r.label = s.label;
    Image out;
    if (Status st = runSetting(spec, s, false, args.frames, noise, &out, &r.timing); !st)
      return reportErrors(st.errors());
    for (const PassTiming& p : r.timing.passes)
      (p.kind == graph::PassKind::scene ? r.sceneMs : r.ms) += p.ms;
    r.error = compareImages(out, ref.value(), spec.display).value_or(ImageError{});
    if (!args.outDir.empty())
      if (Status st = writeOutput(args.outDir, s.label, out); !st) return reportErrors(st.errors());
    results.push_back(std::move(r));
  }
  markPareto(results, spec.front);
  const gl::ContextInfo& info = context.value()->info();
  const std::string refName =
      spec.referenceSetting >= 0
          ? "self-reference: '" + spec.settings[size_t(spec.referenceSetting)].label + "' in fp32"
          : spec.referenceName + " (" + spec.referenceImage + ")";
  if (args.json) {
    nlohmann::json j = {{"spec", spec.file},
                        {"description", spec.description},
                        {"renderer", info.renderer},
                        {"version", info.version},
                        {"size", {spec.width, spec.height}},
                        {"frames", args.frames},
                        {"reference", refName},
                        {"metric", frontMetricName(spec.front)},
                        {"display", spec.display == DisplayEncoding::srgb ? "srgb" : "encoded"}};
    for (size_t i = 0; i < results.size(); ++i)
      j["settings"].push_back(
          resultJson(results[i], int(i) == spec.defaultSetting, int(i) == spec.referenceSetting));
    std::printf("%s\n", j.dump(2).c_str());
    return kOk;
  }
  std::printf("%s: %dx%d on %s; %d timed frames; reference: %s; front by %s\n", spec.file.c_str(),
              spec.width, spec.height, info.renderer.c_str(), args.frames, refName.c_str(),
              frontMetricName(spec.front));
  printTable(spec, results);
  return kOk;
}

}  // namespace

Command registerFrontier(CLI::App& root) {
  auto args = std::make_shared<FrontierArgs>();
  CLI::App* app = root.add_subcommand(
      "frontier", "Speed against error: time and error of each setting of a spec, Pareto front");
  app->add_option("SPEC", args->spec, "Frontier spec (docs/speed-vs-error.md)")->required();
  addSizeOption(*app, args->size, "Render size; default: the spec's size, else 256x256");
  app->add_option("--frames", args->frames, "Timed frames per setting (after 5 warm-up frames)")
      ->check(CLI::Range(1, 100000));
  app->add_flag("--json", args->json, "Print JSON instead of a table");
  app->add_option("--out-dir", args->outDir, "Write each setting's output there as PFM")
      ->type_name("DIR");
  return Command{app, [args] { return run(*args); }};
}

}  // namespace fx::cli
