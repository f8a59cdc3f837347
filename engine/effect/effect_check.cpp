// Cross-reference checks of one effect, after its JSON parsed. Each error points at the
// reference that is wrong, so an author sees the line to fix.
#include <map>
#include <set>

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
    errors.push_back(makeError({e.file, 0, 0}, "footprint parameter '" + e.footprintParam +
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
    if (p.size.mode == graph::SizeSpec::Mode::relative && !samplers.count(p.size.ofSampler))
      errors.push_back(makeError(p.loc, "pass '" + p.name + "' sizes its output from '" +
                                            p.size.ofSampler +
                                            "', which is not one of its inputs"));
  }
  if (!errors.empty()) return errors;
  return Ok{};
}

}  // namespace fx::effect
