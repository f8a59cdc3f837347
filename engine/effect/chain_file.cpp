#include "engine/effect/chain_file.h"

#include <cmath>
#include <filesystem>

#include "engine/core/error_ids.h"
#include "engine/core/json_read.h"
#include "engine/core/limits.h"
#include "engine/core/names.h"
#include "engine/core/polygon.h"
#include "engine/effect/params.h"

namespace fx::effect {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string_view> kChainKeys = {"$schema", "description",   "scene",
                                                  "input",   "output_format", "effect_path",
                                                  "masks",   "effects",       "fuse"};
const std::vector<std::string_view> kEntryKeys = {"effect",  "name", "params",
                                                  "enabled", "mask", "area"};
const std::vector<std::string_view> kAreaKeys = {"center", "size"};
const std::vector<std::string_view> kMaskKeys = {"polygons"};
const std::vector<std::string_view> kOutputFormats = {"rgba8", "rgba16f", "rgba32f"};

std::string resolve(const std::string& dir, const std::string& rel) {
  return (fs::path(dir) / rel).lexically_normal().generic_string();
}

// [x, y, z] of finite numbers.
Result<std::array<float, 3>> getVec3(const json::Node& node) {
  if (!node.isArray()) return json::typeError(node, "an array of 3 numbers");
  if (node.size() != 3)
    return node.error(
        ErrorId::chain_bad_vector,
        "'" + node.label() + "' must be 3 numbers [x, y, z], got " + std::to_string(node.size()));
  std::array<float, 3> v{};
  for (size_t i = 0; i < 3; ++i) {
    Result<double> d = json::get<double>(node.at(i));
    if (!d) return d.errors();
    if (!std::isfinite(float(d.value())))
      return node.at(i).error(ErrorId::chain_bad_vector, "coordinates must be finite");
    v[i] = float(d.value());
  }
  return v;
}

Result<ChainArea> parseArea(const json::Node& node) {
  json::Collector c;
  if (!c.check(json::expectObject(node))) return c.release();
  c.check(json::checkKeys(node, kAreaKeys, "area"));
  ChainArea a;
  if (auto center = c.take(json::require(node, "center", "area")))
    if (auto v = c.take(getVec3(*center))) a.center = *v;
  if (auto size = c.take(json::require(node, "size", "area"))) {
    // A number is a cube's edge.
    if (auto edge = size->isArray() ? std::nullopt : c.take(json::get<double>(*size)))
      a.size = {float(*edge), float(*edge), float(*edge)};
    else if (size->isArray())
      if (auto v = c.take(getVec3(*size))) a.size = *v;
    for (float e : a.size)
      if (!(e > 0) || !std::isfinite(e)) {
        c.add(size->error(ErrorId::chain_area_size, "area 'size' must be positive and finite"));
        break;
      }
  }
  if (!c.ok()) return c.release();
  return a;
}

// "NAME": {"polygons": [[[x, y, z], ...], ...]}, each polygon planar and simple.
Result<ChainMask> parseMask(const json::Node& node) {
  ChainMask m;
  m.name = node.key();
  m.loc = node.keyLoc();
  json::Collector c;
  if (!c.check(json::expectObject(node))) return c.release();
  c.check(json::checkKeys(node, kMaskKeys, "mask '" + m.name + "'"));
  if (m.name.empty()) c.add(node.keyError(ErrorId::mask_unnamed, "a mask needs a name"));
  auto polygons = c.take(json::require(node, "polygons", "mask '" + m.name + "'"));
  if (polygons && c.check(json::expectArray(*polygons))) {
    if (polygons->size() == 0)
      c.add(polygons->error(ErrorId::mask_no_polygons, "mask '" + m.name + "' has no polygons"));
    size_t index = 0;
    for (const json::Node& poly : polygons->children()) {
      const std::string which = "mask '" + m.name + "': polygon " + std::to_string(index++);
      if (!c.check(json::expectArray(poly))) continue;
      if (poly.size() > size_t(limits::kMaskPolygonPoints)) {
        c.add(poly.error(ErrorId::mask_too_many_points,
                         which + " has " + std::to_string(poly.size()) +
                             " points, above the limit of " +
                             std::to_string(limits::kMaskPolygonPoints)));
        continue;
      }
      std::vector<std::array<float, 3>> points;
      for (const json::Node& p : poly.children())
        if (auto v = c.take(getVec3(p))) points.push_back(*v);
      if (points.size() != poly.size()) continue;
      const PolygonProblem problem = triangulatePolygonChecked(points, &m.triangles);
      if (problem == PolygonProblem::not_planar)
        c.add(poly.error(ErrorId::mask_not_planar,
                         which + " is not planar: its points must lie in one plane"));
      else if (problem == PolygonProblem::too_complex)
        c.add(poly.error(ErrorId::mask_too_complex,
                         which + " takes too much work to triangulate (is it simple?)"));
      else if (problem != PolygonProblem::none)
        c.add(poly.error(ErrorId::mask_bad_polygon,
                         which +
                             " is not a simple polygon with area: it needs 3 or more points in "
                             "order around its edge, not all on a line and not crossing itself"));
      m.polygons.push_back(std::move(points));
    }
  }
  if (!c.ok()) return c.release();
  return m;
}

Result<ChainEntry> parseEntry(const json::Node& node) {
  ChainEntry e;
  e.loc = node.loc();
  json::Collector c;
  if (!c.check(json::expectObject(node))) return c.release();
  c.check(json::checkKeys(node, kEntryKeys, "chain entry"));
  e.effect = c.take(json::getRequired<std::string>(node, "effect", "chain entry")).value_or("");
  e.effectLoc = node.find("effect") ? node.find("effect")->loc() : e.loc;
  // A folder name, not a path: "../x" would load from outside the search path and put '/' into
  // pass names.
  if (e.effect == "." || e.effect == ".." || e.effect.find_first_of("/\\") != std::string::npos)
    c.add(node.find("effect")->error(ErrorId::chain_effect_path,
                                     "effect '" + e.effect +
                                         "' is a path; name the effect's folder and add its parent "
                                         "to 'effect_path'"));
  e.name = c.take(json::getOr<std::string>(node, "name", "")).value_or("");
  e.enabled = c.take(json::getOr<bool>(node, "enabled", true)).value_or(true);
  e.mask = c.take(json::getOr<std::string>(node, "mask", "")).value_or("");
  if (auto mask = node.find("mask")) e.maskLoc = mask->loc();
  if (auto area = node.find("area")) {
    e.maskLoc = area->loc();
    e.area = c.take(parseArea(*area));
    if (node.find("mask"))
      c.add(area->error(ErrorId::chain_mask_and_area,
                        "an entry has either 'mask' or 'area', not both"));
  }
  if (auto params = node.find("params"); params && c.check(json::expectObject(*params)))
    e.paramNodes = params->children();
  if (e.name.find_first_of("/[]#") != std::string::npos)
    c.add(node.find("name")->error(
        ErrorId::chain_instance_name,
        "instance name '" + e.name + "' may not contain '/', '[', ']' or '#'"));
  if (!c.ok()) return c.release();
  return e;
}

}  // namespace

