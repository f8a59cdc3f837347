// Cross-reference checks of one effect, after its JSON parsed. Each error points at the
// reference that is wrong, so an author sees the line to fix.
#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <string>

#include "engine/core/error_ids.h"
#include "engine/core/names.h"
#include "engine/effect/effect_file.h"

namespace fx::effect {
namespace {

struct OutputInfo {
  size_t pass;
  bool repeated;
};

bool isIntLiteral(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// GLSL 4.50 keywords and reserved words (section 3.6) that make sense as a name by mistake.
const std::set<std::string> kGlslReserved = {
    "active",      "asm",       "atomic_uint", "attribute", "bool",          "break",
    "buffer",      "case",      "cast",        "centroid",  "class",         "coherent",
    "common",      "const",     "continue",    "default",   "discard",       "do",
    "double",      "else",      "enum",        "extern",    "external",      "false",
    "filter",      "fixed",     "flat",        "float",     "for",           "goto",
    "half",        "highp",     "if",          "in",        "inline",        "inout",
    "input",       "int",       "interface",   "invariant", "layout",        "long",
    "lowp",        "mediump",   "namespace",   "noinline",  "noperspective", "out",
    "output",      "partition", "patch",       "precise",   "precision",     "public",
    "readonly",    "resource",  "restrict",    "return",    "sample",        "shared",
    "short",       "sizeof",    "smooth",      "static",    "struct",        "subroutine",
    "superp",      "switch",    "template",    "this",      "true",          "typedef",
    "uint",        "uniform",   "union",       "unsigned",  "using",         "varying",
    "void",        "volatile",  "while",       "writeonly", "mat2",          "mat3",
    "mat4",        "vec2",      "vec3",        "vec4",      "ivec2",         "ivec3",
    "ivec4",       "uvec2",     "uvec3",       "uvec4",     "bvec2",         "bvec3",
    "bvec4",       "dvec2",     "dvec3",       "dvec4",     "sampler2D",     "sampler3D",
    "samplerCube", "image2D",   "image3D"};

// Why `name` cannot be declared in the generated GLSL, or "" when it can.
std::string glslNameProblem(const std::string& name) {
  const bool valid = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
                     name.find_first_not_of(
                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                         "0123456789_") == std::string::npos;
  if (!valid) return "is not a GLSL name (letters, digits and '_', not starting with a digit)";
  if (name.rfind("fx_", 0) == 0) return "starts with 'fx_', which the engine's built-ins use";
  if (name.rfind("gl_", 0) == 0) return "starts with 'gl_', which GLSL reserves";
  if (name.find("__") != std::string::npos) return "contains '__', which GLSL reserves";
  if (kGlslReserved.count(name)) return "is a GLSL keyword";
  if (name == "main" || name == "effect") return "is the name of the shader's entry point";
  return "";
}

// Pass and output names become parts of graph names ("bloom/down[2]").
bool isPlainName(const std::string& name) {
  return !name.empty() && name.find_first_not_of(
                              "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRST"
                              "UVWXYZ0123456789_-") == std::string::npos;
}

// The state of one effect's checks: what the passes write and what the wrapper declares.
struct Check {
  const EffectDesc& e;
  Errors errors;
  std::map<std::string, OutputInfo> outputs;
  std::vector<std::string> outputNames;
  std::map<std::string, std::string> declared;  // GLSL name -> what declares it

  void add(ErrorId id, const SourceLoc& loc, std::string message) {
    errors.push_back(makeError(id, loc, std::move(message)));
  }
  [[nodiscard]] bool paramOfType(const std::string& name, ParamType want) const {
    const ParamDesc* p = e.findParam(name);
    return p && p->type == want;
  }

  // A name the wrapper (glsl_wrap.cpp) declares: it must be a GLSL name, and unique. Derived
  // names ("src_size") are checked for clashes only.
  void declare(const std::string& name, const SourceLoc& loc, const std::string& what,
               bool derived) {
    if (const std::string why = derived ? "" : glslNameProblem(name); !why.empty()) {
      add(ErrorId::effect_glsl_name, loc, what + " " + why);
      return;
    }
    auto [it, fresh] = declared.emplace(name, what);
    if (!fresh && it->second != what)
      add(ErrorId::effect_glsl_clash, loc, what + " has the same GLSL name as " + it->second);
  }
};

void collectOutputs(Check& c) {
  for (size_t k = 0; k < c.e.passes.size(); ++k) {
    const PassDesc& p = c.e.passes[k];
    if (!c.outputs.emplace(p.output, OutputInfo{k, !p.repeat.empty()}).second)
      c.add(ErrorId::effect_duplicate_output, p.loc, "two passes write '" + p.output + "'");
    c.outputNames.push_back(p.output);
  }
}

// Parameters, computed uniforms, pass and output names, samplers and what derives from them.
void checkNames(Check& c) {
  for (const ParamDesc& p : c.e.params)  // file parameters are no uniform
    if (p.type != ParamType::file) c.declare(p.name, p.loc, "parameter '" + p.name + "'", false);
  for (const ComputedUniform& cu : c.e.computed) {
    if (const std::string why = glslNameProblem(cu.name); !why.empty()) {
      c.add(ErrorId::effect_glsl_name, cu.loc, "computed uniform '" + cu.name + "' " + why);
      continue;
    }
    for (const char* suffix : {"_weights", "_radius"})
      c.declare(cu.name + suffix, cu.loc,
                "'" + cu.name + suffix + "' of computed uniform '" + cu.name + "'", true);
  }
  for (const PassDesc& p : c.e.passes) {
    if (!isPlainName(p.name))
      c.add(ErrorId::effect_plain_name, p.loc,
            "pass name '" + p.name + "' may contain only letters, digits, '_' and '-'");
    else if (!isPlainName(p.output))
      c.add(ErrorId::effect_plain_name, p.loc,
            "output name '" + p.output + "' may contain only letters, digits, '_' and '-'");
    for (const PassInput& in : p.inputs) {
      const std::string what = "sampler '" + in.sampler + "'";
      if (const std::string why = glslNameProblem(in.sampler); !why.empty()) {
        c.add(ErrorId::effect_glsl_name, in.loc, what + " " + why);
        continue;
      }
      c.declare(in.sampler, in.loc, what, true);
      c.declare(in.sampler + "_size", in.loc, "'" + in.sampler + "_size' of " + what, true);
      if (in.ref.kind == SourceKind::texture)  // a 3D LUT also gets its domain
        for (const char* suffix : {"_domain_min", "_domain_max"})
          c.declare(in.sampler + suffix, in.loc, "'" + in.sampler + suffix + "' of " + what, true);
    }
  }
}

// Textures, computed uniforms and the footprint name parameters of the right type.
void checkParamRefs(Check& c) {
  for (const TextureDesc& t : c.e.textures)
    if (!t.param.empty() && !c.paramOfType(t.param, ParamType::file))
      c.add(ErrorId::effect_texture_param, t.loc,
            "texture '" + t.name + "' names '" + t.param + "', which is not a file parameter");
  for (const ComputedUniform& cu : c.e.computed)
    if (!c.paramOfType(cu.sigmaParam, ParamType::float_))
      c.add(ErrorId::effect_computed_param, cu.loc,
            "computed uniform '" + cu.name + "': '" + cu.sigmaParam + "' is not a float parameter");
  const std::string& fp = c.e.footprintParam;
  if (!fp.empty() && !c.paramOfType(fp, ParamType::float_) && !c.paramOfType(fp, ParamType::int_))
    c.add(ErrorId::effect_footprint_param, c.e.footprintLoc,
          "footprint parameter '" + fp + "' is not a float or int parameter");
}

void checkRepeat(Check& c, const PassDesc& p) {
  // A pass that only some choices of an enum need says so with "when" (checkWhen).
  if (!p.repeat.empty() && !isIntLiteral(p.repeat) && !c.paramOfType(p.repeat, ParamType::int_))
    c.add(ErrorId::effect_repeat_param, p.loc,
          "pass '" + p.name + "' repeats '" + p.repeat +
              "', which is neither a count nor an int parameter");
  if (isIntLiteral(p.repeat) && (p.repeat.size() > 6 || std::stol(p.repeat) > kMaxRepeat))
    c.add(ErrorId::effect_repeat_too_many, p.loc,
          "pass '" + p.name + "' repeats " + p.repeat + " times; at most " +
              std::to_string(kMaxRepeat) + " are allowed");
}

// One reference of the input of pass `k` (its source or its fallback).
void checkRef(Check& c, const PassDesc& p, size_t k, const InputRef& ref) {
  if (ref.kind == SourceKind::texture) {
    std::vector<std::string> textureNames;
    for (const TextureDesc& t : c.e.textures) textureNames.push_back(t.name);
    if (std::find(textureNames.begin(), textureNames.end(), ref.name) == textureNames.end())
      c.add(ErrorId::effect_unknown_texture, ref.loc,
            "unknown texture '" + ref.name + "'" + didYouMean(ref.name, textureNames));
    return;
  }
  if (ref.kind != SourceKind::intermediate && ref.kind != SourceKind::history) return;
  auto it = c.outputs.find(ref.name);
  if (it == c.outputs.end()) {
    c.add(ErrorId::effect_unknown_input, ref.loc,
          "unknown input '" + ref.name + "'" + didYouMean(ref.name, c.outputNames) +
              " (inputs are 'input', scene buffers, outputs of earlier passes, 'history:NAME' or "
              "'texture:NAME')");
    return;
  }
  const OutputInfo& out = it->second;
  if (ref.kind == SourceKind::intermediate && out.pass > k)
    c.add(ErrorId::effect_later_pass, ref.loc,
          "'" + ref.name + "' is written by a later pass; read 'history:" + ref.name +
              "' for the previous frame's value");
  if (ref.kind == SourceKind::intermediate && out.pass == k && ref.indexExpr.empty())
    c.add(ErrorId::effect_self_read, ref.loc,
          "pass '" + p.name + "' reads its own output '" + ref.name +
              "'; read 'history:" + ref.name + "' for the previous frame's value");
  // History too: a repeated output has one resource per instance and none without [].
  if (out.repeated && ref.indexExpr.empty())
    c.add(ErrorId::effect_repeated_no_index, ref.loc,
          "'" + ref.name + "' is repeated; pick an instance: '" +
              (ref.kind == SourceKind::history ? "history:" : "") + ref.name + "[N-1]'");
  if (!out.repeated && !ref.indexExpr.empty())
    c.add(ErrorId::effect_not_repeated_index, ref.loc,
          "'" + ref.name + "' is not repeated; drop the index");
}

// A relative size names one of the pass's input samplers, and not a texture's.
void checkRelativeSize(Check& c, const PassDesc& p) {
  if (p.size.mode != graph::SizeSpec::Mode::relative) return;
  const std::string& of = p.size.relativeTo;
  std::set<std::string> samplers;
  const PassInput* input = nullptr;
  for (const PassInput& in : p.inputs) {
    samplers.insert(in.sampler);
    if (in.sampler == of) input = &in;
  }
  if (!input)
    c.add(ErrorId::effect_size_of_unknown, p.size.relativeLoc,
          "pass '" + p.name + "' sizes its output from '" + of +
              "', which is not one of its inputs" +
              didYouMean(of, std::vector<std::string>(samplers.begin(), samplers.end())));
  else if (input->ref.kind == SourceKind::texture)
    c.add(ErrorId::effect_size_of_texture, p.size.relativeLoc,
          "pass '" + p.name + "' sizes its output from '" + of +
              "', which is a texture, not a resource");
}

// A tiled pass serves one of its own inputs from shared memory, over a radius of a number type.
void checkTile(Check& c, const PassDesc& p) {
  if (!p.tile) return;
  const PassTile& t = *p.tile;
  const bool isInput = std::any_of(p.inputs.begin(), p.inputs.end(), [&](const PassInput& in) {
    return in.sampler == t.input && in.ref.kind != SourceKind::texture;
  });
  if (!isInput)
    c.add(ErrorId::effect_tile_input, t.loc,
          "pass '" + p.name + "' tiles '" + t.input + "', which is not one of its inputs");
  if (!t.param.empty() && !c.paramOfType(t.param, ParamType::float_) &&
      !c.paramOfType(t.param, ParamType::int_))
    c.add(ErrorId::effect_tile_param, t.loc,
          "tile radius parameter '" + t.param + "' is not a float or int parameter");
}

// "when" names an enum parameter and some of its choices.
void checkWhen(Check& c, const PassDesc& p) {
  if (p.whenParam.empty()) return;
  const ParamDesc* param = c.e.findParam(p.whenParam);
  if (!param || param->type != ParamType::enum_) {
    c.add(ErrorId::param_enum_choices, p.whenLoc,
          "pass '" + p.name + "' runs when '" + p.whenParam + "' has some choices, but '" +
              p.whenParam + "' is not an enum parameter");
    return;
  }
  for (const std::string& choice : p.whenChoices)
    if (std::find(param->choices.begin(), param->choices.end(), choice) == param->choices.end())
      c.add(ErrorId::json_unknown_choice, p.whenLoc,
            "pass '" + p.name + "' runs when '" + p.whenParam + "' is '" + choice +
                "', which is not one of its choices");
}

// Textures of levels ("level": "TEXTURE.mip[EXPR]") and of layers ("TEXTURE.layer[EXPR]"): a
// plain name of its own, one kind of subresource, one format, and outputs that stay inside the
// effect as this frame's values (docs/effect-format.md, "textures of levels"). Indices and sizes
// are checked when the chain expands (chain_levels.cpp).
void checkLevels(Check& c) {
  std::map<std::string, const PassDesc*> first;  // texture -> the first pass writing a level
  std::map<std::string, bool> outputs;           // level output -> whether it is a layer
  for (const PassDesc& p : c.e.passes) {
    if (p.levelTexture.empty()) continue;
    const char* what = p.levelLayer ? "layer" : "level";
    outputs[p.output] = p.levelLayer;
    if (!isPlainName(p.levelTexture)) {
      c.add(ErrorId::effect_level_malformed, p.levelLoc,
            "texture name '" + p.levelTexture + "' may contain only letters, digits, '_' and '-'");
      continue;
    }
    if (c.outputs.count(p.levelTexture))
      c.add(ErrorId::effect_level_clash, p.levelLoc,
            "texture of " + std::string(what) + "s '" + p.levelTexture +
                "' has the name of a pass output; name it apart (for example '" + p.levelTexture +
                "_" + what + "s')");
    if (&p == &c.e.passes.back())
      c.add(ErrorId::effect_level_use, p.levelLoc,
            "pass '" + p.name + "' writes a " + what +
                ", but it is the effect's last pass, whose output is the effect's result");
    auto [it, fresh] = first.emplace(p.levelTexture, &p);
    if (fresh) continue;
    const PassDesc& other = *it->second;
    if (other.levelLayer != p.levelLayer)
      c.add(ErrorId::effect_level_mixed, p.levelLoc,
            "pass '" + p.name + "' writes a " + what + " of '" + p.levelTexture + "', pass '" +
                other.name + "' a " + (other.levelLayer ? "layer" : "mip level") +
                "; a texture of an effect has either mip levels or array layers");
    else if (other.format != p.format)
      c.add(ErrorId::effect_level_format, p.levelLoc,
            "pass '" + p.name + "' writes a " + what + " of '" + p.levelTexture + "' in " +
                std::string(graph::formatName(p.format)) + ", pass '" + other.name + "' in " +
                std::string(graph::formatName(other.format)) + "; the " + what +
                "s of one texture share its format");
  }
  for (const PassDesc& p : c.e.passes)
    for (const PassInput& in : p.inputs) {
      auto out = outputs.find(in.ref.name);
      if (out != outputs.end() &&
          (in.ref.kind == SourceKind::history ||
           (in.ref.kind == SourceKind::intermediate && in.filter == Filter::mipmap)))
        c.add(ErrorId::effect_level_use, in.loc,
              "'" + in.ref.name + "' is " + (out->second ? "an array layer" : "a mip level") +
                  ", which is " +
                  (in.ref.kind == SourceKind::history ? "not kept for the next frame"
                                                      : "not mipmapped itself") +
                  "; read it as this frame's value with 'nearest' or 'linear'");
    }
}

void checkPasses(Check& c) {
  std::set<std::string> passNames;
  for (size_t k = 0; k < c.e.passes.size(); ++k) {
    const PassDesc& p = c.e.passes[k];
    if (!passNames.insert(p.name).second)
      c.add(ErrorId::effect_duplicate_pass, p.loc, "duplicate pass name '" + p.name + "'");
    checkRepeat(c, p);
    checkWhen(c, p);
    for (const PassInput& in : p.inputs) {
      checkRef(c, p, k, in.ref);
      for (const InputRef& fb : in.ref.fallback) checkRef(c, p, k, fb);
    }
    checkRelativeSize(c, p);
    checkTile(c, p);
  }
}

}  // namespace

Status checkEffectReferences(const EffectDesc& e) {
  Check c{e, {}, {}, {}, {}};
  collectOutputs(c);
  checkNames(c);
  checkParamRefs(c);
  checkPasses(c);
  checkLevels(c);
  if (!c.errors.empty()) return c.errors;
  return Ok{};
}

}  // namespace fx::effect
