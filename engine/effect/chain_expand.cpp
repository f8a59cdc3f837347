#include "engine/effect/chain_expand.h"
#include "engine/core/error_ids.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "engine/effect/chain_annotate.h"
#include "engine/effect/chain_file.h"
#include "engine/effect/chain_fuse.h"
#include "engine/effect/chain_levels.h"
#include "engine/effect/chain_mask.h"
#include "engine/effect/chain_tile.h"
#include "engine/effect/glsl_source.h"
#include "engine/effect/glsl_wrap.h"
#include "engine/effect/index_expr.h"
#include "engine/effect/pass_uniforms.h"

namespace fx::effect {
namespace {

std::string indexed(const std::string& base, bool repeated, long i) {
  return repeated ? base + "[" + std::to_string(i) + "]" : base;
}

// The built-in pass that copies the chain's result to `output` when the last effect's result
// cannot be written there directly (it is a history resource, or there is no effect at all).
// Same size: an exact texel copy. A bilinear tap at a texel centre is not one, since fp32
// rounding of uv leaves weights ~1e-6 on the neighbours (and 0 * Inf = NaN).
const char* kPresentSource =
    "vec4 effect(vec2 uv, ivec2 pixel) {\n"
    "  if (ivec2(src_size.xy) == ivec2(fx_resolution)) return fx_fetch(src, pixel);\n"
    "  return fx_sample(src, uv);\n"
    "}\n";

class Expander {
 public:
  Expander(const Chain& chain, EffectLibrary& library) : chain_(chain), library_(library) {}

  Result<ExpandedChain> run(const ExpandOptions& options) {
    fp32_ = options.fp32;
    levels_ = options.levels;
    out_.graph.file = chain_.file;
    out_.files.push_back(chain_.file);
    importResource(graph::kSceneColor);
    graph::ResourceDesc output = *graph::importedDefault(graph::kOutput);
    output.format = chain_.outputFormat;
    out_.graph.resources.push_back(output);
    out_.graph.outputs.push_back(graph::kOutput);

    // Chain masks hide scene masks of the same name.
    std::vector<std::string> masks = options.masks;
    for (const ChainMask& m : chain_.masks) {
      if (std::find(masks.begin(), masks.end(), m.name) == masks.end()) masks.push_back(m.name);
      out_.chainMasks.push_back(m);
    }
    InstanceNamer names;
    std::string current = graph::kSceneColor;
    const auto lastEnabled = std::find_if(chain_.entries.rbegin(), chain_.entries.rend(),
                                          [](const ChainEntry& e) { return e.enabled; });
    for (const ChainEntry& entry : chain_.entries) {
      if (!entry.enabled) continue;
      if (!entry.mask.empty()) {
        if (Status st = checkMaskName(entry, masks); !st) {
          append(st.errors());
          continue;
        }
      }
      auto effect =
          library_.find(entry.effect, entry.effectLoc.file.empty() ? entry.loc : entry.effectLoc);
      if (!effect) {
        append(effect.errors());
        continue;
      }
      const std::string instance = names.next(entry.name.empty() ? entry.effect : entry.name);
      const std::string previous = current;
      const size_t firstProgram = out_.programs.size();
      current = expandEffect(*effect.value(), entry, instance, current);
      if (!entry.mask.empty() || entry.area) {
        auto masked =
            addRegionComposite(out_, entry, *effect.value(), instance, firstProgram, previous,
                               current, promote(graph::Format::rgba16f), &entry == &*lastEnabled);
        if (!masked) append(masked.errors());
        current = masked ? masked.value() : current;
      }
    }
    if (!errors_.empty()) return errors_;
    finishOutput(current);
    fusePointwise(
        out_,
        [this](const PassProgram& p) {
          // The instance's own pass, not its mask composite (same instance, effect "masked").
          auto it = pointwise_.find(p.instance);
          return it != pointwise_.end() && it->second.first == p.effect && it->second.second;
        },
        options.fuse && chain_.fuse);
    if (options.scenePass) addScenePass();
    for (PassProgram& p : out_.programs) {
      p.shape = options.shape.value_or(kDefaultComputeShape);
      if (p.tile) p.tile->allowed = options.tile, p.tile->shapeForced = options.shape.has_value();
    }
    if (Status st = linkChain(out_); !st) return st.errors();
    markMipmappedReads(out_);
    annotateModes(out_, options.mode);
    annotateTiles(out_);
    return std::move(out_);
  }

