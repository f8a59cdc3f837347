#include "engine/effect/pass_uniforms.h"

#include "engine/effect/gaussian.h"

namespace fx::effect {
namespace {

// "aces_hill" -> "ACES_HILL", for enum constants.
std::string upper(std::string s) {
  for (char& ch : s) ch = (ch >= 'a' && ch <= 'z') ? char(ch - 'a' + 'A') : (ch == '.' ? '_' : ch);
  return s;
}

}  // namespace

ParamValue paramValueOf(const ChainEntry& entry, const ParamDesc& param) {
  auto it = entry.params.find(param.name);
  return it != entry.params.end() ? it->second : param.defaultValue;
}

void addParamUniforms(const EffectDesc& effect, const ChainEntry& entry, PassProgram& prog) {
  for (const ParamDesc& p : effect.params) {
    if (p.type == ParamType::file) continue;
    UniformValue u;
    u.name = p.name;
    u.type = p.type;
    const ParamValue v = paramValueOf(entry, p);
    for (int k = 0; k < 4; ++k) u.v[k] = float(v.v[k]);
    prog.uniforms.push_back(u);
    for (size_t c = 0; c < p.choices.size(); ++c)
      prog.enumConstants.push_back("#define " + upper(p.name) + "_" + upper(p.choices[c]) + " " +
                                   std::to_string(c));
  }
  for (const ComputedUniform& cu : effect.computed) {
    const double sigma = cu.sigmaScale * paramValueOf(entry, *effect.findParam(cu.sigmaParam)).v[0];
    const std::vector<double> w = gaussianWeights(sigma);
    UniformValue weights;
    weights.name = cu.name + "_weights";
    weights.array.assign(size_t(kMaxGaussianRadius) + 1, 0.0f);
    for (size_t k = 0; k < w.size(); ++k) weights.array[k] = float(w[k]);
    UniformValue radius;
    radius.name = cu.name + "_radius";
    radius.type = ParamType::int_;
    radius.v[0] = float(w.size() - 1);
    prog.uniforms.push_back(weights);
    prog.uniforms.push_back(radius);
  }
}

}  // namespace fx::effect
