#include "engine/effect/chain_tile.h"

#include <algorithm>
#include <cmath>
#include <regex>

#include "engine/effect/pass_uniforms.h"

namespace fx::effect {
namespace {

// The tile table: workgroup shape by the axes the apron extends along. A row pass wants wide
// tiles (its apron is only left and right), a column pass tall ones. Pending the H100 sweep
// (docs/benchmarks.md, "Shared-memory tiling"), the shapes follow the copy probe's best: 32-wide
// rows of threads, several pixels per thread along a row.
enum class TileAxes : unsigned char { x, y, xy };
constexpr ComputeShape kTileShapes[] = {
    /* x  */ {32, 8, 4},
    /* y  */ {16, 16, 1},
    /* xy */ {16, 16, 1},
};

// Formats whose every value a half float holds exactly: the tile packs two channels per uint.
bool halvesHoldExactly(graph::Format f) {
  return f == graph::Format::rgba16f || f == graph::Format::rg16f || f == graph::Format::r16f ||
         f == graph::Format::r11g11b10f;
}

std::string withoutComments(const std::string& text) {
  static const std::regex comments(R"(//[^\n]*|/\*[\s\S]*?\*/)");
  return std::regex_replace(text, comments, " ");
}

// Why `sampler` cannot become an fx_tile_t in `text`: every use must be the first argument of
// fx_fetch, fx_sample, fx_sample_lod or of a function with an fx_tile_t overload.
std::string samplerBlocker(const std::string& source, const std::string& sampler) {
  const std::string text = withoutComments(source);
  const std::regex use("(\\w+)\\s*\\(\\s*" + sampler + "\\b|\\b" + sampler + "\\b");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), use); it != std::sregex_iterator();
       ++it) {
    const std::string fn = (*it)[1].str();
    if (fn.empty()) return "'" + sampler + "' is used other than as a function's argument";
    if (fn == "fx_fetch" || fn == "fx_sample" || fn == "fx_sample_lod") continue;
    if (fn.rfind("texture", 0) == 0 || fn.rfind("texelFetch", 0) == 0)
      return "it reads '" + sampler + "' directly with " + fn + "()";
    if (!std::regex_search(text, std::regex("\\b" + fn + "\\s*\\(\\s*fx_tile_t\\b")))
      return "it passes '" + sampler + "' to " + fn + "(), which has no fx_tile_t overload";
  }
  return "";
}

bool sameSize(const graph::SizeSpec& in, const std::string& inName, const graph::SizeSpec& out) {
  using Mode = graph::SizeSpec::Mode;
  if (out.mode == Mode::relative)
    return out.relativeTo == inName && out.scaleX == 1.0 && out.scaleY == 1.0;
  return in.mode == out.mode && in.scaleX == out.scaleX && in.scaleY == out.scaleY &&
         in.width == out.width && in.height == out.height && in.mode != Mode::relative;
}

// Why `prog` runs untiled; "" when it runs tiled.
std::string untiledBecause(const ExpandedChain& chain, const PassProgram& prog, PassMode mode) {
  const ProgramTile& t = *prog.tile;
  if (!t.allowed) return "tiling is off (--no-tile)";
  if (mode != PassMode::compute) return "it runs as a fragment pass";
  if (!t.blocker.empty()) return t.blocker;
  if (t.maxRadius < 0) return "its radius has no upper bound (its parameter has no 'max')";
  const SamplerBinding* in = nullptr;
  for (const SamplerBinding& b : prog.samplers)
    if (b.sampler == t.sampler) in = &b;
  if (!in || !in->id.valid() || in->history) return "'" + t.sampler + "' is not a pass output";
  const graph::ResourceDesc& r = chain.graph.resources[size_t(in->id.index)];
  const graph::ResourceDesc& o = chain.graph.resources[size_t(prog.outputId.index)];
  if (!sameSize(r.size, r.name, o.size))
    return "'" + r.name + "' is not the size of the pass's output";
  const int bytes = tileSharedBytes(t, prog.shape);
  if (bytes > kTileSharedBytes)
    return "an apron of " + std::to_string(t.maxRadius) + " px with " +
           computeShapeName(prog.shape) + " groups needs " + std::to_string(bytes) +
           " bytes of shared memory, more than the " + std::to_string(kTileSharedBytes) +
           " GL guarantees";
  return "";
}

}  // namespace