 private:
  struct Instance {
    const EffectDesc* effect;
    const ChainEntry* entry;
    std::string name;
    std::string input;                   // the previous effect's result
    std::map<std::string, long> counts;  // pass output -> instance count
  };

  void importResource(const std::string& name) {
    if (!findResource(name)) out_.graph.resources.push_back(*graph::importedDefault(name));
  }

  // An input image has no depth, velocity or normals: the import keeps the location of the
  // first entry that reads it, where the executor refuses the chain when no scene renders it.
  void markSceneRead(const std::string& name, const SourceLoc& entry) {
    graph::ResourceDesc* r = findResource(name);
    if (r && name != graph::kSceneColor && r->loc.file.empty()) r->loc = entry;
  }

  graph::ResourceDesc* findResource(const std::string& name) {
    for (graph::ResourceDesc& r : out_.graph.resources)
      if (r.name == name) return &r;
    return nullptr;
  }

  void append(const Errors& errors) { errors_.insert(errors_.end(), errors.begin(), errors.end()); }

  // Each file once: an effect used twice, or an include shared by two shaders, is one watch.
  void addFile(const std::string& path) {
    if (std::find(out_.files.begin(), out_.files.end(), path) == out_.files.end())
      out_.files.push_back(path);
  }

  // The scene pass writes scene.color and the other scene buffers only where a pass reads them,
  // so the plan shows what is rendered (docs/architecture.md, "Principles": compute only what
  // the scene needs). First in declaration order, as the source of the frame.
  void addScenePass() {
    graph::PassDesc scene;
    scene.name = "scene";
    scene.kind = graph::PassKind::scene;
    scene.writes.push_back(graph::kSceneColor);
    for (const char* b : {graph::kSceneDepth, graph::kSceneVelocity, graph::kSceneNormal}) {
      bool read = false;
      for (const graph::PassDesc& p : out_.graph.passes)
        read |= std::find(p.reads.begin(), p.reads.end(), b) != p.reads.end();
      if (read) scene.writes.push_back(b);
    }
    out_.graph.passes.insert(out_.graph.passes.begin(), scene);
  }

  long repeatCount(const Instance& inst, const PassDesc& p) {
    if (!p.whenParam.empty()) {
      const ParamDesc* param = inst.effect->findParam(p.whenParam);
      const size_t choice = size_t(paramValueOf(*inst.entry, *param).v[0]);
      const bool runs = choice < param->choices.size() &&
                        std::find(p.whenChoices.begin(), p.whenChoices.end(),
                                  param->choices[choice]) != p.whenChoices.end();
      if (!runs) return 0;
    }
    if (p.repeat.empty()) return 1;
    if (const ParamDesc* param = inst.effect->findParam(p.repeat))
      return long(paramValueOf(*inst.entry, *param).v[0]);
    return std::stol(p.repeat);
  }

