#include "engine/effect/glsl_wrap.h"

#include <algorithm>
#include <set>

#include "engine/effect/builtins.h"
#include "engine/effect/glsl_source.h"
#include "engine/effect/glsl_tile.h"

namespace fx::effect {
namespace {

const char* glslType(ParamType t) {
  switch (t) {
    case ParamType::float_: return "float";
    case ParamType::int_:
    case ParamType::enum_: return "int";
    case ParamType::bool_: return "bool";
    case ParamType::vec2: return "vec2";
    case ParamType::vec3:
    case ParamType::color3: return "vec3";
    case ParamType::vec4:
    case ParamType::color4: return "vec4";
    case ParamType::file: return "";
  }
  return "";
}

// Built-in uniforms (builtins.h) for `scope`, one declaration a line. Unused ones are optimised
// away by the driver.
std::string builtinDeclarations(BuiltinScope scope) {
  std::string s;
  for (const BuiltinInfo& b : kBuiltinInfo)
    if (b.scope == scope)
      s += std::string("uniform ") + b.type + " " + b.name + ";  // " + b.doc + "\n";
  return s;
}

// Helpers every pass can use.
const char* kHelpers = R"(vec4 fx_sample(sampler2D s, vec2 uv) { return textureLod(s, uv, 0.0); }
vec4 fx_sample_lod(sampler2D s, vec2 uv, float lod) { return textureLod(s, uv, lod); }
vec4 fx_sample(sampler3D s, vec3 uvw) { return textureLod(s, uvw, 0.0); }
// texelFetch with clamp-to-edge addressing: reads outside the image repeat its border.
vec4 fx_fetch(sampler2D s, ivec2 p) {
  return texelFetch(s, clamp(p, ivec2(0), textureSize(s, 0) - 1), 0);
}
)";

// The compute entry point for the program's shape: each thread writes `pixelsX` pixels of one
// row, a workgroup width apart, clipped to the dispatch rectangle (fx_origin, fx_extent).
std::string computeMain(const PassProgram& program) {
  const ComputeShape& shape = program.shape;
  std::string s = "layout(local_size_x = " + std::to_string(shape.groupX) +
                  ", local_size_y = " + std::to_string(shape.groupY) + ") in;\n";
  s += std::string("layout(") + imageFormatQualifier(program.format) +
       ", binding = 0) uniform writeonly image2D fx_out_image;\n";
  s += builtinDeclarations(BuiltinScope::compute);
  if (program.tile && program.tile->active) return s + tiledComputeMain(program);
  if (shape.pixelsX == 1)
    return s + R"(void main() {
  ivec2 local = ivec2(gl_GlobalInvocationID.xy);
  if (local.x >= fx_extent.x || local.y >= fx_extent.y) return;
  ivec2 p = fx_origin + local;
  imageStore(fx_out_image, p, effect((vec2(p) + 0.5) * fx_texel, p));
}
)";
  const std::string gx = std::to_string(shape.groupX), px = std::to_string(shape.pixelsX);
  return s + "void main() {\n  const int kGroupX = " + gx + ", kPixelsX = " + px + ";\n" + R"(
  ivec2 first = ivec2(int(gl_WorkGroupID.x) * kGroupX * kPixelsX + int(gl_LocalInvocationID.x),
                      int(gl_GlobalInvocationID.y));
)" + kStorePixels +
         "}\n";
}

}  // namespace

const char* const kStorePixels = R"(  if (first.y >= fx_extent.y) return;
  for (int i = 0; i < kPixelsX; ++i) {
    ivec2 local = ivec2(first.x + i * kGroupX, first.y);
    if (local.x >= fx_extent.x) return;
    ivec2 p = fx_origin + local;
    imageStore(fx_out_image, p, effect((vec2(p) + 0.5) * fx_texel, p));
  }
)";

const char* imageFormatQualifier(graph::Format f) {
  switch (f) {
    case graph::Format::rgba8: return "rgba8";
    case graph::Format::rgba16f: return "rgba16f";
    case graph::Format::rgba32f: return "rgba32f";
    case graph::Format::r8: return "r8";
    case graph::Format::rg8: return "rg8";
    case graph::Format::r16f: return "r16f";
    case graph::Format::rg16f: return "rg16f";
    case graph::Format::r32f: return "r32f";
    case graph::Format::rg32f: return "rg32f";
    case graph::Format::r11g11b10f: return "r11f_g11f_b10f";
    case graph::Format::rgb10a2: return "rgb10_a2";
    default: return "";
  }
}

PassMode chooseMode(const PassProgram& program, PassMode force, std::string* reason) {
  if (*imageFormatQualifier(program.format) == '\0') {
    if (reason)
      *reason = std::string(graph::formatName(program.format)) + " cannot be written by imageStore";
    return PassMode::fragment;
  }
  const PassMode want = force != PassMode::auto_ ? force : program.mode;
  if (want == PassMode::fragment) {
    if (reason) *reason = force != PassMode::auto_ ? "forced by --mode" : "the effect asks for it";
    return PassMode::fragment;
  }
  if (reason) reason->clear();
  return PassMode::compute;
}

std::string wrapShader(const PassProgram& program, PassMode mode) {
  // Engine lines are numbered past the source's (glsl_source.h), so none can be taken for one.
  std::string s = "#version 450 core\n" + engineLineDirective(program.source, 1);
  s += mode == PassMode::compute ? "#define FX_COMPUTE 1\n" : "#define FX_FRAGMENT 1\n";
  for (const auto& [name, value] : program.defines) s += "#define " + name + " " + value + "\n";
  for (const std::string& line : program.enumConstants) s += line + "\n";
  s += builtinDeclarations(BuiltinScope::all);
  s += kHelpers;
  for (const UniformValue& u : program.uniforms) {
    if (!u.array.empty())
      s += "uniform float " + u.name + "[" + std::to_string(u.array.size()) + "];\n";
    else
      s += std::string("uniform ") + glslType(u.type) + " " + u.name + ";\n";
  }
  std::set<std::string> declared;
  for (const SamplerBinding& b : program.samplers) {
    if (!declared.insert(b.sampler).second) continue;
    s += std::string("uniform ") + (b.is3d ? "sampler3D " : "sampler2D ") + b.sampler + ";\n";
    s += "uniform vec4 " + b.sampler + "_size;  // (width, height, 1/width, 1/height)\n";
    if (b.is3d)  // the .cube file's DOMAIN_MIN and DOMAIN_MAX
      s += "uniform vec3 " + b.sampler + "_domain_min;\nuniform vec3 " + b.sampler +
           "_domain_max;\n";
  }
  s += "vec4 effect(vec2 uv, ivec2 pixel);\n";
  const bool tiled = mode == PassMode::compute && program.tile && program.tile->active;
  if (tiled) s += tilePrelude(program);
  const int preludeLines = int(std::count(s.begin(), s.end(), '\n')) - 2;
  s += driverText(program.source);
  s += engineLineDirective(program.source, preludeLines + 1);
  if (tiled) s += tileEpilogue(program);
  if (mode == PassMode::compute) {
    s += computeMain(program);
  } else {
    s += R"(layout(location = 0) out vec4 fx_out;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  fx_out = effect((vec2(p) + 0.5) * fx_texel, p);
}
)";
  }
  return s;
}

}  // namespace fx::effect