ComputeShape tileShape(bool alongX, bool alongY) {
  const TileAxes axes = alongX && alongY ? TileAxes::xy : alongX ? TileAxes::x : TileAxes::y;
  return kTileShapes[size_t(axes)];
}

int tileSharedBytes(const ProgramTile& tile, const ComputeShape& shape) {
  const int r = std::max(tile.maxRadius, 0);
  const int w = shape.pixelsPerGroupX() + (tile.alongX ? 2 * r : 0);
  const int h = shape.groupY + (tile.alongY ? 2 * r : 0);
  return w * h * (tile.packedHalves ? 8 : 16);
}

void addProgramTile(const EffectDesc& effect, const ChainEntry& entry, const PassTile& tile,
                    PassProgram& prog) {
  ProgramTile t;
  t.sampler = tile.input;
  t.alongX = tile.alongX;
  t.alongY = tile.alongY;
  t.blocker = samplerBlocker(prog.source.text, tile.input);
  // The apron: the tile's own radius, else the effect's footprint.
  const bool bounded = tile.ownRadius || effect.footprintBounded;
  const int pixels = tile.ownRadius ? tile.pixels : effect.footprint;
  const std::string& param = tile.ownRadius ? tile.param : effect.footprintParam;
  const double scale = tile.ownRadius ? tile.scale : effect.footprintScale;
  double now = pixels, most = bounded ? pixels : -1;
  if (const ParamDesc* p = param.empty() ? nullptr : effect.findParam(param)) {
    now += scale * paramValueOf(entry, *p).v[0];
    most = bounded && p->hasMax ? pixels + scale * p->max.v[0] : -1;
  }
  t.maxRadius = most < 0 ? -1 : int(std::ceil(most));
  UniformValue radius;
  radius.name = t.radiusUniform;
  radius.v[0] = float(std::ceil(std::max(now, 0.0)));
  prog.uniforms.push_back(radius);
  prog.tile = t;
}

void annotateTiles(ExpandedChain& chain) {
  for (size_t p = 0; p < chain.graph.passes.size(); ++p) {
    const ProgramId id = p < chain.passPrograms.size() ? chain.passPrograms[p] : ProgramId{};
    if (!id.valid() || !chain.programs[size_t(id.index)].tile) continue;
    PassProgram& prog = chain.programs[size_t(id.index)];
    ProgramTile& t = *prog.tile;
    graph::PassDesc& gp = chain.graph.passes[p];
    // An import's texture is the caller's (scene.color is rgba32f under --precision fp32 and in
    // the tests), so only a pass output's format is known here.
    t.packedHalves = false;
    for (const SamplerBinding& b : prog.samplers)
      if (b.sampler == t.sampler && b.id.valid()) {
        const graph::ResourceDesc& r = chain.graph.resources[size_t(b.id.index)];
        t.packedHalves = !r.imported && halvesHoldExactly(r.format);
      }
    if (!t.shapeForced) prog.shape = tileShape(t.alongX, t.alongY);
    const std::string why = untiledBecause(chain, prog, gp.mode);
    t.active = why.empty();
    if (!t.active && !t.shapeForced) prog.shape = kDefaultComputeShape;
    const char* axes = t.alongX && t.alongY ? "x and y" : t.alongX ? "x" : "y";
    gp.tileNote = t.active ? "tiled along " + std::string(axes) +
                                 ", apron <= " + std::to_string(t.maxRadius) + " px, " +
                                 computeShapeName(prog.shape) + " groups, " +
                                 std::to_string(tileSharedBytes(t, prog.shape)) + " B shared"
                           : "not tiled: " + why;
  }
}

}  // namespace fx::effect
