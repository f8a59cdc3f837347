#include "engine/effect/chain_write.h"
#include "engine/core/error_ids.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/core/json_write.h"

namespace fs = std::filesystem;

namespace fx::effect {
namespace {

// UI edits arrive as floats: 0.35f is 0.3499999940395355 as a double. Seven significant digits
// keep what a person typed and stop one drag from rewriting every digit.
json::Value number(double v) {
  if (!std::isfinite(v)) return 0.0;
  if (v == std::floor(v) && std::fabs(v) < 1e15) return v;  // 1.0 stays "1.0"
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", v);
  return std::stod(text);
}

json::Value paramJson(const ParamValue& value, const ParamDesc& desc, const std::string& dir) {
  switch (desc.type) {
    case ParamType::bool_: return value.v[0] != 0.0;
    case ParamType::int_: return static_cast<long long>(std::llround(value.v[0]));
    case ParamType::enum_: {
      const long long i = std::llround(value.v[0]);
      if (i >= 0 && size_t(i) < desc.choices.size()) return desc.choices[size_t(i)];
      return i;
    }
    case ParamType::file: return relativePath(value.path, dir);
    case ParamType::float_: return number(value.v[0]);
    default: {
      json::Value array = json::Value::array();
      for (int i = 0; i < paramComponents(desc.type); ++i) array.push_back(number(value.v[i]));
      return array;
    }
  }
}

json::Value vec3(const std::array<float, 3>& v) {
  json::Value a = json::Value::array();
  for (float c : v) a.push_back(number(c));
  return a;
}

json::Value areaJson(const ChainArea& area) {
  json::Value a = json::Value::object();
  a["center"] = vec3(area.center);
  // A cube is written as its edge, the way a person writes it.
  if (area.size[0] == area.size[1] && area.size[1] == area.size[2])
    a["size"] = number(area.size[0]);
  else
    a["size"] = vec3(area.size);
  return a;
}

json::Value masksJson(const std::vector<ChainMask>& masks) {
  json::Value out = json::Value::object();
  for (const ChainMask& m : masks) {
    json::Value polygons = json::Value::array();
    for (const auto& poly : m.polygons) {
      json::Value points = json::Value::array();
      for (const auto& p : poly) points.push_back(vec3(p));
      polygons.push_back(points);
    }
    out[m.name]["polygons"] = polygons;
  }
  return out;
}

}  // namespace

std::string relativePath(const std::string& path, const std::string& dir) {
  if (path.empty()) return path;
  std::error_code ec;
  const fs::path from = fs::absolute(dir.empty() ? "." : dir, ec).lexically_normal();
  const fs::path to = fs::absolute(path, ec).lexically_normal();
  fs::path rel = to.lexically_relative(from);
  return rel.empty() ? to.generic_string() : rel.generic_string();
}

Result<json::Value> chainToJson(const Chain& chain, const std::string& path, EffectLibrary& library,
                                const ChainWriteOptions& options) {
  const std::string dir = fs::path(path).parent_path().generic_string();
  json::Value root = json::Value::object();
  if (!options.description.empty()) root["description"] = options.description;
  if (!chain.scene.empty()) root["scene"] = relativePath(chain.scene, dir);
  if (!chain.input.empty()) root["input"] = relativePath(chain.input, dir);
  if (chain.outputFormat != graph::Format::rgba8)
    root["output_format"] = std::string(graph::formatName(chain.outputFormat));
  if (!chain.effectPath.empty()) {
    json::Value dirs = json::Value::array();
    for (const std::string& d : chain.effectPath) dirs.push_back(relativePath(d, dir));
    root["effect_path"] = dirs;
  }
  if (!chain.fuse) root["fuse"] = false;
  if (!chain.masks.empty()) root["masks"] = masksJson(chain.masks);
  json::Value effects = json::Value::array();
  for (const ChainEntry& entry : chain.entries) {
    auto effect = library.find(entry.effect, entry.loc);
    if (!effect) return effect.errors();
    json::Value e = json::Value::object();
    e["effect"] = entry.effect;
    if (!entry.name.empty()) e["name"] = entry.name;
    if (!entry.params.empty()) {
      json::Value params = json::Value::object();
      // In declaration order, so a saved chain reads like the effect file.
      for (const ParamDesc& desc : effect.value()->params)
        if (auto it = entry.params.find(desc.name); it != entry.params.end())
          params[desc.name] = paramJson(it->second, desc, dir);
      e["params"] = params;
    }
    if (!entry.enabled) e["enabled"] = false;
    if (!entry.mask.empty()) e["mask"] = entry.mask;
    if (entry.area) e["area"] = areaJson(*entry.area);
    effects.push_back(e);
  }
  root["effects"] = effects;
  return root;
}

Status writeChainFile(const Chain& chain, const std::string& path, EffectLibrary& library,
                      const ChainWriteOptions& options) {
  auto value = chainToJson(chain, path, library, options);
  if (!value) return value.errors();
  const std::string text = json::dumpPretty(value.value());
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return makeError(ErrorId::file_write_failed, {path, 0, 0}, "cannot write " + temp);
    out << text;
    if (!out.flush())
      return makeError(ErrorId::file_write_failed, {path, 0, 0}, "cannot write " + temp);
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec)
    return makeError(ErrorId::file_write_failed, {path, 0, 0},
                     "cannot rename " + temp + ": " + ec.message());
  return Ok{};
}

}  // namespace fx::effect
