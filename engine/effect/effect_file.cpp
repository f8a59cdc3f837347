// Loading effect.json (docs/effect-format.md). Every problem is reported at its file:line:col;
// cross-references (inputs naming passes, repeat naming parameters) are checked here so a chain
// never expands a broken effect.
#include "engine/effect/effect_file.h"

#include <filesystem>

#include "engine/core/error_ids.h"
#include "engine/core/file_read.h"
#include "engine/core/json_read.h"
#include "engine/core/limits.h"
#include "engine/core/names.h"
#include "engine/effect/index_expr.h"
#include "engine/effect/params.h"
#include "engine/graph/plan.h"
#include "engine/graph/size_read.h"

namespace fx::effect {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string_view> kEffectKeys = {
    "$schema", "name", "description", "params", "textures", "computed", "passes", "footprint"};
const std::vector<std::string_view> kPassKeys = {"name",   "shader",  "inputs", "output",
                                                 "format", "size",    "repeat", "when",
                                                 "mode",   "defines", "tile",   "level"};
const std::vector<std::string_view> kInputKeys = {"from", "fallback", "filter", "wrap"};
const std::vector<std::string_view> kTextureKeys = {"file", "param", "srgb"};
const std::vector<std::string_view> kComputedKeys = {"function", "sigma", "scale"};
const std::vector<std::string_view> kFootprintKeys = {"pixels", "param", "scale"};
const std::vector<std::string_view> kTileKeys = {"input", "axes", "radius"};
const std::vector<std::string_view> kTileAxes = {"x", "y", "xy"};
const std::vector<std::string_view> kFilters = {"nearest", "linear", "mipmap"};
const std::vector<std::string_view> kWraps = {"clamp", "repeat", "mirror"};
const std::vector<std::string_view> kModes = {"auto", "compute", "fragment"};
const std::vector<std::string_view> kPassFormats = {"rgba8", "srgb8_alpha8", "rgba16f", "rgba32f",
                                                    "r16f",  "rg16f",        "r32f"};

std::string resolve(const std::string& dir, const std::string& rel) {
  return (fs::path(dir) / rel).lexically_normal().generic_string();
}

// "down[i-1]" -> name "down", index "i-1"; "history:accum", "texture:noise", "scene.depth".
Result<InputRef> parseRefText(const json::Node& node) {
  auto text = json::get<std::string>(node);
  if (!text) return text.errors();
  InputRef ref;
  ref.loc = node.loc();
  std::string s = text.value();
  if (s == "input") return ref;
  if (s == "scene.color" || s == "scene.depth" || s == "scene.velocity" || s == "scene.normal") {
    ref.kind = SourceKind::scene;
    ref.name = s;
    return ref;
  }
  if (s.rfind("scene.", 0) == 0)
    return node.error(
        ErrorId::effect_unknown_scene_buffer,
        "unknown scene buffer '" + s + "'" +
            didYouMean(s, std::vector<std::string_view>{"scene.color", "scene.depth",
                                                        "scene.velocity", "scene.normal"}));
  ref.kind = SourceKind::intermediate;
  if (s.rfind("history:", 0) == 0) {
    ref.kind = SourceKind::history;
    s = s.substr(8);
  } else if (s.rfind("texture:", 0) == 0) {
    ref.kind = SourceKind::texture;
    s = s.substr(8);
  }
  if (const size_t open = s.find('['); open != std::string::npos) {
    if (s.back() != ']' || ref.kind == SourceKind::texture)
      return node.error(ErrorId::effect_malformed_ref,
                        "malformed reference '" + text.value() + "'; expected NAME or NAME[EXPR]");
    ref.indexExpr = s.substr(open + 1, s.size() - open - 2);
    s = s.substr(0, open);
    std::string why;
    bool tooDeep = false;
    if (!evalIndexExpr(ref.indexExpr, 0, 1, &why, &tooDeep))
      return node.error(tooDeep ? ErrorId::effect_index_too_deep : ErrorId::effect_bad_index,
                        "bad index in '" + text.value() + "': " + why);
  }
  if (s.empty())
    return node.error(ErrorId::effect_malformed_ref, "empty reference '" + text.value() + "'");
  ref.name = s;
  return ref;
}

Result<PassInput> parseInput(const json::Node& node) {
  PassInput in;
  in.sampler = node.key();
  in.loc = node.keyLoc();
  if (node.isString()) {
    auto ref = parseRefText(node);
    if (!ref) return ref.errors();
    in.ref = ref.value();
    return in;
  }
  json::Collector c;
  if (!node.isObject()) return json::typeError(node, "a string or an object");
  c.check(json::checkKeys(node, kInputKeys, "input '" + in.sampler + "'"));
  if (auto from = c.take(json::require(node, "from", "input '" + in.sampler + "'")))
    if (auto ref = c.take(parseRefText(*from))) in.ref = *ref;
  if (auto fb = node.find("fallback"))
    if (auto ref = c.take(parseRefText(*fb))) in.ref.fallback.push_back(*ref);
  if (auto f = node.find("filter"))
    if (auto v = c.take(json::getChoice(*f, kFilters, "filter"))) in.filter = Filter(*v);
  if (auto w = node.find("wrap"))
    if (auto v = c.take(json::getChoice(*w, kWraps, "wrap"))) in.wrap = Wrap(*v);
  if (!c.ok()) return c.release();
  return in;
}

// {"pixels": n, "param": name, "scale": s}: a footprint, or a tiled pass's apron.
void readPixelReach(json::Collector& c, const json::Node& fp, const char* what, int& pixels,
                    std::string& param, SourceLoc& paramLoc, double& scale) {
  c.check(json::checkKeys(fp, kFootprintKeys, what));
  if (auto px = fp.find("pixels"))
    pixels = c.take(json::getInt(*px, 0, graph::kMaxTextureSide)).value_or(0);
  if (auto p = fp.find("param")) {
    param = c.take(json::get<std::string>(*p)).value_or("");
    paramLoc = p->loc();
  }
  scale = c.take(json::getOr<double>(fp, "scale", 1.0)).value_or(1.0);
  if (scale < 0)
    c.add(fp.find("scale")->error(ErrorId::effect_footprint,
                                  std::string(what) + " 'scale' must be at least 0"));
}

// "when": {PARAM: CHOICE or [CHOICES]}: one enum parameter and the choices the pass runs at;
// effect_check.cpp checks them against the parameter.
void readWhen(json::Collector& c, const json::Node& node, PassDesc& p) {
  p.whenLoc = node.loc();
  if (!c.check(json::expectObject(node))) return;
  const std::vector<json::Node> members = node.children();
  if (members.size() != 1) {
    c.add(json::typeError(node, "an object with one member, {\"PARAM\": CHOICES}"));
    return;
  }
  const json::Node& m = members.front();
  p.whenParam = m.key();
  if (m.isString())
    p.whenChoices = {m.value().get<std::string>()};
  else
    p.whenChoices =
        c.take(json::get<std::vector<std::string>>(m)).value_or(std::vector<std::string>{});
}

// "tile": {"input": SAMPLER, "axes": "x" | "y" | "xy", "radius": {pixels, param, scale}}.
PassTile readTile(json::Collector& c, const json::Node& node) {
  PassTile t;
  t.loc = node.loc();
  if (!c.check(json::expectObject(node))) return t;
  c.check(json::checkKeys(node, kTileKeys, "tile"));
  t.input = c.take(json::getRequired<std::string>(node, "input", "tile")).value_or("");
  if (auto a = node.find("axes"))
    if (auto v = c.take(json::getChoice(*a, kTileAxes, "tile axes"))) {
      t.alongX = *v != 1;
      t.alongY = *v != 0;
    }
  if (auto r = node.find("radius"); r && c.check(json::expectObject(*r))) {
    t.ownRadius = true;
    SourceLoc paramLoc;
    readPixelReach(c, *r, "tile radius", t.pixels, t.param, paramLoc, t.scale);
  }
  return t;
}

// "level": "TEXTURE.mip[EXPR]" or "TEXTURE.layer[EXPR]": the texture's name (checked with the
// other names in effect_check.cpp) and an index expression, parsed here as an input's index is.
// A layer's mip level ("TEXTURE.layer[E].mip[E]") is a form of the graph format that effects do
// not take: an effect's texture has either levels or layers (docs/effect-format.md).
void readLevel(json::Collector& c, const json::Node& node, PassDesc& p) {
  const std::optional<std::string> text = c.take(json::get<std::string>(node));
  if (!text) return;
  p.levelLoc = node.loc();
  const std::string& s = *text;
  const size_t mip = s.find(".mip["), layer = s.find(".layer[");
  if (mip != std::string::npos && layer != std::string::npos) {
    c.add(node.error(ErrorId::effect_level_layer_mip,
                     "level '" + s +
                         "' names an array layer and a mip level; a texture of an effect has "
                         "either mip levels (TEXTURE.mip[EXPR]) or layers (TEXTURE.layer[EXPR]), "
                         "not both"));
    return;
  }
  const size_t dot = layer != std::string::npos ? layer : mip;
  const size_t open = layer != std::string::npos ? 7 : 5;  // ".layer[" or ".mip["
  if (dot == std::string::npos || dot == 0 || s.back() != ']') {
    c.add(node.error(ErrorId::effect_level_malformed,
                     "malformed level '" + s +
                         "'; expected TEXTURE.mip[EXPR] or TEXTURE.layer[EXPR], e.g. "
                         "'pyramid.mip[i+1]'"));
    return;
  }
  p.levelTexture = s.substr(0, dot);
  p.levelIndex = s.substr(dot + open, s.size() - dot - open - 1);
  p.levelLayer = layer != std::string::npos;
  std::string why;
  bool tooDeep = false;
  if (!evalIndexExpr(p.levelIndex, 0, 1, &why, &tooDeep))
    c.add(node.error(tooDeep ? ErrorId::effect_index_too_deep : ErrorId::effect_bad_index,
                     "bad index in level '" + s + "': " + why));
}

Result<PassDesc> parsePass(const json::Node& node, const std::string& dir) {
  PassDesc p;
  p.loc = node.loc();
  json::Collector c;
  if (!c.check(json::expectObject(node))) return c.release();
  p.name = c.take(json::getRequired<std::string>(node, "name", "pass")).value_or("");
  const std::string what = "pass '" + p.name + "'";
  c.check(json::checkKeys(node, kPassKeys, what));
  if (auto shaderNode = c.take(json::require(node, "shader", what)))
    if (auto shader = c.take(json::get<std::string>(*shaderNode))) {
      p.shader = resolve(dir, *shader);
      p.shaderLoc = shaderNode->loc();
      std::error_code ec;
      if (Status pathOk = checkPathLimits(p.shader); !pathOk) {
        c.add(shaderNode->error(pathOk.error().id, "shader " + pathOk.error().message));
      } else if (!fs::is_regular_file(p.shader, ec)) {
        // "../gaussian_blur/gaussian.glsl" borrows another effect's shader (docs/effect-format.md,
        // "Borrowing another effect's shader"): say where such a path was looked for.
        const bool borrowed = shader->rfind("../", 0) == 0;
        c.add(shaderNode->error(ErrorId::file_not_found,
                                "shader file '" + p.shader + "' not found" +
                                    (borrowed ? " (a path leaving the effect's folder is resolved "
                                                "from '" +
                                                    dir +
                                                    "': the effect it borrows from "
                                                    "must sit next to this one)"
                                              : "")));
      }
    }
  p.output = c.take(json::getOr<std::string>(node, "output", p.name)).value_or(p.name);
  if (auto f = node.find("format"))
    if (auto v = c.take(json::getChoice(*f, kPassFormats, "output format")))
      p.format = *graph::parseFormat(kPassFormats[size_t(*v)]);
  if (auto s = node.find("size"))
    if (auto v = c.take(graph::readSize(*s, "size of " + what))) p.size = *v;
  if (auto r = node.find("repeat")) {
    if (r->value().is_number_integer())
      p.repeat = std::to_string(r->value().get<long>());
    else if (r->isString())
      p.repeat = r->value().get<std::string>();
    else
      c.add(json::typeError(*r, "an integer or the name of an int parameter"));
  }
  if (auto w = node.find("when")) readWhen(c, *w, p);
  if (auto m = node.find("mode"))
    if (auto v = c.take(json::getChoice(*m, kModes, "mode"))) p.mode = PassMode(*v);
  if (auto ins = node.find("inputs")) {
    if (c.check(json::expectObject(*ins)))
      for (const json::Node& in : ins->children())
        if (auto v = c.take(parseInput(in))) p.inputs.push_back(*v);
  }
  if (auto t = node.find("tile")) p.tile = readTile(c, *t);
  if (auto l = node.find("level")) readLevel(c, *l, p);
  if (auto defs = node.find("defines")) {
    if (c.check(json::expectObject(*defs)))
      for (const json::Node& d : defs->children()) {
        std::string value;
        if (d.value().is_number())
          value = d.value().dump();
        else if (d.isString())
          value = d.value().get<std::string>();
        else
          c.add(json::typeError(d, "a string or a number"));
        p.defines.emplace_back(d.key(), value);
      }
  }
  if (!c.ok()) return c.release();
  return p;
}

TextureDesc readTexture(json::Collector& c, const json::Node& t, const std::string& dir) {
  TextureDesc td;
  td.name = t.key();
  td.loc = t.keyLoc();
  c.check(json::checkKeys(t, kTextureKeys, "texture '" + td.name + "'"));
  const auto f = t.find("file"), p = t.find("param");
  if (bool(f) == bool(p)) {
    const std::string why = "texture '" + td.name + "' needs exactly one of 'file' or 'param'";
    c.add(f ? p->keyError(ErrorId::effect_texture_source, why)
            : t.error(ErrorId::effect_texture_source, why));
  }
  if (f)
    if (auto file = c.take(json::get<std::string>(*f))) {
      td.file = resolve(dir, *file);
      // Found now, at its line, rather than by the executor with no location.
      std::error_code ec;
      if (Status pathOk = checkPathLimits(td.file); !pathOk)
        c.add(f->error(pathOk.error().id, "texture " + pathOk.error().message));
      else if (!fs::is_regular_file(td.file, ec))
        c.add(f->error(ErrorId::file_not_found, "texture file '" + td.file + "' not found"));
    }
  if (p) td.param = c.take(json::get<std::string>(*p)).value_or("");
  td.srgb = c.take(json::getOr<bool>(t, "srgb", false)).value_or(false);
  td.lut3d = fs::path(td.file).extension() == ".cube";
  return td;
}

ComputedUniform readComputed(json::Collector& c, const json::Node& u) {
  ComputedUniform cu;
  cu.name = u.key();
  cu.loc = u.keyLoc();
  const std::string what = "computed uniform '" + cu.name + "'";
  c.check(json::checkKeys(u, kComputedKeys, what));
  if (auto f = c.take(json::require(u, "function", what)))
    c.take(json::getChoice(*f, {"gaussian"}, "function"));
  cu.sigmaParam = c.take(json::getRequired<std::string>(u, "sigma", what)).value_or("");
  cu.sigmaScale = c.take(json::getOr<double>(u, "scale", 1.0)).value_or(1.0);
  if (!(cu.sigmaScale > 0))
    c.add(u.find("scale")->error(ErrorId::effect_computed_param,
                                 what + ": 'scale' must be greater than 0"));
  return cu;
}

// "footprint": "unbounded" (the default) or {"pixels": n, "param": name, "scale": s}.
void readFootprint(json::Collector& c, const json::Node& fp, EffectDesc& e) {
  if (fp.isString()) {
    if (auto v = c.take(json::get<std::string>(fp)); v && *v != "unbounded")
      c.add(fp.error(ErrorId::effect_footprint,
                     "footprint '" + *v + "' is not 'unbounded' or an object"));
    return;
  }
  if (!c.check(json::expectObject(fp))) return;
  e.footprintBounded = true;
  readPixelReach(c, fp, "footprint", e.footprint, e.footprintParam, e.footprintLoc,
                 e.footprintScale);
}

// The members of an optional object `key` of the root, each read by `read`.
template <class Read>
void forEachMember(json::Collector& c, const json::Node& root, const char* key, Read read) {
  if (auto object = root.find(key); object && c.check(json::expectObject(*object)))
    for (const json::Node& member : object->children()) read(member);
}

}  // namespace

