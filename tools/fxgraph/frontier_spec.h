// A speed-against-error spec (docs/speed-vs-error.md, "Spec files"): one chain, the settings to
// compare (parameter overrides, execution mode, fusion, tiling, precision, compute shape), the
// reference their outputs are measured against, and the input. `fxgraph frontier` runs it.
//
//   {"chain": "../chains/bench/gaussian_sigma4.json", "size": [512, 512],
//    "reference": {"setting": "exact"}, "default": "exact",
//    "settings": [{"label": "exact"}, {"label": "3 sigma", "params": {"gaussian_blur": {...}}}]}
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/image_compare.h"
#include "engine/core/json_doc.h"
#include "engine/effect/program.h"

namespace fx::cli {

struct FrontierSetting {
  std::string label;
  json::Value params = json::Value::object();  // {INSTANCE: {PARAM: VALUE}} over the chain's
  std::optional<effect::PassMode> mode;
  std::optional<bool> fuse, tile, fp32;
  std::string shape;  // compute shape, "" for each pass's default
  SourceLoc loc;
};

// The metric whose Pareto front the report draws against time.
enum class FrontMetric { rmse, max_abs, max_steps, ssim };

struct FrontierSpec {
  std::string file;
  std::string description;
  json::Value chain;      // the chain's JSON, read from its file or written inline
  std::string chainPath;  // the chain's file, or the spec's for an inline chain: relative paths
  std::string scene;      // glTF scene rendered as scene.color; "" renders on the input
  std::string input;      // image file; "" is noise in [noise[0], noise[1])
  double time = 0;        // animation time of the frame compared (and of the first timed one)
  float noise[2] = {0.0f, 1.0f};
  int width = 256, height = 256;
  DisplayEncoding display = DisplayEncoding::srgb;
  int referenceSetting = -1;   // the self-reference: this setting rendered in fp32
  std::string referenceImage;  // or an image file (a CPU reference), with its name
  std::string referenceName;
  int defaultSetting = 0;
  FrontMetric front = FrontMetric::rmse;
  std::vector<FrontierSetting> settings;
};

[[nodiscard]] Result<FrontierSpec> readFrontierSpec(const std::string& path);

// The chain JSON that runs `setting`: its params merged into the entries they name. With
// `reference`, the output is rgba32f so that the reference is not quantised.
[[nodiscard]] Result<std::string> settingChainText(const FrontierSpec& spec,
                                                   const FrontierSetting& setting, bool reference);

[[nodiscard]] const char* frontMetricName(FrontMetric metric);

}  // namespace fx::cli
