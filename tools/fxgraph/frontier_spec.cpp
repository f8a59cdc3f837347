#include "tools/fxgraph/frontier_spec.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "engine/core/error_ids.h"
#include "engine/core/json_read.h"
#include "engine/effect/chain.h"
#include "engine/effect/compute_shape.h"

namespace fx::cli {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string_view> kSpecKeys = {"description", "chain",  "scene",    "input",
                                                 "time",        "size",   "display",  "reference",
                                                 "default",     "metric", "settings", "$schema"};
const std::vector<std::string_view> kSettingKeys = {"label", "params",    "mode", "fuse",
                                                    "tile",  "precision", "shape"};

std::string relativeTo(const std::string& file, const std::string& path) {
  return (fs::path(file).parent_path() / path).lexically_normal().string();
}

Result<FrontierSetting> readSetting(const json::Node& node) {
  json::Collector c;
  c.check(json::expectObject(node));
  if (!c.ok()) return c.release();
  c.check(json::checkKeys(node, kSettingKeys, "setting"));
  FrontierSetting s;
  s.loc = node.loc();
  if (auto label = c.take(json::getRequired<std::string>(node, "label", "setting")))
    s.label = *label;
  if (auto params = node.find("params")) {
    if (c.check(json::expectObject(*params))) s.params = params->value();
    for (const json::Node& entry : params->children()) c.check(json::expectObject(entry));
  }
  if (auto mode = node.find("mode")) {
    if (auto m = c.take(json::getChoice(*mode, {"auto", "compute", "fragment"}, "mode")))
      s.mode = effect::PassMode(*m);
  }
  if (auto fuse = node.find("fuse")) s.fuse = c.take(json::get<bool>(*fuse));
  if (auto tile = node.find("tile")) s.tile = c.take(json::get<bool>(*tile));
  if (auto precision = node.find("precision")) {
    if (auto p = c.take(json::getChoice(*precision, {"fp16", "fp32"}, "precision")))
      s.fp32 = *p == 1;
  }
  if (auto shape = node.find("shape")) {
    if (auto text = c.take(json::get<std::string>(*shape))) {
      if (effect::parseComputeShape(*text))
        s.shape = *text;
      else
        c.add(shape->error(ErrorId::json_type, "expected a compute shape GXxGY or GXxGYxP"));
    }
  }
  if (!c.ok()) return c.release();
  return s;
}

// The index of the setting labelled by the string at `node`.
Result<int> settingIndex(const FrontierSpec& spec, const json::Node& node) {
  Result<std::string> label = json::get<std::string>(node);
  if (!label) return label.errors();
  for (size_t i = 0; i < spec.settings.size(); ++i)
    if (spec.settings[i].label == label.value()) return int(i);
  return node.error(ErrorId::frontier_unknown_setting,
                    "no setting is labelled '" + label.value() + "'");
}

Status readReference(const json::Node& root, FrontierSpec& spec) {
  Result<json::Node> ref = json::require(root, "reference", "frontier spec");
  if (!ref) return ref.errors();
  json::Collector c;
  c.check(json::checkKeys(ref.value(), {"setting", "image", "name"}, "reference"));
  if (auto setting = ref->find("setting")) {
    if (auto i = c.take(settingIndex(spec, *setting))) spec.referenceSetting = *i;
  } else if (auto image = ref->find("image")) {
    if (auto path = c.take(json::get<std::string>(*image)))
      spec.referenceImage = relativeTo(spec.file, *path);
    if (auto name = c.take(json::getOr<std::string>(ref.value(), "name", "reference image")))
      spec.referenceName = *name;
  } else {
    c.add(ref->error(ErrorId::json_missing_key, "reference needs 'setting' or 'image'"));
  }
  if (!c.ok()) return c.release();
  return Ok{};
}

Status readChain(const json::Node& root, FrontierSpec& spec) {
  Result<json::Node> chain = json::require(root, "chain", "frontier spec");
  if (!chain) return chain.errors();
  if (chain->isObject()) {
    spec.chain = chain->value();
    spec.chainPath = spec.file;
    return Ok{};
  }
  Result<std::string> path = json::get<std::string>(chain.value());
  if (!path) return path.errors();
  spec.chainPath = relativeTo(spec.file, path.value());
  Result<json::Document> doc = json::Document::load(spec.chainPath);
  if (!doc) return doc.errors();
  spec.chain = doc->root().value();
  return Ok{};
}

void readInput(const json::Node& root, FrontierSpec& spec, json::Collector& c) {
  if (auto scene = root.find("scene"))
    if (auto path = c.take(json::get<std::string>(*scene)))
      spec.scene = relativeTo(spec.file, *path);
  auto input = root.find("input");
  if (!input) return;
  if (input->isString()) {
    spec.input = relativeTo(spec.file, input->value().get<std::string>());
    return;
  }
  c.check(json::checkKeys(*input, {"noise"}, "input"));
  if (auto range = input->find("noise")) {
    const json::Value& v = range->value();
    if (v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number() && v[0] < v[1]) {
      spec.noise[0] = v[0].get<float>();
      spec.noise[1] = v[1].get<float>();
    } else {
      c.add(range->error(ErrorId::json_type, "expected [low, high] with low < high"));
    }
  }
}

void readSize(const json::Node& root, FrontierSpec& spec, json::Collector& c) {
  auto size = root.find("size");
  if (!size) return;
  const json::Value& v = size->value();
  if (v.is_array() && v.size() == 2 && v[0].is_number_integer() && v[1].is_number_integer() &&
      v[0] >= 1 && v[1] >= 1 && v[0] <= kMaxImageSide && v[1] <= kMaxImageSide) {
    spec.width = v[0].get<int>();
    spec.height = v[1].get<int>();
  } else {
    c.add(size->error(ErrorId::json_type,
                      "expected [width, height], each from 1 to " + std::to_string(kMaxImageSide)));
  }
}

void readSettings(const json::Node& root, FrontierSpec& spec, json::Collector& c) {
  auto settings = root.find("settings");
  if (!settings || !settings->isArray() || settings->size() == 0) {
    c.add((settings ? *settings : root)
              .error(ErrorId::frontier_no_settings, "a frontier spec needs a list of settings"));
    return;
  }
  // Labels are checked for repeats as written, also on settings with other errors.
  std::vector<std::string> labels;
  for (const json::Node& node : settings->children()) {
    if (auto label = node.find("label"); label && label->isString()) {
      const std::string text = label->value().get<std::string>();
      if (std::find(labels.begin(), labels.end(), text) != labels.end())
        c.add(node.error(ErrorId::frontier_duplicate_label,
                         "a second setting is labelled '" + text + "'"));
      labels.push_back(text);
    }
    if (auto s = c.take(readSetting(node))) spec.settings.push_back(std::move(*s));
  }
}

}  // namespace