const ParamDesc* EffectDesc::findParam(const std::string& n) const {
  for (const ParamDesc& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

Result<EffectDesc> parseEffect(const json::Document& doc, const std::string& expectedName) {
  EffectDesc e;
  e.file = doc.file();
  e.dir = fs::path(doc.file()).parent_path().generic_string();
  e.name = expectedName;
  const json::Node root = doc.root();
  json::Collector c;
  if (!c.check(json::expectObject(root))) return c.release();
  c.check(json::checkKeys(root, kEffectKeys, "effect"));
  if (auto n = root.find("name"))
    if (auto name = c.take(json::get<std::string>(*n))) {
      if (!expectedName.empty() && *name != expectedName)
        c.add(n->error(
            ErrorId::effect_name_mismatch,
            "effect name '" + *name + "' does not match its folder '" + expectedName + "'"));
      e.name = *name;
    }
  e.description = c.take(json::getOr<std::string>(root, "description", "")).value_or("");
  forEachMember(c, root, "params", [&](const json::Node& p) {
    if (auto v = c.take(parseParamDesc(p, e.dir))) e.params.push_back(*v);
  });
  forEachMember(c, root, "textures", [&](const json::Node& t) {
    if (c.check(json::expectObject(t))) e.textures.push_back(readTexture(c, t, e.dir));
  });
  forEachMember(c, root, "computed", [&](const json::Node& u) {
    if (c.check(json::expectObject(u))) e.computed.push_back(readComputed(c, u));
  });
  if (auto fp = root.find("footprint")) readFootprint(c, *fp, e);
  if (auto passes = c.take(json::require(root, "passes", "effect"))) {
    if (c.check(json::expectArray(*passes)) && passes->size() > size_t(limits::kEffectPasses)) {
      c.add(passes->error(ErrorId::effect_too_many_passes,
                          "the effect has " + std::to_string(passes->size()) +
                              " passes, above the limit of " +
                              std::to_string(limits::kEffectPasses)));
    } else if (passes->isArray()) {
      for (const json::Node& p : passes->children())
        if (auto v = c.take(parsePass(p, e.dir))) e.passes.push_back(*v);
      if (passes->size() == 0)
        c.add(passes->error(ErrorId::effect_no_passes, "an effect needs at least one pass"));
    }
  }
  if (!c.ok()) return c.release();
  if (Status st = checkEffectReferences(e); !st) return st.errors();
  return e;
}

Result<EffectDesc> loadEffectFile(const std::string& path, const std::string& expectedName) {
  auto doc = json::Document::load(path);
  if (!doc) return doc.errors();
  return parseEffect(doc.value(), expectedName);
}

}  // namespace fx::effect
