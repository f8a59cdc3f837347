// GLSL loading: #include relative to the including file, #line mapping back to every file,
// cycles and missing files reported at the #include, #version rejected; and compile logs of
// Mesa and NVIDIA mapped back to the user's files.
#include <doctest/doctest.h>

#include "engine/core/error_ids.h"
#include "engine/effect/glsl_source.h"
#include "tests/effect/effect_test_util.h"

using namespace fx;
using namespace fx::effect;
using fx::effect::test::errorStrings;
using fx::effect::test::testDir;

namespace {

std::string glsl(const std::string& rel) { return testDir() + "/glsl/" + rel; }

ShaderSource load(const std::string& rel) {
  auto src = loadGlsl(glsl(rel));
  REQUIRE_MESSAGE(src.ok(), errorText(src));
  return src.value();
}

// The line of `file` that line `n` (1-based) of the expanded text comes from, following the
// #line directives the loader wrote, as a GLSL 4.50 compiler does.
std::pair<std::string, int> origin(const ShaderSource& src, int n) {
  int line = 0, file = 0, at = 0;
  size_t start = 0;
  while (start < src.text.size()) {
    size_t end = src.text.find('\n', start);
    const std::string l = src.text.substr(start, end - start);
    start = end + 1;
    ++at;
    if (l.rfind("#line ", 0) == 0) {
      const size_t space = l.find(' ', 6);
      line = std::stoi(l.substr(6, space - 6));
      file = std::stoi(l.substr(space + 1));
      continue;
    }
    if (at == n) return {src.files[size_t(file)], line};
    ++line;
  }
  return {"", 0};
}

// The expanded line that contains `needle`, 1-based.
int lineOf(const ShaderSource& src, const std::string& needle) {
  const size_t at = src.text.find(needle);
  REQUIRE_MESSAGE(at != std::string::npos, needle);
  return 1 + int(std::count(src.text.begin(), src.text.begin() + long(at), '\n'));
}

}  // namespace

TEST_CASE("glsl_source: nested includes resolve relative to the including file") {
  const ShaderSource src = load("main.glsl");
  CHECK(src.files == std::vector<std::string>{kPreludeName, glsl("main.glsl"), glsl("lib/a.glsl"),
                                              glsl("lib/b.glsl"), glsl("lib/body.glsl")});
  CHECK(src.text == lineDirective(1, 1) + "// line 1 of main\n" + lineDirective(1, 2) +
                        "// line 1 of a, included from main line 2\n" + lineDirective(1, 3) +
                        "// b is found next to a (the including file), not next to main\n"
                        "float b() { return 1.0; }\n" +
                        lineDirective(3, 2) + "float a() { return b() * 2.0; }\n" +
                        lineDirective(3, 1) + "vec4 effect(vec2 uv, ivec2 pixel) {\n" +
                        lineDirective(1, 4) + "return vec4(a());\n" + lineDirective(5, 1) + "}\n");
}

TEST_CASE("glsl_source: every expanded line maps back to its file and line") {
  const ShaderSource src = load("main.glsl");
  using Origin = std::pair<std::string, int>;
  CHECK(origin(src, lineOf(src, "// line 1 of main")) == Origin{glsl("main.glsl"), 1});
  CHECK(origin(src, lineOf(src, "float b()")) == Origin{glsl("lib/b.glsl"), 2});
  CHECK(origin(src, lineOf(src, "float a()")) == Origin{glsl("lib/a.glsl"), 3});
  CHECK(origin(src, lineOf(src, "vec4 effect")) == Origin{glsl("main.glsl"), 3});
  CHECK(origin(src, lineOf(src, "return vec4")) == Origin{glsl("lib/body.glsl"), 1});
  CHECK(origin(src, lineOf(src, "\n}\n") + 1) == Origin{glsl("main.glsl"), 5});
}

TEST_CASE("glsl_source: a file included twice is pasted twice under one file number") {
  const ShaderSource src = load("diamond.glsl");
  CHECK(src.files ==
        std::vector<std::string>{kPreludeName, glsl("diamond.glsl"), glsl("lib/b.glsl")});
  CHECK(src.text == lineDirective(1, 1) + lineDirective(1, 2) +
                        "// b is found next to a (the including file), not next to main\n"
                        "float b() { return 1.0; }\n" +
                        lineDirective(2, 1) + lineDirective(1, 2) +
                        "// b is found next to a (the including file), not next to main\n"
                        "float b() { return 1.0; }\n" +
                        lineDirective(3, 1));
}

