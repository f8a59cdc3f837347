// What a chain expands into: the graph for the compiler and, for every pass, what the GL
// executor binds and runs. Plain data, no GL.
//
// The hand-off to the executor is by typed index, never by name: a plan pass finds its program
// through ExpandedChain::programOf(PlanPass::declIndex), a program its region through
// PassProgram::region, and every binding its plan resource through a graph::ResourceId. Names
// remain for messages, plans and the UI.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/effect/chain.h"
#include "engine/effect/compute_shape.h"
#include "engine/effect/effect.h"
#include "engine/graph/graph.h"

namespace fx::effect {

// GLSL after #include expansion. Every line carries a `#line L F` mapping, where F indexes
// `files`, so compile errors map back to the user's file and line (glsl_source.h).
struct ShaderSource {
  std::string text;
  std::vector<std::string> files;  // source-string number -> path
};

struct UniformValue {
  std::string name;
  ParamType type = ParamType::float_;
  float v[4] = {0, 0, 0, 0};
  std::vector<float> array;  // computed arrays (gaussian weights); declared as float NAME[N]
};

// Indices into ExpandedChain::programs and ExpandedChain::regions.
struct ProgramId {
  int32_t index = -1;
  [[nodiscard]] bool valid() const { return index >= 0; }
};
struct RegionId {
  int32_t index = -1;
  [[nodiscard]] bool valid() const { return index >= 0; }
};

struct SamplerBinding {
  std::string sampler;   // GLSL name
  std::string resource;  // graph resource name; empty for textures
  graph::ResourceId id;  // that resource, set by linkChain(); invalid for textures
  int texture = -1;      // index into ExpandedChain::textures
  bool history = false;  // bind the previous frame's texture of `resource`
  bool is3d = false;     // a 3D LUT: sampler3D
  Filter filter = Filter::linear;
  Wrap wrap = Wrap::clamp;
};

// A tiled compute pass (effect::PassTile, chain_tile.h) for one instance. Shared memory is sized
// for the largest apron the radius's parameter allows; the apron now is the uniform
// `radiusUniform`, so a parameter edit stays a uniform edit.
struct ProgramTile {
  std::string sampler;  // served from shared memory
  std::string radiusUniform = "fx_tile_radius";
  bool alongX = true, alongY = true;
  int maxRadius = -1;         // -1: unbounded (the radius's parameter has no max)
  bool allowed = true;        // false: --no-tile
  bool shapeForced = false;   // --compute-shape chose the shape; the tile table does not
  bool active = false;        // annotateTiles(): the wrapper generates the tiled main()
  bool packedHalves = false;  // the input is a 16-bit float format: halves packed in uvec2
  std::string blocker;        // why the GLSL cannot be tiled whatever the mode; "" when it can
};

struct PassProgram {
  std::string pass;      // the graph pass name, e.g. "bloom/down[2]"
  std::string instance;  // the effect instance, e.g. "bloom" or "bloom#2"
  std::string effect;    // the effect name
  ShaderSource source;
  std::vector<std::pair<std::string, std::string>> defines;
  std::vector<SamplerBinding> samplers;
  std::vector<UniformValue> uniforms;      // parameters and computed uniforms
  std::vector<std::string> enumConstants;  // "#define TONEMAP_OPERATOR_ACES_HILL 3" lines
  int iteration = 0, iterations = 1;
  PassMode mode = PassMode::auto_;  // what the effect asks for; the chosen mode is the plan's
  ComputeShape shape;               // threads to pixels when it runs as compute
  std::optional<ProgramTile> tile;  // a tiled pass
  std::string output;               // graph resource written
  graph::ResourceId outputId;       // that resource, set by linkChain()
  graph::Format format = graph::Format::rgba16f;
  // The masked or area entry whose screen region confines this pass: its effect passes that
  // write images of the screen run inside the region grown by the footprint, its composite
  // inside the region itself. Invalid: the pass covers its whole output.
  RegionId region;
  bool composite = false;
};

struct TextureAsset {
  std::string path;
  bool lut3d = false;
  Filter filter = Filter::linear;
  Wrap wrap = Wrap::clamp;
  bool srgb = false;
  // Where the file is named: the chain entry's parameter value, else the effect file's texture
  // declaration. Errors about the file as a whole are reported there (atNamingSite). Not part
  // of the texture's identity: two entries naming one file share one texture.
  SourceLoc namedAt;

  bool operator==(const TextureAsset& o) const {
    return path == o.path && lut3d == o.lut3d && filter == o.filter && wrap == o.wrap &&
           srgb == o.srgb;
  }
};

struct ExpandedChain {
  graph::Graph graph;
  std::vector<PassProgram> programs;  // one per graph pass that runs a shader
  std::vector<TextureAsset> textures;
  std::vector<std::string> files;  // every file read (JSON, GLSL, includes, textures): to watch
  std::vector<Warning> warnings;
  std::string inputImage;  // the chain's default input image, "" when none
  std::string scenePath;   // the chain's scene, "" when none
  // Masked and area entries (chain_mask.h): the screen region each one is confined to. The
  // passes it confines say so themselves (PassProgram::region).
  struct Region {
    std::string instance;
    std::string mask;               // the mask's name; "" for an area
    std::optional<ChainArea> area;  // set for an area
    int stencil = 0;                // the mask's stencil value; 0 for an area
    int footprint = -1;             // viewport pixels the effect reads outside; -1 unbounded
  };
  std::vector<Region> regions;
  // The mask pass (there is one when an entry is masked) draws stencilMasks[i] with stencil
  // value i + 1 into kMaskStencil.
  std::vector<std::string> stencilMasks;
  std::vector<ChainMask> chainMasks;  // masks the chain declares: the mask pass's geometry
  // The program of every graph pass, by Graph::passes index (PlanPass::declIndex); invalid for
  // the scene and mask passes, which run no effect shader. Set by linkChain().
  std::vector<ProgramId> passPrograms;

  // The program a plan pass runs, or null.
  [[nodiscard]] const PassProgram* programOf(int declIndex) const {
    const ProgramId id =
        size_t(declIndex) < passPrograms.size() ? passPrograms[size_t(declIndex)] : ProgramId{};
    return id.valid() ? &programs[size_t(id.index)] : nullptr;
  }
};

}  // namespace fx::effect
