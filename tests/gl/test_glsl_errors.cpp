// GLSL errors as an author sees them from `fxgraph validate`, compiled for real on the headless
// context (issue 15): columns that count the user's own tabs and spaces, in includes too, and
// none where a macro makes them uncertain; the pass, mode and defines; a shader that fails only
// as compute; folded follow-on errors; a missing effect(); and a hint for an undeclared image.
#include <doctest/doctest.h>

#ifdef FXGRAPH_CLI

#include <sstream>
#include <vector>

#include "tests/cli_runner.h"

namespace {

using fx::test::runCli;
using fx::test::scratchDir;
using fx::test::writeScratch;

// An effect "NAME" in scratch/glsl_errors whose one pass "main" runs `glsl` (with `defines`),
// next to lib/inc.glsl holding `include`.
std::string effect(const std::string& name, const std::string& glsl,
                   const std::string& include = "", const std::string& defines = "") {
  const std::string dir = "glsl_errors/" + name + "/";
  writeScratch(dir + "lib/inc.glsl", include);
  writeScratch(dir + "main.glsl", glsl);
  return writeScratch(dir + "effect.json",
                      R"({"name": ")" + name + R"(", "params": {"amount": {"type": "float",
 "default": 1.0}}, "passes": [{"name": "main", "shader": "main.glsl", "inputs": {"src": "input"})" +
                          (defines.empty() ? "" : R"(, "defines": )" + defines) + "}]}");
}

std::string file(const std::string& name, const std::string& rel) {
  return (scratchDir() / "glsl_errors" / name / rel).generic_string();
}

std::vector<std::string> errorLines(const std::string& effectJson) {
  const fx::test::CliRun r = runCli(FXGRAPH_CLI, "validate '" + effectJson + "'");
  CHECK(r.code == 1);
  std::vector<std::string> lines;
  std::istringstream in(r.err);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

}  // namespace

TEST_CASE("glsl errors: columns count the user's tabs, spaces and comments, in includes too") {
  // Mesa's preprocessor turns every run of blanks and comments into one space and counts
  // columns after that; 0, 1, 2 and 4 spaces of indent came out as columns 1, 2, 2, 2.
  const std::string glsl =
      "vec4 effect(vec2 uv, ivec2 pixel) {\n"
      "float a0 = nope0;\n"
      " float a1 = nope1;\n"
      "  float a2 = nope2;\n"
      "    float a4 = nope4;\n"
      "\tfloat t1 = nopet;\n"
      "\t \tfloat t2 = nopett;\n"
      "float  b   =   nopeb;\n"
      "float c = 1.0 /* note */ + nopec;\n"
      "float d = 1.0; /* a comment\n"
      "   over two lines */ float e = nopee;\n"
      "#include \"lib/inc.glsl\"\n"
      "  return vec4(0.0);\n"
      "}\n";
  const std::string name = "columns";
  const std::string at = " [pass 'columns/main', compute and fragment modes]";
  const std::string m = file(name, "main.glsl"), inc = file(name, "lib/inc.glsl");
  CHECK(
      errorLines(effect(name, glsl, "\t  float k = nopek;\n")) ==
      std::vector<std::string>{
          m + ":2:12: error: `nope0' undeclared" + at, m + ":3:13: error: `nope1' undeclared" + at,
          m + ":4:14: error: `nope2' undeclared" + at, m + ":5:16: error: `nope4' undeclared" + at,
          m + ":6:13: error: `nopet' undeclared" + at, m + ":7:15: error: `nopett' undeclared" + at,
          m + ":8:16: error: `nopeb' undeclared" + at, m + ":9:28: error: `nopec' undeclared" + at,
          // The comment moves what follows it onto its first line for the compiler.
          m + ":11:32: error: `nopee' undeclared" + at,
          inc + ":1:14: error: `nopek' undeclared (and 1 more error in this shader)" + at});
}

TEST_CASE("glsl errors: no column past a macro, whose expansion Mesa respaces") {
  const std::string name = "macros";
  const std::string m = file(name, "main.glsl");
  const std::string glsl =
      "#define K 1.0\n"
      "vec4 effect(vec2 uv, ivec2 pixel) {\n"
      "  float e = K + nopee;\n"
      "  float f = nopef + RADIUS;\n"
      "  float g = RADIUS + nopeg;\n"
      "  return vec4(0.0);\n"
      "}\n";
  const std::string at = " [pass 'macros/main', compute and fragment modes, defines RADIUS=4]";
  CHECK(errorLines(effect(name, glsl, "", R"({"RADIUS": "4"})")) ==
        std::vector<std::string>{
            m + ":3: error: `nopee' undeclared" + at, m + ":4:13: error: `nopef' undeclared" + at,
            m + ":5: error: `nopeg' undeclared (and 3 more errors in this shader)" + at});
}

TEST_CASE("glsl errors: a shader that fails only as compute says so, and why") {
  const std::string name = "fragcoord";
  const std::vector<std::string> lines = errorLines(
      effect(name, "vec4 effect(vec2 uv, ivec2 pixel) {\n  return gl_FragCoord * amount;\n}\n"));
  CHECK(lines == std::vector<std::string>{
                     file(name, "main.glsl") +
                     ":2:10: error: only in compute mode (the shader compiles as a fragment "
                     "shader): `gl_FragCoord' undeclared (and 2 more errors in this shader); "
                     "gl_FragCoord exists only in fragment shaders: use effect()'s `pixel` and "
                     "`uv` arguments, or give the pass \"mode\": \"fragment\" in effect.json "
                     "[pass 'fragcoord/main', compute mode]"});
}

TEST_CASE("glsl errors: a missing effect() names the file and the signature, 'error:' once") {
  const std::string name = "noeffect";
  CHECK(errorLines(effect(name, "vec4 effectx(vec2 uv, ivec2 pixel) {\n  return vec4(0);\n}\n")) ==
        std::vector<std::string>{file(name, "main.glsl") +
                                 ": error: the shader does not define the entry point 'vec4 "
                                 "effect(vec2 uv, ivec2 pixel)' that a pass calls [pass "
                                 "'noeffect/main', compute and fragment modes]"});
}

TEST_CASE("glsl errors: an undeclared image suggests declaring it as an input") {
  const std::string name = "noinput";
  CHECK(errorLines(effect(name,
                          "vec4 effect(vec2 uv, ivec2 pixel) {\n"
                          "  return fx_fetch(source, pixel);\n}\n")) ==
        std::vector<std::string>{
            file(name, "main.glsl") +
            ":2:19: error: `source' undeclared; to read an image as 'source', declare it in the "
            "pass's \"inputs\" in effect.json, for example \"inputs\": {\"source\": \"input\"} "
            "(and 3 more errors in this shader) [pass 'noinput/main', compute and fragment "
            "modes]"});
}

#endif
