// The generated GLSL: one effect source wrapped as a compute or a fragment shader, with the
// built-ins, parameters, computed uniforms and samplers declared; mode selection. When
// glslangValidator is installed, every fixture pass is also compiled in both modes.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "engine/effect/glsl_source.h"
#include "engine/effect/glsl_wrap.h"
#include "tests/effect/effect_test_util.h"
#include "tests/expanded_lookup.h"

using namespace fx;
using namespace fx::effect;
using namespace fx::effect::test;
using fx::test::program;

namespace {

bool hasText(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// Position of `part` in `s`, for order checks; npos fails the check that uses it.
size_t pos(const std::string& s, const std::string& part) {
  const size_t p = s.find(part);
  CHECK_MESSAGE(p != std::string::npos, part);
  return p;
}

}  // namespace

TEST_CASE("glsl_wrap: the prelude declares built-ins, parameters, computed uniforms, samplers") {
  const ExpandedChain c = expandFixture("chains/glow.chain.json");
  const PassProgram& p = program(c, "glow/combine");
  const std::string s = wrapShader(p, PassMode::compute);
  CHECK(s.rfind("#version 450 core\n" + engineLineDirective(p.source, 1) + "#define FX_COMPUTE 1\n",
                0) == 0);
  for (const char* decl :
       {"uniform vec2 fx_resolution;",
        "uniform vec2 fx_texel;",
        "uniform float fx_time;",
        "uniform float fx_delta_time;",
        "uniform int fx_frame;",
        "uniform int fx_iteration;",
        "uniform int fx_iterations;",
        "uniform bool fx_history_valid;",
        "uniform float fx_near;",
        "uniform float fx_far;",
        "uniform mat4 fx_view_proj;",
        "uniform mat4 fx_prev_view_proj;",
        "uniform mat4 fx_inv_view_proj;",
        "vec4 fx_sample(sampler2D s, vec2 uv) { return textureLod(s, uv, 0.0); }",
        "vec4 fx_sample_lod(sampler2D s, vec2 uv, float lod)",
        "vec4 fx_sample(sampler3D s, vec3 uvw)",
        "vec4 fx_fetch(sampler2D s, ivec2 p)",
        "clamp(p, ivec2(0), textureSize(s, 0) - 1)",
        "uniform float threshold;\n",
        "uniform float sigma;\n",
        "uniform float intensity;\n",
        "uniform vec3 tint;\n",
        "uniform float kernel_weights[64];\n",
        "uniform int kernel_radius;\n",
        "uniform sampler2D src;\n",
        "uniform vec4 src_size;",
        "uniform sampler2D bright;\n",
        "uniform vec4 bright_size;",
        "vec4 effect(vec2 uv, ivec2 pixel);\n"}) {
    CAPTURE(decl);
    CHECK(hasText(s, decl));
  }
  // Declarations, then the user's source (with its #line mapping), then the wrapper's main.
  CHECK(pos(s, "uniform vec4 bright_size;") < pos(s, "vec4 effect(vec2 uv, ivec2 pixel);\n"));
  // The source is numbered as driverText() does; the wrapper's lines come after it, numbered
  // past the source's last line (glsl_source.h).
  const std::string source = driverText(p.source);
  CHECK(pos(s, "vec4 effect(vec2 uv, ivec2 pixel);\n") < pos(s, source));
  const size_t after = pos(s, source) + source.size();
  CHECK(s.compare(after, 6, "#line ") == 0);
  CHECK(after < pos(s, "void main()"));
  CHECK(hasText(s, "#version") == (s.find("#version") == 0));  // exactly at the start
  CHECK(s.find("#version", 1) == std::string::npos);
}

TEST_CASE("glsl_wrap: compute writes the output image and fragment writes fx_out") {
  const ExpandedChain c = expandFixture("chains/glow.chain.json");
  const PassProgram& p = program(c, "glow/bright");
  const std::string comp = wrapShader(p, PassMode::compute);
  CHECK(p.shape == kDefaultComputeShape);
  CHECK(hasText(comp, "layout(local_size_x = " + std::to_string(p.shape.groupX) +
                          ", local_size_y = " + std::to_string(p.shape.groupY) + ") in;\n"));
  CHECK(hasText(comp, "layout(rgba16f, binding = 0) uniform writeonly image2D fx_out_image;\n"));
  CHECK(hasText(comp, "uniform ivec2 fx_origin;"));
  CHECK(hasText(comp, "uniform ivec2 fx_extent;"));
  CHECK(hasText(comp, "imageStore(fx_out_image, p, effect((vec2(p) + 0.5) * fx_texel, p));"));
  CHECK_FALSE(hasText(comp, "fx_out;"));
  // Several pixels a thread: a loop one workgroup width apart, each pixel clipped.
  PassProgram wide = p;
  wide.shape = {32, 8, 2};
  const std::string two = wrapShader(wide, PassMode::compute);
  CHECK(hasText(two, "layout(local_size_x = 32, local_size_y = 8) in;\n"));
  CHECK(hasText(two, "const int kGroupX = 32, kPixelsX = 2;"));
  CHECK(hasText(two, "ivec2 local = ivec2(first.x + i * kGroupX, first.y);"));

  const std::string frag = wrapShader(p, PassMode::fragment);
  CHECK(frag.rfind(
            "#version 450 core\n" + engineLineDirective(p.source, 1) + "#define FX_FRAGMENT 1\n",
            0) == 0);
  CHECK(hasText(frag, "layout(location = 0) out vec4 fx_out;\n"));
  CHECK(hasText(frag, "ivec2 p = ivec2(gl_FragCoord.xy);"));
  CHECK(hasText(frag, "fx_out = effect((vec2(p) + 0.5) * fx_texel, p);"));
  CHECK_FALSE(hasText(frag, "imageStore"));
  CHECK_FALSE(hasText(frag, "local_size_x"));

  // The last pass writes `output` in the chain's format: rgba8 in the image qualifier.
  const std::string last = wrapShader(program(c, "glow#2/combine"), PassMode::compute);
  CHECK(hasText(last, "layout(rgba8, binding = 0) uniform writeonly image2D fx_out_image;"));
}

TEST_CASE("glsl_wrap: every parameter type, enum constants, defines, 3D LUTs") {
  const ExpandedChain c = expandFixture("chains/everything.chain.json");
  const std::string s = wrapShader(program(c, "knobs/show"), PassMode::compute);
  for (const char* decl :
       {"uniform float f;\n", "uniform int n;\n", "uniform bool on;\n", "uniform int look;\n",
        "uniform vec2 offset;\n", "uniform vec3 axis;\n", "uniform vec4 plane;\n",
        "uniform vec3 tint;\n", "uniform vec4 fill;\n", "#define LOOK_NEUTRAL 0\n",
        "#define LOOK_WARM 1\n", "#define LOOK_COLD_BLUE 2\n", "uniform sampler2D img;\n"}) {
    CAPTURE(decl);
    CHECK(hasText(s, decl));
  }
  CHECK_FALSE(hasText(s, " image;"));  // a file parameter is no uniform
  CHECK(pos(s, "#define LOOK_COLD_BLUE 2\n") < pos(s, "uniform vec2 fx_resolution;"));

  const std::string acc = wrapShader(program(c, "feedback/accumulate"), PassMode::compute);
  CHECK(hasText(acc, "#define FX_COMPUTE 1\n#define TAPS 4\n#define WEIGHT 0.5\n"));
  CHECK(hasText(acc, "uniform sampler3D lut;\n"));
  CHECK(hasText(acc, "uniform vec3 lut_domain_min;\n"));
  CHECK(hasText(acc, "uniform vec3 lut_domain_max;\n"));
  CHECK(hasText(acc, "uniform sampler2D prev;\n"));  // history reads are ordinary samplers
  CHECK(hasText(acc, "layout(rgba32f, binding = 0)"));
  CHECK_FALSE(hasText(acc, "noise_domain_min"));

  const std::string stats = wrapShader(program(c, "feedback/stats"), PassMode::compute);
  CHECK(hasText(stats, "layout(r32f, binding = 0)"));
}

TEST_CASE("glsl_wrap: compute unless the effect, the caller or the format says fragment") {
  const ExpandedChain c = expandFixture("chains/everything.chain.json");
  std::string why = "stale";
  CHECK(chooseMode(program(c, "feedback/accumulate"), PassMode::auto_, &why) == PassMode::compute);
  CHECK(why.empty());
  CHECK(chooseMode(program(c, "feedback/resolve"), PassMode::auto_, &why) == PassMode::fragment);
  CHECK(why == "the effect asks for it");
  CHECK(chooseMode(program(c, "feedback/accumulate"), PassMode::fragment, &why) ==
        PassMode::fragment);
  CHECK(why == "forced by --mode");
  CHECK(chooseMode(program(c, "feedback/resolve"), PassMode::compute, &why) == PassMode::compute);
  CHECK(chooseMode(program(c, "feedback/stats"), PassMode::auto_, nullptr) == PassMode::compute);

  PassProgram srgb = program(c, "feedback/accumulate");
  srgb.format = graph::Format::srgb8_alpha8;
  CHECK(chooseMode(srgb, PassMode::compute, &why) == PassMode::fragment);
  CHECK(why == "srgb8_alpha8 cannot be written by imageStore");
}

TEST_CASE("glsl_wrap: image format qualifiers of every pass format") {
  CHECK(std::string(imageFormatQualifier(graph::Format::rgba8)) == "rgba8");
  CHECK(std::string(imageFormatQualifier(graph::Format::rgba16f)) == "rgba16f");
  CHECK(std::string(imageFormatQualifier(graph::Format::rgba32f)) == "rgba32f");
  CHECK(std::string(imageFormatQualifier(graph::Format::r16f)) == "r16f");
  CHECK(std::string(imageFormatQualifier(graph::Format::rg16f)) == "rg16f");
  CHECK(std::string(imageFormatQualifier(graph::Format::r32f)) == "r32f");
  CHECK(std::string(imageFormatQualifier(graph::Format::srgb8_alpha8)).empty());
}

TEST_CASE("glsl_wrap: every fixture pass compiles in both modes (glslangValidator)") {
  const char* validator = "/usr/bin/glslangValidator";
  if (!std::filesystem::exists(validator)) {
    MESSAGE("glslangValidator not installed (glslang-tools); GL tests compile the shaders");
    return;
  }
  const std::string dir = (std::filesystem::temp_directory_path() / "fxgraph_wrap_test").string();
  std::filesystem::create_directories(dir);
  for (const char* chain :
       {"chains/glow.chain.json", "chains/everything.chain.json", "chains/thumbnail.chain.json"}) {
    const ExpandedChain c = expandFixture(chain);
    for (const PassProgram& p : c.programs)
      for (PassMode mode : {PassMode::compute, PassMode::fragment}) {
        if (mode == PassMode::compute && chooseMode(p, PassMode::compute, nullptr) != mode)
          continue;
        const bool comp = mode == PassMode::compute;
        std::string name = p.pass;
        for (char& ch : name)
          if (ch == '/' || ch == '[' || ch == ']' || ch == '#') ch = '_';
        const std::string file = dir + "/" + name + (comp ? ".comp" : ".frag");
        std::ofstream(file) << wrapShader(p, mode);
        const std::string cmd = std::string(validator) + " " + file + " > " + file + ".log 2>&1";
        CAPTURE(file);
        CHECK_MESSAGE(std::system(cmd.c_str()) == 0, "see " << file << ".log");
      }
  }
}
