// Cross-reference checks of one effect, after its JSON parsed. Each error points at the
// reference that is wrong, so an author sees the line to fix.
#include <cctype>
#include <map>
#include <set>
#include <string>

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

}  // namespace

Status checkEffectReferences(const EffectDesc& e) {
  Errors errors;
  std::map<std::string, OutputInfo> outputs;
  std::vector<std::string> outputNames;
  for (size_t k = 0; k < e.passes.size(); ++k) {
    const PassDesc& p = e.passes[k];
    if (!outputs.emplace(p.output, OutputInfo{k, !p.repeat.empty()}).second)
      errors.push_back(makeError(p.loc, "two passes write '" + p.output + "'"));
    outputNames.push_back(p.output);
  }
  // Every name the wrapper declares (glsl_wrap.cpp) must be a GLSL name, and unique; derived
  // names ("src_size") are checked for clashes only.
  std::map<std::string, std::string> declared;  // GLSL name -> what declares it
  auto declare = [&](const std::string& name, const SourceLoc& loc, const std::string& what,
                     bool derived) {
    if (const std::string why = derived ? "" : glslNameProblem(name); !why.empty()) {
      errors.push_back(makeError(loc, what + " " + why));
      return;
    }
    auto [it, fresh] = declared.emplace(name, what);
    if (!fresh && it->second != what)
      errors.push_back(makeError(loc, what + " has the same GLSL name as " + it->second));
  };
  for (const ParamDesc& p : e.params)  // file parameters are no uniform
    if (p.type != ParamType::file) declare(p.name, p.loc, "parameter '" + p.name + "'", false);
  for (const ComputedUniform& cu : e.computed) {
    if (const std::string why = glslNameProblem(cu.name); !why.empty()) {
      errors.push_back(makeError(cu.loc, "computed uniform '" + cu.name + "' " + why));
      continue;
    }
    for (const char* suffix : {"_weights", "_radius"})
      declare(cu.name + suffix, cu.loc,
              "'" + cu.name + suffix + "' of computed uniform '" + cu.name + "'", true);
  }
  for (const PassDesc& p : e.passes) {
    if (!isPlainName(p.name))
      errors.push_back(makeError(
          p.loc, "pass name '" + p.name + "' may contain only letters, digits, '_' and '-'"));
    else if (!isPlainName(p.output))
      errors.push_back(makeError(
          p.loc, "output name '" + p.output + "' may contain only letters, digits, '_' and '-'"));
    for (const PassInput& in : p.inputs) {
      const std::string what = "sampler '" + in.sampler + "'";
      if (const std::string why = glslNameProblem(in.sampler); !why.empty()) {
        errors.push_back(makeError(in.loc, what + " " + why));
        continue;
      }
      declare(in.sampler, in.loc, what, true);
      declare(in.sampler + "_size", in.loc, "'" + in.sampler + "_size' of " + what, true);
      if (in.ref.kind == SourceKind::texture)  // a 3D LUT also gets its domain
        for (const char* suffix : {"_domain_min", "_domain_max"})
          declare(in.sampler + suffix, in.loc, "'" + in.sampler + suffix + "' of " + what, true);
    }
  }

  std::set<std::string> passNames;
  std::vector<std::string> textureNames;
  for (const TextureDesc& t : e.textures) {
    textureNames.push_back(t.name);
    if (!t.param.empty()) {
      const ParamDesc* p = e.findParam(t.param);
      if (!p || p->type != ParamType::file)
        errors.push_back(makeError(t.loc, "texture '" + t.name + "' names '" + t.param +
                                              "', which is not a file parameter"));
    }
  }
  auto numericParam = [&](const std::string& name, ParamType want) {
    const ParamDesc* p = e.findParam(name);
    return p && p->type == want;
  };
  for (const ComputedUniform& cu : e.computed)
    if (!numericParam(cu.sigmaParam, ParamType::float_))
      errors.push_back(makeError(cu.loc, "computed uniform '" + cu.name + "': '" + cu.sigmaParam +
                                             "' is not a float parameter"));
  if (!e.footprintParam.empty() && !numericParam(e.footprintParam, ParamType::float_) &&
      !numericParam(e.footprintParam, ParamType::int_))
    errors.push_back(makeError(e.footprintLoc, "footprint parameter '" + e.footprintParam +
                                                   "' is not a float or int parameter"));

  for (size_t k = 0; k < e.passes.size(); ++k) {
    const PassDesc& p = e.passes[k];
    if (!passNames.insert(p.name).second)
      errors.push_back(makeError(p.loc, "duplicate pass name '" + p.name + "'"));
    if (!p.repeat.empty() && !isIntLiteral(p.repeat) && !numericParam(p.repeat, ParamType::int_))
      errors.push_back(makeError(p.loc, "pass '" + p.name + "' repeats '" + p.repeat +
                                            "', which is neither a count nor an int parameter"));
    if (isIntLiteral(p.repeat) && (p.repeat.size() > 6 || std::stol(p.repeat) > kMaxRepeat))
      errors.push_back(makeError(p.loc, "pass '" + p.name + "' repeats " + p.repeat +
                                            " times; at most " + std::to_string(kMaxRepeat) +
                                            " are allowed"));
    std::set<std::string> samplers;
    for (const PassInput& in : p.inputs) {
      samplers.insert(in.sampler);
      std::vector<const InputRef*> refs = {&in.ref};
      for (const InputRef& fb : in.ref.fallback) refs.push_back(&fb);
      for (const InputRef* ref : refs) {
        if (ref->kind == SourceKind::texture) {
          bool found = false;
          for (const TextureDesc& t : e.textures) found |= t.name == ref->name;
          if (!found)
            errors.push_back(makeError(ref->loc, "unknown texture '" + ref->name + "'" +
                                                     didYouMean(ref->name, textureNames)));
          continue;
        }
        if (ref->kind != SourceKind::intermediate && ref->kind != SourceKind::history) continue;
        auto it = outputs.find(ref->name);
        if (it == outputs.end()) {
          errors.push_back(makeError(ref->loc, "unknown input '" + ref->name + "'" +
                                                   didYouMean(ref->name, outputNames) +
                                                   " (inputs are 'input', scene buffers, outputs "
                                                   "of earlier passes, 'history:NAME' or "
                                                   "'texture:NAME')"));
          continue;
        }
        const OutputInfo& out = it->second;
        if (ref->kind == SourceKind::intermediate && out.pass > k)
          errors.push_back(makeError(ref->loc, "'" + ref->name +
                                                   "' is written by a later pass; "
                                                   "read 'history:" +
                                                   ref->name +
                                                   "' for the previous "
                                                   "frame's value"));
        if (ref->kind == SourceKind::intermediate && out.pass == k && ref->indexExpr.empty())
          errors.push_back(makeError(ref->loc, "pass '" + p.name + "' reads its own output '" +
                                                   ref->name + "'; read 'history:" + ref->name +
                                                   "' for the previous frame's value"));
        // History too: a repeated output has one resource per instance and none without [].
        if (out.repeated && ref->indexExpr.empty())
          errors.push_back(
              makeError(ref->loc, "'" + ref->name + "' is repeated; pick an instance: '" +
                                      (ref->kind == SourceKind::history ? "history:" : "") +
                                      ref->name + "[N-1]'"));
        if (!out.repeated && !ref->indexExpr.empty())
          errors.push_back(
              makeError(ref->loc, "'" + ref->name + "' is not repeated; drop the index"));
      }
    }
    if (p.size.mode == graph::SizeSpec::Mode::relative) {
      const PassInput* of = nullptr;
      for (const PassInput& in : p.inputs)
        if (in.sampler == p.size.relativeTo) of = &in;
      if (!of)
        errors.push_back(
            makeError(p.size.relativeLoc,
                      "pass '" + p.name + "' sizes its output from '" + p.size.relativeTo +
                          "', which is not one of its inputs" +
                          didYouMean(p.size.relativeTo,
                                     std::vector<std::string>(samplers.begin(), samplers.end()))));
      else if (of->ref.kind == SourceKind::texture)
        errors.push_back(makeError(
            p.size.relativeLoc, "pass '" + p.name + "' sizes its output from '" +
                                    p.size.relativeTo + "', which is a texture, not a resource"));
    }
  }
  if (!errors.empty()) return errors;
  return Ok{};
}

}  // namespace fx::effect
