#include "engine/graph/plan_json.h"

#include "engine/core/json_write.h"

namespace fx::graph {
namespace {

// Out-of-range indices would be a compiler bug; name them so the JSON shows it instead of crashing.
std::string resourceName(const Plan& plan, int index) {
  if (index < 0 || index >= int(plan.resources.size()))
    return "<bad resource " + std::to_string(index) + ">";
  return plan.resources[size_t(index)].name;
}

json::Value nameArray(const Plan& plan, const std::vector<int>& indices) {
  json::Value out = json::Value::array();
  for (int i : indices) out.push_back(resourceName(plan, i));
  return out;
}

std::string passName(const Plan& plan, int index) {
  if (index < 0 || index >= int(plan.passes.size()))
    return "<bad pass " + std::to_string(index) + ">";
  return plan.passes[size_t(index)].name;
}

// [{"version": 0, "how": "incoming", "readers": [...]}, {"version": 1, "how": "modify",
// "writer": "p", "readers": [...]}]: the story of a resource with several versions.
json::Value versions(const Plan& plan, const PlanResource& r) {
  json::Value out = json::Value::array();
  for (size_t v = 0; v < r.versions.size(); ++v) {
    const PlanVersion& version = r.versions[v];
    json::Value j = json::Value::object();
    j["version"] = int(v);
    j["how"] = std::string(versionHowName(version.how));
    if (version.writer >= 0) j["writer"] = passName(plan, version.writer);
    json::Value& readers = j["readers"] = json::Value::array();
    for (int p : version.readers) readers.push_back(passName(plan, p));
    out.push_back(std::move(j));
  }
  return out;
}

// {"name": "pyramid.mip[2]", "mip": 2, "width": ..., "first": ..., "culled": ...}: a level or
// layer, listed under its texture (format, physical texture and flags are the texture's).
json::Value leaf(const Plan& plan, const PlanResource& r) {
  json::Value j = json::Value::object();
  j["name"] = r.name;
  const PlanResource& tex = plan.resources[size_t(r.parent)];
  if (tex.layers > 1) j["layer"] = r.layer;
  if (tex.levels > 1) j["mip"] = r.mip;
  j["width"] = r.width;
  j["height"] = r.height;
  j["first"] = r.first;
  j["last"] = r.last;
  j["culled"] = r.culled;
  if (!r.versions.empty()) j["versions"] = versions(plan, r);
  return j;
}

json::Value resource(const Plan& plan, const PlanResource& r) {
  json::Value j = json::Value::object();
  j["name"] = r.name;
  j["format"] = std::string(formatName(r.format));
  j["width"] = r.width;
  j["height"] = r.height;
  if (r.physical >= 0) j["physical"] = r.physical;
  j["first"] = r.first;
  j["last"] = r.last;
  j["history"] = r.history;
  if (r.mips) j["mips"] = true;  // chains only; absent keeps older goldens valid
  j["imported"] = r.imported;
  j["culled"] = r.culled;
  if (!r.versions.empty()) j["versions"] = versions(plan, r);
  if (r.childCount() > 0) {  // absent, as levels and layers, for a texture without them
    if (r.levels > 1) j["levels"] = r.levels;
    if (r.layers > 1) j["layers"] = r.layers;
    json::Value& leaves = j["subresources"] = json::Value::array();
    for (int k = 0; k < r.childCount(); ++k)
      leaves.push_back(leaf(plan, plan.resources[size_t(r.firstChild + k)]));
  }
  return j;
}

}  // namespace

json::Value planToJson(const Plan& plan) {
  json::Value out = json::Value::object();
  out["size"] = {plan.width, plan.height};
  out["alias"] = std::string(aliasStrategyName(plan.alias));

  json::Value& passes = out["passes"] = json::Value::array();
  for (const PlanPass& p : plan.passes) {
    json::Value j = json::Value::object();
    j["name"] = p.name;
    j["effect"] = p.effect;
    j["kind"] = std::string(passKindName(p.kind));
    j["reads"] = nameArray(plan, p.reads);
    j["writes"] = nameArray(plan, p.writes);
    if (!p.modifies.empty()) j["modifies"] = nameArray(plan, p.modifies);  // absent: older goldens
    j["culled"] = p.culled;
    j["side_effect"] = p.sideEffect;
    // Chains only: raw graphs carry no mode.
    if (p.mode != PassMode::auto_) j["mode"] = std::string(passModeName(p.mode));
    if (!p.modeReason.empty()) j["mode_reason"] = p.modeReason;
    if (!p.fused.empty()) {
      json::Value& members = j["fused"] = json::Value::array();
      for (const std::string& m : p.fused) members.push_back(m);
    }
    if (!p.fuseNote.empty()) j["fuse_note"] = p.fuseNote;
    if (!p.tileNote.empty()) j["tile"] = p.tileNote;
    if (p.bounds)
      j["bounds"] = {{"x", p.bounds->x0},
                     {"y", p.bounds->y0},
                     {"width", p.bounds->width()},
                     {"height", p.bounds->height()}};
    passes.push_back(std::move(j));
  }

  json::Value& resources = out["resources"] = json::Value::array();
  for (const PlanResource& r : plan.resources)
    if (r.parent < 0) resources.push_back(resource(plan, r));

  json::Value& physical = out["physical"] = json::Value::array();
  for (const PhysicalTexture& t : plan.physical) {
    json::Value j = json::Value::object();
    j["id"] = t.id;
    j["format"] = std::string(formatName(t.format));
    j["width"] = t.width;
    j["height"] = t.height;
    j["bytes"] = t.bytes;
    j["history"] = t.history;
    if (t.mips) j["mips"] = true;
    if (t.levels > 1) j["levels"] = t.levels;
    if (t.layers > 1) j["layers"] = t.layers;
    // Only where other formats share the storage through views.
    if (!t.views.empty()) {
      json::Value& views = j["views"] = json::Value::array();
      for (Format f : t.views) views.push_back(std::string(formatName(f)));
    }
    j["resources"] = nameArray(plan, t.resources);
    physical.push_back(std::move(j));
  }

  out["memory"] = json::Value::object();
  out["memory"]["physical_bytes"] = plan.physicalBytes;
  out["memory"]["unaliased_bytes"] = plan.unaliasedBytes;
  out["memory"]["peak_live_bytes"] = plan.peakLiveBytes;
  out["scene_buffers"] = plan.sceneBuffers;
  if (!plan.notes.empty()) {
    json::Value& notes = out["notes"] = json::Value::array();
    for (const PlanNote& n : plan.notes)
      notes.push_back(
          {{"kind", n.kind == PlanNote::Kind::warning ? "warning" : "note"}, {"text", n.text}});
  }
  return out;
}

std::string planToJsonText(const Plan& plan) { return json::dumpPretty(planToJson(plan)); }

}  // namespace fx::graph