  // The graph resource (or texture) an input reference names for iteration i. In the index,
  // N is the instance count of the pass referenced, so "up[N-1]" is up's last instance from any
  // pass, repeated or not (effect_check suggests exactly that spelling).
  bool resolveRef(Instance& inst, const InputRef& ref, long i, SamplerBinding* out) {
    switch (ref.kind) {
      case SourceKind::input: out->resource = inst.input; return true;
      case SourceKind::scene:
        importResource(ref.name);
        markSceneRead(ref.name, inst.entry->loc);
        out->resource = ref.name;
        return true;
      case SourceKind::texture: return bindTexture(inst, ref, out);
      case SourceKind::intermediate:
      case SourceKind::history: break;
    }
    const long count = inst.counts.count(ref.name) ? inst.counts[ref.name] : 0;
    long index = 0;
    if (!ref.indexExpr.empty()) index = *evalIndexExpr(ref.indexExpr, i, count, nullptr);
    if (index < 0 || index >= std::max(count, 1L) || count == 0) {
      if (!ref.fallback.empty()) return resolveRef(inst, ref.fallback[0], i, out);
      errors_.push_back(makeError(ErrorId::effect_index_out_of_range, ref.loc,
                                  "'" + ref.name + "[" + ref.indexExpr + "]' is " +
                                      std::to_string(index) + " at i=" + std::to_string(i) +
                                      ", outside 0.." + std::to_string(count - 1) +
                                      ", and the input has no 'fallback'"));
      return false;
    }
    if (ref.kind == SourceKind::intermediate && ref.name == currentOutput_ && index >= i) {
      // Iteration i itself or a later one: a self-read or a cycle the compiler would report
      // without saying which index is wrong.
      errors_.push_back(makeError(ErrorId::effect_index_forward, ref.loc,
                                  "'" + ref.name + "[" + ref.indexExpr + "]' is " +
                                      std::to_string(index) + " at i=" + std::to_string(i) +
                                      "; a repeated pass reads only its own earlier "
                                      "iterations (an index below i)"));
      return false;
    }
    out->resource = indexed(inst.name + "/" + ref.name, !ref.indexExpr.empty(), index);
    if (ref.kind == SourceKind::history) {
      out->history = true;
      if (graph::ResourceDesc* r = findResource(out->resource)) r->history = true;
      pendingHistory_.push_back(out->resource);
    }
    return true;
  }

  bool bindTexture(const Instance& inst, const InputRef& ref, SamplerBinding* out) {
    for (const TextureDesc& t : inst.effect->textures) {
      if (t.name != ref.name) continue;
      std::string path = t.file;
      SourceLoc namedAt = t.loc;
      if (!t.param.empty()) {
        path = paramValueOf(*inst.entry, *inst.effect->findParam(t.param)).path;
        if (auto it = inst.entry->paramLocs.find(t.param); it != inst.entry->paramLocs.end())
          namedAt = it->second;
      }
      TextureAsset asset{path,        path.size() > 5 && path.substr(path.size() - 5) == ".cube",
                         out->filter, out->wrap,
                         t.srgb,      namedAt};
      out->is3d = asset.lut3d;
      for (size_t k = 0; k < out_.textures.size(); ++k)
        if (out_.textures[k] == asset) return out->texture = int(k), true;
      out_.textures.push_back(asset);
      addFile(path);
      out->texture = int(out_.textures.size()) - 1;
      return true;
    }
    return false;  // checkEffectReferences() guarantees this is unreachable
  }

  const ShaderSource* shader(const PassDesc& p) {
    auto it = shaders_.find(p.shader);
    if (it != shaders_.end()) return &it->second;
    // Shaders and their includes come from the effect search path (so one effect may use
    // another's shader or effects/common), the effect's own search folder or the chain's
    // folder, nowhere else.
    std::vector<std::string> roots = library_.searchPath();
    const std::filesystem::path effectDir = std::filesystem::path(p.shaderLoc.file).parent_path();
    if (!p.shaderLoc.file.empty()) roots.push_back(effectDir.parent_path().generic_string());
    if (!chain_.file.empty())
      roots.push_back(std::filesystem::path(chain_.file).parent_path().generic_string());
    for (std::string& r : roots)
      if (r.empty()) r = ".";
    auto src = loadGlsl(p.shader, roots);
    if (!src) {
      for (Error e : src.errors()) {
        if (e.loc.line == 0) e.loc = p.shaderLoc;
        errors_.push_back(e);
      }
      return nullptr;
    }
    for (size_t k = 1; k < src->files.size(); ++k) addFile(src->files[k]);
    return &shaders_.emplace(p.shader, std::move(src.value())).first->second;
  }