TEST_CASE("glsl_source: CRLF line endings and a missing final newline") {
  CHECK(load("crlf.glsl").text ==
        lineDirective(1, 1) + "// CRLF line endings\n" + lineDirective(1, 2) +
            "// b is found next to a (the including file), not next to main\n"
            "float b() { return 1.0; }\n" +
            lineDirective(3, 1) + "float crlf() { return b(); }\n");
  CHECK(load("nonewline.glsl").text == lineDirective(1, 1) + "float noNewline() { return 0.0; }\n");
}

TEST_CASE("glsl_source: errors at the #include or #version that causes them") {
  CHECK(errorStrings(loadGlsl(glsl("missing.glsl"))) ==
        std::vector<std::string>{glsl("missing.glsl") + ":3:3: error: cannot open included file '" +
                                 glsl("lib/nope.glsl") + "'"});
  CHECK(errorStrings(loadGlsl(glsl("cycle/x.glsl"))) ==
        std::vector<std::string>{glsl("cycle/y.glsl") +
                                 ":2:3: error: #include cycle: x.glsl -> y.glsl -> x.glsl"});
  CHECK(errorStrings(loadGlsl(glsl("cycle/self.glsl"))) ==
        std::vector<std::string>{glsl("cycle/self.glsl") +
                                 ":1:1: error: #include cycle: self.glsl -> self.glsl"});
  CHECK(errorStrings(loadGlsl(glsl("version.glsl"))) ==
        std::vector<std::string>{
            glsl("version.glsl") +
            ":2:2: error: remove the #version line: the engine injects '#version 450 core'"});
  CHECK(errorStrings(loadGlsl(glsl("angle.glsl"))) ==
        std::vector<std::string>{glsl("angle.glsl") +
                                 ":1:1: error: expected #include \"file.glsl\""});
  // A cycle entered from a file outside it still names only the loop.
  CHECK(errorStrings(loadGlsl(glsl("cycle/y.glsl"))) ==
        std::vector<std::string>{glsl("cycle/x.glsl") +
                                 ":2:1: error: #include cycle: y.glsl -> x.glsl -> y.glsl"});
}

TEST_CASE("glsl_source: a missing top-level file is an error at the file") {
  auto src = loadGlsl(glsl("nope.glsl"));
  REQUIRE_FALSE(src.ok());
  CHECK(src.error().loc.file == glsl("nope.glsl"));
  CHECK(src.error().loc.line == 0);
}

TEST_CASE("glsl_source: paths are normalised, so 'lib/../main.glsl' is main.glsl") {
  const ShaderSource src = load("lib/../main.glsl");
  CHECK(src.files[1] == glsl("main.glsl"));
}

namespace {

// Line L of fx/blur.glsl is line L + 1 of the text (after its #line), line L of fx/common.glsl
// line L + 16; driverText() numbers the driver's lines so, and the engine's lines start at 26.
ShaderSource twoFiles() {
  ShaderSource s;
  s.files = {kPreludeName, "fx/blur.glsl", "fx/common.glsl"};
  s.text = lineDirective(1, 1);
  for (int i = 1; i <= 14; ++i) s.text += "x = colour;\n";
  s.text += lineDirective(1, 2);
  for (int i = 1; i <= 8; ++i) s.text += i == 3 ? "c = fx_fetch(source, pixel);\n" : "y = 1.0;\n";
  return s;
}

const SourceLoc kFallback{"fx/effect.json", 7, 17};

std::vector<std::string> mapped(const std::string& log) {
  return errorStrings(Result<Ok>(mapCompileLog(log, twoFiles(), kFallback)));
}

}  // namespace

TEST_CASE("mapCompileLog: Mesa's 'S:L(C): error: msg' at the user's file, line and column") {
  const std::string log =
      "0:28(10): error: `fx_foo' undeclared\n"
      "1:13(5): error: `colour' undeclared\n"
      "2:20(4): warning: unused variable\n"
      "2:23(1): error: no matching function for call to `lum(vec4)'\n";
  CHECK(mapped(log) ==
        std::vector<std::string>{
            "<fxgraph prelude>:3: error: `fx_foo' undeclared",
            "fx/blur.glsl:12:5: error: `colour' undeclared",
            "fx/common.glsl:7:1: error: no matching function for call to `lum(vec4)'"});
}

TEST_CASE("mapCompileLog: NVIDIA's 'S(L) : error C1008: msg', also with CRLF line ends") {
  const std::string log =
      "1(13) : error C1008: undefined variable \"colour\"\n"
      "2(20) : warning C7050: \"x\" might be used before being initialized\n"
      "2(23) : error C1503: undefined variable \"y\"\r\n";
  CHECK(mapped(log) ==
        std::vector<std::string>{"fx/blur.glsl:12: error: undefined variable \"colour\"",
                                 "fx/common.glsl:7: error: undefined variable \"y\""});
}

