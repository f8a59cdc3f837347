#include "engine/effect/glsl_tile.h"

#include <algorithm>

namespace fx::effect {
namespace {

std::string str(int v) { return std::to_string(v); }

// The most apron pixels along each axis that shared memory is sized for.
std::string maxApron(const ProgramTile& t) {
  const int r = std::max(t.maxRadius, 0);
  return "ivec2(" + str(t.alongX ? r : 0) + ", " + str(t.alongY ? r : 0) + ")";
}

}  // namespace

std::string tilePrelude(const PassProgram& program) {
  const ProgramTile& t = *program.tile;
  const ComputeShape& shape = program.shape;
  const int r = std::max(t.maxRadius, 0);
  const int elements =
      (shape.pixelsPerGroupX() + (t.alongX ? 2 * r : 0)) * (shape.groupY + (t.alongY ? 2 * r : 0));
  std::string s = "// '" + t.sampler + "' is served from shared memory (docs/compiler.md).\n";
  s += "const ivec2 FX_TILE = ivec2(" + str(shape.pixelsPerGroupX()) + ", " + str(shape.groupY) +
       ");\nconst ivec2 FX_TILE_MAX_APRON = " + maxApron(t) + ";\n";
  // Half floats are stored packed, two channels a uint: the tile holds them exactly in half the
  // memory of a vec4, which doubles the apron that fits.
  if (t.packedHalves)
    s += "shared uvec2 fx_tile[" + str(elements) + "];\n" +
         "void fx_tile_store(int i, vec4 v) {\n"
         "  fx_tile[i] = uvec2(packHalf2x16(v.xy), packHalf2x16(v.zw));\n}\n"
         "vec4 fx_tile_load(int i) {\n"
         "  return vec4(unpackHalf2x16(fx_tile[i].x), unpackHalf2x16(fx_tile[i].y));\n}\n";
  else
    s += "shared vec4 fx_tile[" + str(elements) + "];\n" +
         "void fx_tile_store(int i, vec4 v) { fx_tile[i] = v; }\n"
         "vec4 fx_tile_load(int i) { return fx_tile[i]; }\n";
  s += "ivec2 fx_tile_origin;  // the first loaded texel (unclamped)\n"
       "ivec2 fx_tile_dim;     // the loaded rectangle's size\n"
       "struct fx_tile_t { int unused; };\nfx_tile_t fx_tile_in;\n";
  // Element q of the tile holds texel clamp(origin + q), so a read inside it returns what the
  // clamped texelFetch of fx_fetch would; a read outside it goes to the texture.
  s += "vec4 fx_fetch(fx_tile_t s, ivec2 p) {\n  ivec2 q = p - fx_tile_origin;\n"
       "  if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, fx_tile_dim)))\n"
       "    return fx_fetch(" +
       t.sampler +
       ", p);\n"
       "  return fx_tile_load(q.y * fx_tile_dim.x + q.x);\n}\n";
  s += "vec4 fx_sample(fx_tile_t s, vec2 uv) { return fx_sample(" + t.sampler + ", uv); }\n";
  s += "vec4 fx_sample_lod(fx_tile_t s, vec2 uv, float lod) {\n  return fx_sample_lod(" +
       t.sampler + ", uv, lod);\n}\n";
  return s + "#define FX_TILED 1\n#define " + t.sampler + " fx_tile_in\n";
}

std::string tileEpilogue(const PassProgram& program) {
  return "#undef " + program.tile->sampler + "\n";
}

std::string tiledComputeMain(const PassProgram& program) {
  const ProgramTile& t = *program.tile;
  const ComputeShape& shape = program.shape;
  const std::string axes = "ivec2(" + str(t.alongX) + ", " + str(t.alongY) + ")";
  return "void main() {\n  const int kGroupX = " + str(shape.groupX) +
         ", kPixelsX = " + str(shape.pixelsX) + ", kThreads = " + str(shape.groupX * shape.groupY) +
         ";\n" + "  ivec2 r = clamp(ivec2(" + t.radiusUniform + ") * " + axes +
         ", ivec2(0), FX_TILE_MAX_APRON);\n" +
         "  ivec2 base = ivec2(gl_WorkGroupID.xy) * FX_TILE;\n"
         "  fx_tile_origin = fx_origin + base - r;\n"
         "  fx_tile_dim = FX_TILE + 2 * r;\n"
         "  ivec2 last = textureSize(" +
         t.sampler + ", 0) - 1;\n" + R"(  int count = fx_tile_dim.x * fx_tile_dim.y;
  for (int i = int(gl_LocalInvocationIndex); i < count; i += kThreads) {
    ivec2 q = fx_tile_origin + ivec2(i % fx_tile_dim.x, i / fx_tile_dim.x);
    fx_tile_store(i, texelFetch()" +
         t.sampler + R"(, clamp(q, ivec2(0), last), 0));
  }
  barrier();
  ivec2 first = base + ivec2(gl_LocalInvocationID.xy);
)" + kStorePixels +
         "}\n";
}

}  // namespace fx::effect