const char* frontMetricName(FrontMetric metric) {
  switch (metric) {
    case FrontMetric::max_abs: return "max_abs";
    case FrontMetric::max_steps: return "max_steps";
    case FrontMetric::ssim: return "ssim";
    case FrontMetric::rmse: break;
  }
  return "rmse";
}

Result<FrontierSpec> readFrontierSpec(const std::string& path) {
  Result<json::Document> doc = json::Document::load(path);
  if (!doc) return doc.errors();
  const json::Node root = doc->root();
  json::Collector c;
  if (!c.check(json::expectObject(root))) return c.release();
  c.check(json::checkKeys(root, kSpecKeys, "frontier spec"));
  FrontierSpec spec;
  spec.file = path;
  if (auto d = c.take(json::getOr<std::string>(root, "description", ""))) spec.description = *d;
  c.check(readChain(root, spec));
  readInput(root, spec, c);
  readSize(root, spec, c);
  if (auto time = c.take(json::getOr<double>(root, "time", 0.0))) spec.time = *time;
  if (auto display = root.find("display"))
    if (auto d = c.take(json::getChoice(*display, {"srgb", "encoded"}, "display")))
      spec.display = DisplayEncoding(*d);
  if (auto metric = root.find("metric"))
    if (auto m =
            c.take(json::getChoice(*metric, {"rmse", "max_abs", "max_steps", "ssim"}, "metric")))
      spec.front = FrontMetric(*m);
  readSettings(root, spec, c);
  if (!c.ok()) return c.release();
  c.check(readReference(root, spec));
  if (auto def = root.find("default"))
    if (auto i = c.take(settingIndex(spec, *def))) spec.defaultSetting = *i;
  if (!c.ok()) return c.release();
  return spec;
}

Result<std::string> settingChainText(const FrontierSpec& spec, const FrontierSetting& setting,
                                     bool reference) {
  json::Value chain = spec.chain;
  if (reference) chain["output_format"] = "rgba32f";
  if (!chain.contains("effects") || !chain["effects"].is_array())
    return makeError(ErrorId::frontier_unknown_entry, setting.loc, "the chain has no effects list");
  // Instance names as the expansion gives them (effect::InstanceNamer).
  effect::InstanceNamer names;
  std::map<std::string, json::Value*> byInstance;
  for (json::Value& entry : chain["effects"])
    byInstance[names.next(entry.value("name", entry.value("effect", std::string())))] = &entry;
  for (const auto& [instance, params] : setting.params.items()) {
    auto it = byInstance.find(instance);
    if (it == byInstance.end())
      return makeError(ErrorId::frontier_unknown_entry, setting.loc,
                       "setting '" + setting.label + "' sets params of '" + instance +
                           "', which is no entry of the chain");
    json::Value& target = (*it->second)["params"];
    for (const auto& [name, value] : params.items()) target[name] = value;
  }
  return chain.dump(2);
}

}  // namespace fx::cli