  // The resource a pass instance writes, sized as the pass says; a relative size names one of
  // the pass's samplers, and the resource is sized from what that sampler reads.
  graph::ResourceDesc outputResource(const PassDesc& p, const PassProgram& prog) {
    graph::ResourceDesc res;
    res.name = prog.output;
    res.format = prog.format;
    res.loc = p.loc;
    res.size = p.size;
    res.size.relativeLoc = {};
    if (p.size.mode != graph::SizeSpec::Mode::relative) return res;
    res.size.relativeTo.clear();
    for (const SamplerBinding& b : prog.samplers)
      if (b.sampler == p.size.relativeTo) res.size.relativeTo = b.resource;
    if (res.size.relativeTo.empty())
      errors_.push_back(makeError(ErrorId::effect_size_of_texture, p.loc,
                                  "pass '" + p.name + "' sizes its output from '" +
                                      p.size.relativeTo + "', which is a texture"));
    return res;
  }

  // Iteration i of n of pass `p` of one effect instance: its program, graph pass and output
  // resource, and its level or layer write. Returns the output's name.
  std::string expandInstance(Instance& inst, const PassDesc& p, const ShaderSource* src, long i,
                             long n, std::vector<LevelWrite>& levelWrites) {
    const std::string& instance = inst.name;
    const bool repeated = !p.repeat.empty();
    PassProgram prog;
    prog.pass = indexed(instance + "/" + p.name, repeated, i);
    prog.instance = instance;
    prog.effect = inst.effect->name;
    prog.iteration = int(i);
    prog.iterations = int(n);
    prog.mode = p.mode;
    prog.defines = p.defines;
    prog.format = promote(p.format);
    prog.output = indexed(instance + "/" + p.output, repeated, i);
    if (src) prog.source = *src;
    graph::PassDesc gp;
    gp.name = prog.pass;
    gp.effect = instance;
    gp.loc = p.loc;
    for (const PassInput& in : p.inputs) {
      SamplerBinding b;
      b.sampler = in.sampler;
      b.filter = in.filter;
      b.wrap = in.wrap;
      if (!resolveRef(inst, in.ref, i, &b)) continue;
      if (!b.resource.empty() &&
          std::find(gp.reads.begin(), gp.reads.end(), b.resource) == gp.reads.end())
        gp.reads.push_back(b.resource);
      prog.samplers.push_back(b);
    }
    gp.writes.push_back(prog.output);
    if (!p.levelTexture.empty())
      levelWrites.push_back({instance + "/" + p.levelTexture,
                             evalIndexExpr(p.levelIndex, i, n, nullptr).value_or(-1), prog.output,
                             p.levelLoc, p.levelLayer});
    graph::ResourceDesc res = outputResource(p, prog);
    addParamUniforms(*inst.effect, *inst.entry, prog);
    if (p.tile) addProgramTile(*inst.effect, *inst.entry, *p.tile, prog);
    out_.graph.resources.push_back(res);
    out_.graph.passes.push_back(gp);
    out_.programs.push_back(std::move(prog));
    return out_.programs.back().output;
  }