TEST_CASE("mapCompileLog: the 'ERROR: S:L: msg' form, and preprocessor errors' own columns") {
  CHECK(mapped("ERROR: 0:13: 'colour' : undeclared identifier\n") ==
        std::vector<std::string>{"fx/blur.glsl:12: error: 'colour' : undeclared identifier"});
  // The preprocessor counts the user's text: its column is kept as it is, if on the line.
  CHECK(mapped("0:3(12): preprocessor error: syntax error, unexpected NEWLINE\n"
               "0:5(40): preprocessor error: beyond the line\n") ==
        std::vector<std::string>{
            "fx/blur.glsl:2:12: error: preprocessor: syntax error, unexpected NEWLINE",
            "fx/blur.glsl:4: error: preprocessor: beyond the line"});
}

TEST_CASE("mapCompileLog: unknown lines and unparsed lines fall back") {
  const std::string log =
      "7:1(1): error: on the #line of the text, which holds no user line\n"
      "\n"
      "error: out of registers\n"
      "some note without the word\n";
  CHECK(mapped(log) == std::vector<std::string>{
                           "fx/effect.json:7:17: error: on the #line of the text, which holds no "
                           "user line",
                           "fx/effect.json:7:17: error: out of registers"});
}

TEST_CASE("mapCompileLog: a failed compile's log that has no error line is kept whole") {
  CHECK(mapped("Link failed.\n") ==
        std::vector<std::string>{"fx/effect.json:7:17: error: Link failed.\n"});
  CHECK(mapCompileLog("", twoFiles(), kFallback).empty());
}

TEST_CASE("mapCompileLog: a missing effect() names the shader and the signature, error once") {
  // Mesa's link log says "error: unresolved reference to function `effect'".
  CHECK(mapped("error: unresolved reference to function `effect'\n") ==
        std::vector<std::string>{"fx/blur.glsl: error: the shader does not define the entry point "
                                 "'vec4 effect(vec2 uv, ivec2 pixel)' that a pass calls"});
  const Errors e =
      mapCompileLog("error: unresolved reference to function `effect'\n", twoFiles(), kFallback);
  REQUIRE(e.size() == 1);
  CHECK(e[0].id == ErrorId::glsl_no_effect);
}

TEST_CASE("mapCompileLog: errors on a line already reported and past the tenth are folded") {
  std::string log =
      "1:13(5): error: `colour' undeclared\n"
      "1:13(1): error: operands to arithmetic operators must be numeric\n"
      "1:13(1): error: could not implicitly convert return value\n";
  CHECK(mapped(log) == std::vector<std::string>{"fx/blur.glsl:12:5: error: `colour' undeclared "
                                                "(and 2 more errors in this shader)"});
  log.clear();
  for (int i = 2; i <= 15; ++i)
    log += "1:" + std::to_string(i) + "(5): error: `colour' undeclared\n";
  const std::vector<std::string> out = mapped(log);
  REQUIRE(out.size() == 10);
  CHECK(out[0] == "fx/blur.glsl:1:5: error: `colour' undeclared");
  CHECK(out[9] ==
        "fx/blur.glsl:10:5: error: `colour' undeclared (and 4 more errors in this shader)");
}

TEST_CASE("mapCompileLog: an undeclared name read as an image suggests declaring the input") {
  CHECK(mapped("1:19(14): error: `source' undeclared\n") ==
        std::vector<std::string>{
            "fx/common.glsl:3:14: error: `source' undeclared; to read an image as 'source', "
            "declare it in the pass's \"inputs\" in effect.json, for example \"inputs\": "
            "{\"source\": \"input\"}"});
  CHECK(mapped("1:19(1): error: `source_size' undeclared\n").front().find("inputs") !=
        std::string::npos);
  // An undeclared name that is not read as an image gets no such hint.
  CHECK(mapped("1:13(5): error: `colour' undeclared\n") ==
        std::vector<std::string>{"fx/blur.glsl:12:5: error: `colour' undeclared"});
}

TEST_CASE("mapCompileLog: a 40,000-character identifier and absurd numbers are read in one pass") {
  // std::regex recursed once per character of such a line and overflowed the stack.
  const std::string name(40000, 'a');
  const std::vector<std::string> out =
      mapped("1:13(5): error: `" + name + "' undeclared\n0:99999999999999999999(7): error: x\n");
  REQUIRE(out.size() == 2);
  CHECK(out[0] == "fx/blur.glsl:12:5: error: `" + name + "' undeclared");
  CHECK(out[1].rfind("<fxgraph prelude>:", 0) == 0);
}