std::string Warning::str() const {
  Error e{loc, message};
  std::string s = e.str();
  const size_t at = s.find("error: ");
  return at == std::string::npos ? s : s.replace(at, 7, "warning: ");
}

Result<Chain> parseChain(const json::Document& doc, Chain* partial) {
  Chain chain;
  chain.file = doc.file();
  chain.dir = fs::path(doc.file()).parent_path().generic_string();
  const json::Node root = doc.root();
  json::Collector c;
  if (!c.check(json::expectObject(root))) return c.release();
  c.check(json::checkKeys(root, kChainKeys, "chain"));
  if (auto s = c.take(json::getOr<std::string>(root, "scene", "")); s && !s->empty())
    chain.scene = resolve(chain.dir, *s);
  if (auto s = c.take(json::getOr<std::string>(root, "input", "")); s && !s->empty())
    chain.input = resolve(chain.dir, *s);
  if (auto f = root.find("output_format"))
    if (auto v = c.take(json::getChoice(*f, kOutputFormats, "output format")))
      chain.outputFormat = *graph::parseFormat(kOutputFormats[size_t(*v)]);
  chain.fuse = c.take(json::getOr<bool>(root, "fuse", true)).value_or(true);
  if (auto p = root.find("effect_path"))
    if (auto dirs = c.take(json::get<std::vector<std::string>>(*p)))
      for (const std::string& d : *dirs) chain.effectPath.push_back(resolve(chain.dir, d));
  if (auto masks = root.find("masks"); masks && c.check(json::expectObject(*masks)))
    for (const json::Node& n : masks->children())
      if (auto m = c.take(parseMask(n))) chain.masks.push_back(std::move(*m));
  if (auto effects = c.take(json::require(root, "effects", "chain"))) {
    if (c.check(json::expectArray(*effects)) && effects->size() > size_t(limits::kChainEntries)) {
      c.add(effects->error(ErrorId::chain_too_many_entries,
                           "the chain has " + std::to_string(effects->size()) +
                               " effects, above the limit of " +
                               std::to_string(limits::kChainEntries)));
    } else if (effects->isArray()) {
      for (const json::Node& n : effects->children())
        if (auto e = c.take(parseEntry(n))) chain.entries.push_back(std::move(*e));
    }
  }
  if (!c.ok() && partial) *partial = chain;
  if (!c.ok()) return c.release();
  return chain;
}

Status resolveEntry(ChainEntry& entry, const std::string& chainDir, EffectLibrary& library,
                    std::vector<Warning>* warnings) {
  auto effect =
      library.find(entry.effect, entry.effectLoc.file.empty() ? entry.loc : entry.effectLoc);
  if (!effect) return effect.errors();
  const EffectDesc& desc = *effect.value();
  std::vector<std::string> names;
  for (const ParamDesc& p : desc.params) names.push_back(p.name);
  json::Collector c;
  for (const json::Node& node : entry.paramNodes) {
    const ParamDesc* p = desc.findParam(node.key());
    if (!p) {
      c.add(node.keyError(ErrorId::param_unknown, "effect '" + desc.name + "' has no parameter '" +
                                                      node.key() + "'" +
                                                      didYouMean(node.key(), names)));
      continue;
    }
    auto value = c.take(parseParamValue(node, *p, chainDir));
    if (!value) continue;
    if (std::string change = clampParam(*value, *p); !change.empty() && warnings)
      warnings->push_back({node.loc(), "'" + p->name + "' out of range: " + change});
    entry.params[p->name] = *value;
    entry.paramLocs[p->name] = node.loc();
  }
  entry.paramNodes.clear();
  if (!c.ok()) return c.release();
  return Ok{};
}

Status resolveChain(Chain& chain, EffectLibrary& library, std::vector<Warning>* warnings) {
  json::Collector c;
  for (ChainEntry& entry : chain.entries)
    c.check(resolveEntry(entry, chain.dir, library, warnings));
  if (!c.ok()) return c.release();
  return Ok{};
}

}  // namespace fx::effect