  std::string expandEffect(const EffectDesc& effect, const ChainEntry& entry,
                           const std::string& instance, const std::string& input) {
    addFile(effect.file);
    Instance inst{&effect, &entry, instance, input, {}};
    std::string result = input;
    for (const PassDesc& p : effect.passes) inst.counts[p.output] = repeatCount(inst, p);
    // Pointwise per instance: passes that this instance's parameters run 0 times do not count,
    // so an effect whose optional pass is off (tonemap's LUT bake) still fuses.
    int live = 0;
    for (const PassDesc& p : effect.passes) live += inst.counts[p.output] > 0;
    const PassDesc& lastPass = effect.passes.back();
    pointwise_[instance].first = effect.name;
    pointwise_[instance].second = effect.footprintBounded && effect.footprint == 0 &&
                                  effect.footprintParam.empty() && live == 1 &&
                                  lastPass.repeat.empty();
    std::vector<LevelWrite> levelWrites;
    for (const PassDesc& p : effect.passes) {
      const long n = inst.counts[p.output];
      if (n > kMaxRepeat) {
        errors_.push_back(makeError(
            ErrorId::effect_repeat_too_many, entry.params.count(p.repeat) ? entry.loc : p.loc,
            "pass '" + p.name + "' of '" + instance + "' repeats " + std::to_string(n) +
                " times ('" + p.repeat + "'); at most " + std::to_string(kMaxRepeat) +
                " are allowed"));
        continue;
      }
      currentOutput_ = p.output;
      const ShaderSource* src = shader(p);
      for (long i = 0; i < n; ++i) result = expandInstance(inst, p, src, i, n, levelWrites);
      // A pass switched off by "when" may be the last: the result is then the last pass that
      // ran, and some pass must have.
      const bool ranAny = result != input;
      if (n <= 0 && &p == &effect.passes.back() && (p.whenParam.empty() || !ranAny))
        errors_.push_back(makeError(ErrorId::effect_repeat_zero, p.loc,
                                    "the last pass of '" + effect.name + "' repeats " +
                                        std::to_string(n) + " times; it must run at least once"));
    }
    // History reads may name resources declared after the reading pass.
    for (const std::string& name : pendingHistory_)
      if (graph::ResourceDesc* r = findResource(name)) r->history = true;
    pendingHistory_.clear();
    if (levels_ && errors_.empty())
      if (Status st = packLevels(out_, levelWrites, result); !st) append(st.errors());
    return result;
  }

  // Point the last pass at `output`, or add a copy when its result must stay a resource.
  void finishOutput(const std::string& result) {
    graph::ResourceDesc* res = findResource(result);
    // Writing `output` directly also gives the pass the viewport's size, so only a pass that is
    // viewport-sized anyway may; a half-size or absolute result is copied (and scaled) instead.
    const bool direct = !out_.programs.empty() && out_.programs.back().output == result && res &&
                        !res->history && !res->imported &&
                        res->size.mode == graph::SizeSpec::Mode::viewport &&
                        res->size.scaleX == 1.0 && res->size.scaleY == 1.0;
    if (direct) {
      PassProgram& last = out_.programs.back();
      last.output = graph::kOutput;
      last.format = chain_.outputFormat;
      out_.graph.passes.back().writes = {graph::kOutput};
      out_.graph.resources.erase(out_.graph.resources.begin() +
                                 (res - out_.graph.resources.data()));
      return;
    }
    PassProgram prog;
    prog.pass = "present";
    prog.instance = prog.effect = "present";
    prog.source.files = {kPreludeName, "<fxgraph present>"};
    prog.source.text = lineDirective(1, 1) + kPresentSource;
    prog.output = graph::kOutput;
    prog.format = chain_.outputFormat;
    SamplerBinding b;
    b.sampler = "src";
    b.resource = result;
    prog.samplers.push_back(b);
    graph::PassDesc gp;
    gp.name = "present";
    gp.effect = "present";
    gp.reads = {result};
    gp.writes = {graph::kOutput};
    out_.graph.passes.push_back(gp);
    out_.programs.push_back(std::move(prog));
  }

  graph::Format promote(graph::Format f) const {
    if (!fp32_) return f;
    switch (f) {
      case graph::Format::rgba16f: return graph::Format::rgba32f;
      case graph::Format::rg16f: return graph::Format::rg32f;
      case graph::Format::r16f: return graph::Format::r32f;
      default: return f;
    }
  }

  bool fp32_ = false;
  bool levels_ = true;
  const Chain& chain_;
  EffectLibrary& library_;
  ExpandedChain out_;
  Errors errors_;
  std::map<std::string, ShaderSource> shaders_;
  std::vector<std::string> pendingHistory_;
  std::string currentOutput_;  // the output of the pass being expanded, for self-reads
  // instance -> (its effect, whether its one live pass reads only at its own pixel)
  std::map<std::string, std::pair<std::string, bool>> pointwise_;
};

}  // namespace

Result<ExpandedChain> expandChain(const Chain& chain, EffectLibrary& library,
                                  const ExpandOptions& options) {
  auto out = Expander(chain, library).run(options);
  if (out) {
    out->inputImage = chain.input;
    out->scenePath = chain.scene;
  }
  return out;
}

}  // namespace fx::effect
