// An effect as loaded from its JSON file (docs/effect-format.md): parameters, inputs, passes and
// textures. Plain data; effect_file.cpp fills it, chain_expand.cpp turns instances into graph
// passes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/graph/format.h"
#include "engine/graph/graph.h"

namespace fx::effect {

enum class ParamType : uint8_t {
  float_,
  int_,
  bool_,
  enum_,
  vec2,
  vec3,
  vec4,
  color3,
  color4,
  file
};

[[nodiscard]] std::string_view paramTypeName(ParamType t);
[[nodiscard]] int paramComponents(ParamType t);  // 1 for scalars, enum, bool; 2..4 for vectors

// A parameter value: up to four numbers, or a path for `file` parameters.
struct ParamValue {
  double v[4] = {0, 0, 0, 0};
  std::string path;  // file parameters, resolved relative to the file that set it
};

struct ParamDesc {
  std::string name;  // also the GLSL uniform name
  ParamType type = ParamType::float_;
  ParamValue defaultValue;
  ParamValue min, max;  // per component; ignored for bool, enum and file
  bool hasMin = false, hasMax = false;
  double step = 0.0;  // 0: the UI chooses
  std::string label, description;
  std::vector<std::string> choices;  // enum: the value is the choice's index
  // A setting that trades speed against accuracy (docs/speed-vs-error.md): the viewer shows its
  // value next to the effect's measured cost.
  bool quality = false;
  SourceLoc loc;
};

enum class Filter : uint8_t { nearest, linear, mipmap };
enum class Wrap : uint8_t { clamp, repeat, mirror };

// Where a pass input comes from.
enum class SourceKind : uint8_t {
  input,         // the previous effect's output (the scene colour for the first effect)
  scene,         // scene.color, scene.depth, scene.velocity or scene.normal (`name`)
  intermediate,  // the output of a pass of this effect (`name`, with an optional `index`)
  history,       // the previous frame of a resource of this effect (`name`, "output" allowed)
  texture,       // one of the effect's textures (`name`)
};

// A reference into a repeated pass: "down[i-1]". The index is a small integer expression over
// the iteration `i` and the count `N`, evaluated at expansion; out of range selects `fallback`.
struct InputRef {
  SourceKind kind = SourceKind::input;
  std::string name;
  std::string indexExpr;           // empty: not indexed
  std::vector<InputRef> fallback;  // used when indexExpr evaluates out of range (0 or 1 entries)
  SourceLoc loc;
};

struct PassInput {
  std::string sampler;  // the GLSL sampler name
  InputRef ref;
  Filter filter = Filter::linear;
  Wrap wrap = Wrap::clamp;
  SourceLoc loc;
};

// One mode type from effect file to executor (graph.h).
using graph::PassMode;

// The most instances a repeated pass may have: a backstop against a count parameter without a
// 'max' set to millions.
inline constexpr int kMaxRepeat = 256;

// Tiled execution of a compute pass (docs/effect-format.md, "tile"): each workgroup loads the
// pixels it writes plus an apron of one input into shared memory once, and fx_fetch on that
// input reads them from there, so a blur's taps stop re-reading the texture.
struct PassTile {
  std::string input;                  // the sampler served from shared memory
  bool alongX = true, alongY = true;  // the axes the apron extends along ("axes": "x", "y", "xy")
  // The apron in pixels, pixels + scale * param as in a footprint; without "radius", the
  // effect's footprint.
  bool ownRadius = false;
  int pixels = 0;
  std::string param;
  double scale = 1.0;
  SourceLoc loc;
};

struct PassDesc {
  std::string name;
  std::string shader;  // path, resolved against the effect file's folder
  SourceLoc shaderLoc;
  std::vector<PassInput> inputs;
  std::string output;  // resource name, unique in the effect
  graph::Format format = graph::Format::rgba16f;
  graph::SizeSpec size;  // relative: relativeTo names one of `inputs`' samplers
  std::string repeat;    // empty, or an int parameter (or literal) giving the instance count
  // "when": {PARAM: CHOICES}: the pass runs only while the enum parameter `whenParam` has one
  // of `whenChoices` (indices into its choices); otherwise it has no instance, as a repeat of 0.
  std::string whenParam;
  std::vector<std::string> whenChoices;
  SourceLoc whenLoc;
  PassMode mode = PassMode::auto_;
  std::vector<std::pair<std::string, std::string>> defines;  // injected as #define NAME VALUE
  std::optional<PassTile> tile;
  // "level": "TEXTURE.mip[EXPR]" or "TEXTURE.layer[EXPR]" (docs/effect-format.md, "textures of
  // levels"): each instance's output is mip level (or, with `levelLayer`, array layer) EXPR
  // (over i and N, this pass's own count) of the instance's texture TEXTURE instead of a texture
  // of its own. Empty: an ordinary output.
  std::string levelTexture, levelIndex;
  bool levelLayer = false;
  SourceLoc levelLoc;
  SourceLoc loc;
};

struct TextureDesc {
  std::string name;  // the sampler-facing name used by InputRef{texture}
  std::string file;  // relative to the effect file, or empty when `param` names a file param
  std::string param;
  bool lut3d = false;  // a .cube file: a 3D texture
  bool srgb = false;   // decode sRGB PNGs to linear on load (colour images, not data)
  SourceLoc loc;
};

// Uniforms computed on the CPU from parameters.
struct ComputedUniform {
  enum class Function : uint8_t { gaussian };
  std::string name;  // prefix: gaussian gives NAME_weights[], NAME_radius
  Function function = Function::gaussian;
  std::string sigmaParam;
  double sigmaScale = 1.0;  // "scale": the kernel's sigma is this times the parameter's value
  SourceLoc loc;
};

struct EffectDesc {
  std::string name;
  std::string file;  // the effect.json path
  std::string dir;   // its folder, for resolving shader and texture paths
  std::string description;
  std::vector<ParamDesc> params;
  std::vector<TextureDesc> textures;
  std::vector<ComputedUniform> computed;
  std::vector<PassDesc> passes;  // the last pass's output is the effect's result
  // How far (in viewport pixels) outside a region the effect reads: footprint + footprintScale *
  // footprintParam. Masked and area instances run inside their region grown by it. Unbounded
  // (the default, and "footprint": "unbounded") runs them over the whole viewport.
  bool footprintBounded = false;
  int footprint = 0;
  std::string footprintParam;  // optional: a parameter scaling the footprint (e.g. sigma * 3)
  double footprintScale = 0.0;
  SourceLoc footprintLoc;  // the 'footprint' parameter's value, for errors about it

  [[nodiscard]] const ParamDesc* findParam(const std::string& n) const;
};

}  // namespace fx::effect
