// GLSL loading: #include relative to the including file, #line mapping back to every file,
// cycles and missing files reported at the #include, #version rejected; and compile logs of
// Mesa and NVIDIA mapped back to the user's files.
#include <doctest/doctest.h>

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
      line = std::stoi(l.substr(6, space - 6)) % kLineStride;  // the file is in the line too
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

ShaderSource twoFiles() {
  ShaderSource s;
  s.files = {kPreludeName, "fx/blur.glsl", "fx/common.glsl"};
  return s;
}

const SourceLoc kFallback{"fx/effect.json", 7, 17};

}  // namespace

TEST_CASE("mapCompileLog: Mesa's 'S:L(C): error: msg'") {
  const std::string log =
      "0:3(10): error: `fx_foo' undeclared\n"
      "1:12(5): error: `colour' undeclared\n"
      "2:4(1): warning: unused variable\n"
      "2:7(22): error: no matching function for call to `lum(vec4)'\n";
  CHECK(errorStrings(Result<Ok>(mapCompileLog(log, twoFiles(), kFallback))) ==
        std::vector<std::string>{
            "<fxgraph prelude>:3:10: error: `fx_foo' undeclared",
            "fx/blur.glsl:12:5: error: `colour' undeclared",
            "fx/common.glsl:7:22: error: no matching function for call to `lum(vec4)'"});
}

TEST_CASE("mapCompileLog: NVIDIA's 'S(L) : error C1008: msg', also with CRLF line ends") {
  const std::string log =
      "1(12) : error C1008: undefined variable \"colour\"\n"
      "2(3) : warning C7050: \"x\" might be used before being initialized\n"
      "2(30) : error C1503: undefined variable \"y\"\r\n";
  CHECK(errorStrings(Result<Ok>(mapCompileLog(log, twoFiles(), kFallback))) ==
        std::vector<std::string>{"fx/blur.glsl:12: error: undefined variable \"colour\"",
                                 "fx/common.glsl:30: error: undefined variable \"y\""});
}

TEST_CASE("mapCompileLog: unknown file numbers and unparsed lines fall back") {
  const std::string log =
      "7:2(1): error: from a source string the program does not know\n"
      "\n"
      "internal error: out of registers\n"
      "some note without the word\n";
  CHECK(errorStrings(Result<Ok>(mapCompileLog(log, twoFiles(), kFallback))) ==
        std::vector<std::string>{
            "fx/effect.json:7:17: error: from a source string the program does not know",
            "fx/effect.json:7:17: error: internal error: out of registers"});
}

TEST_CASE("mapCompileLog: a failed compile's log that has no error line is kept whole") {
  const std::string log = "Link failed.\n";
  CHECK(errorStrings(Result<Ok>(mapCompileLog(log, twoFiles(), kFallback))) ==
        std::vector<std::string>{"fx/effect.json:7:17: error: Link failed.\n"});
  CHECK(mapCompileLog("", twoFiles(), kFallback).empty());
}

TEST_CASE("mapCompileLog: the file encoded in the line wins over a source string of 0") {
  // Mesa reports some errors (undeclared identifiers) in source string 0; the line still says
  // which file it is, since lineDirective() emits line L of file S as S * kLineStride + L.
  const std::string log = "0:" + std::to_string(2 * kLineStride + 12) +
                          "(5): error: `q' undeclared\n" + "1(" + std::to_string(kLineStride + 3) +
                          ") : error C0000: syntax error\n";
  CHECK(errorStrings(Result<Ok>(mapCompileLog(log, twoFiles(), kFallback))) ==
        std::vector<std::string>{"fx/common.glsl:12:5: error: `q' undeclared",
                                 "fx/blur.glsl:3: error: syntax error"});
}
