// Limits of engine/core/limits.h as effect and chain files meet them (docs/reliability.md): index
// expressions nested too deep, mask polygons too large, not planar or too costly, chains and
// effects too long, LUT files that are not .cube files or not regular files, and path names
// too long for the file system, each an error at its value.
#include <sys/stat.h>

#include <cmath>
#include <filesystem>

#include "engine/core/error_ids.h"
#include "engine/core/limits.h"
#include "engine/core/polygon.h"
#include "engine/effect/cube_lut.h"
#include "engine/effect/index_expr.h"
#include "tests/cli_runner.h"
#include "tests/effect/effect_test_util.h"
#include "tests/error_id_lists.h"

using namespace fx;
using namespace fx::effect;
using fx::effect::test::effectFromText;
using fx::test::errorIds;

namespace {

using Lines = std::vector<std::string>;

Result<Chain> chainFromText(const std::string& text) {
  auto doc = json::Document::parse(text, "mem.chain.json");
  if (!doc) return doc.errors();
  return parseChain(doc.value());
}

std::string polygonChain(const std::vector<std::array<float, 3>>& points) {
  std::string poly;
  for (const auto& p : points)
    poly += (poly.empty() ? "[" : ", [") + std::to_string(p[0]) + ", " + std::to_string(p[1]) +
            ", " + std::to_string(p[2]) + "]";
  return R"({"masks": {"m": {"polygons": [[)" + poly + R"(]]}}, "effects": []})";
}

}  // namespace

TEST_CASE("effect limits: index expressions nest at most 64 deep") {
  std::string why;
  bool tooDeep = false;
  // 70,000 parentheses or minus signs recursed once each and overflowed the stack.
  const std::string parens = std::string(70000, '(') + "i" + std::string(70000, ')');
  CHECK_FALSE(evalIndexExpr(parens, 0, 1, &why, &tooDeep));
  CHECK(tooDeep);
  CHECK(why.rfind("nesting deeper than 64 levels at position ", 0) == 0);
  CHECK_FALSE(evalIndexExpr(std::string(70000, '-') + "1", 0, 1, &why, &tooDeep));
  CHECK(tooDeep);
  // At the limit it still evaluates; another syntax error is not "too deep".
  CHECK(evalIndexExpr(std::string(64, '(') + "i-1" + std::string(64, ')'), 3, 5, &why) == 2);
  CHECK(evalIndexExpr(std::string(32, '-') + std::string(32, '(') + "1" + std::string(32, ')'), 0,
                      1, &why) == 1);
  CHECK_FALSE(evalIndexExpr("(i", 0, 1, &why, &tooDeep));
  CHECK_FALSE(tooDeep);
  // In an effect file, at the input's location with its own id.
  auto e = effectFromText(R"({"name": "e", "passes": [{"name": "p", "shader": "p.glsl", "repeat": 2,
    "inputs": {"a": {"from": "p[)" +
                          std::string(100, '(') + "i-1" + std::string(100, ')') + R"(]"}}}]})");
  REQUIRE_FALSE(e.ok());
  bool found = false;
  for (const Error& err : e.errors()) found |= err.id == ErrorId::effect_index_too_deep;
  CHECK(found);
}

TEST_CASE("effect limits: mask polygons: point limit, planarity and bounded work") {
  // 100,000 points kept plan busy for 30 s; above the limit it is refused before triangulating.
  std::vector<std::array<float, 3>> circle;
  for (int i = 0; i < limits::kMaskPolygonPoints + 1; ++i)
    circle.push_back({std::cos(float(i) * 0.001f), std::sin(float(i) * 0.001f), 0});
  std::vector<float> xyz;
  CHECK(triangulatePolygonChecked(circle, &xyz) == PolygonProblem::too_many_points);
  CHECK(errorIds(chainFromText(polygonChain(circle))) ==
        Lines{"mem.chain.json:1:31: mask_too_many_points"});
  // At the limit, a convex polygon of 4096 points triangulates (ear clipping from the last ear).
  circle.pop_back();
  for (size_t i = 0; i < circle.size(); ++i) {
    const float a = float(i) * 6.2831853f / float(circle.size());
    circle[i] = {std::cos(a), std::sin(a), 0};
  }
  CHECK(triangulatePolygonChecked(circle, &xyz) == PolygonProblem::none);
  CHECK(xyz.size() == (circle.size() - 2) * 9);
  // A quad with one corner lifted out of its plane (docs/masks.md: masks are planar).
  const std::vector<std::array<float, 3>> bent = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5f}, {0, 1, 0}};
  CHECK(triangulatePolygonChecked(bent, &xyz) == PolygonProblem::not_planar);
  CHECK(errorIds(chainFromText(polygonChain(bent))) ==
        Lines{"mem.chain.json:1:31: mask_not_planar"});
  // Tilted but flat is fine; a bow tie is still not simple.
  CHECK(triangulatePolygonChecked({{0, 0, 0}, {1, 0, 1}, {1, 1, 1}, {0, 1, 0}}, &xyz) ==
        PolygonProblem::none);
  CHECK(triangulatePolygonChecked({{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}}, &xyz) ==
        PolygonProblem::degenerate);
}

TEST_CASE("effect limits: a chain of too many effects, an effect of too many passes") {
  std::string entries;
  for (int i = 0; i <= limits::kChainEntries; ++i)
    entries += std::string(i ? "," : "") + R"({"effect": "x"})";
  CHECK(errorIds(chainFromText(R"({"effects": [)" + entries + "]}")) ==
        Lines{"mem.chain.json:1:13: chain_too_many_entries"});
  std::string passes;
  for (int i = 0; i <= limits::kEffectPasses; ++i)
    passes += std::string(i ? "," : "") + R"({"name": "p)" + std::to_string(i) +
              R"(", "shader": "p.glsl"})";
  auto e = effectFromText(R"({"name": "e", "passes": [)" + passes + "]}");
  CHECK(errorIds(e) == Lines{"mem/effect.json:1:25: effect_too_many_passes"});
}

TEST_CASE("effect limits: a LUT must be a regular .cube file") {
  const std::string fifo = fx::test::scratchDir().string() + "/fifo.cube";
  std::filesystem::remove(fifo);
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(errorIds(loadCube(fifo)) == Lines{fifo + ": file_not_regular"});
  CHECK(errorIds(loadCube("/dev/zero")) == Lines{"/dev/zero: file_not_regular"});
  CHECK(errorIds(loadCube(fx::test::scratchDir().string())) ==
        Lines{fx::test::scratchDir().string() + ": file_unreadable"});
  CHECK(errorIds(parseCube("LUT_3D_SIZE 257\n", "t.cube")) == Lines{"t.cube:1:13: lut_too_large"});
  // color_grade's lut parameter defaults to a .cube file: a PNG there was reported as GLSL errors
  // in color_grade.glsl; now it is an error at the chain's value.
  auto chain = loadAndExpandChain(fx::test::writeScratch("png_lut.chain.json",
                                                         R"({"effects": [{"effect": "color_grade",
                                  "params": {"lut": "grade.png"}}]})"),
                                  {std::string(FXGRAPH_SOURCE_DIR) + "/effects"});
  CHECK(errorIds(chain) ==
        Lines{fx::test::scratchDir().string() + "/png_lut.chain.json:2:53: lut_not_cube"});
}

TEST_CASE("effect limits: path names longer than 255 bytes are errors, not exceptions") {
  namespace fs = std::filesystem;
  const std::string name(300, 'a');
  const std::string dir = fx::test::scratchDir().string() + "/long_lib/e1";
  fs::create_directories(dir);
  fx::test::writeScratch("long_lib/e1/effect.json", R"({"name": "e1", "passes": [
  {"name": "p", "shader": ")" + name + R"(.glsl"}]})");
  // validate threw std::filesystem::filesystem_error out of main (abort, exit 134).
  const auto run =
      fx::test::runCli(FXGRAPH_CLI, "validate '" +
                                        fx::test::writeScratch("long.chain.json",
                                                               R"({"effect_path": ["long_lib"],
                                                             "effects": [{"effect": "e1"}]})") +
                                        "'");
  CHECK(run.code == 1);
  CHECK(run.err.find("effect.json:2:27: error: shader a name in the path is 305 bytes") !=
        std::string::npos);
  // An effect name too long for the file system is just an unknown effect.
  auto chain =
      loadAndExpandChain(fx::test::writeScratch("long_name.chain.json",
                                                R"({"effects": [{"effect": ")" + name + R"("}]})"),
                         {std::string(FXGRAPH_SOURCE_DIR) + "/effects"});
  REQUIRE_FALSE(chain.ok());
  CHECK(chain.error().id == ErrorId::effect_unknown);
}

TEST_CASE("effect limits: a NUL or a line break in a value neither cuts nor forges stderr") {
  // Before, stderr ended at the NUL: "unknown effect 'ne" and nothing after it.
  const auto run =
      fx::test::runCli(FXGRAPH_CLI, "plan '" +
                                        fx::test::writeScratch("forge.chain.json", R"({"effects": [
  {"effect": "ne\u0000gative\nforge.json:1:1: error: forged"},
  {"effect": "second\u001b[2J"}]})") + "'");
  CHECK(run.code == 1);
  CHECK(run.err.find('\0') == std::string::npos);
  CHECK(run.err.find('\x1b') == std::string::npos);
  CHECK(run.err.find("unknown effect 'ne\\0gative\\nforge.json:1:1: error: forged'") !=
        std::string::npos);
  CHECK(run.err.find("unknown effect 'second\\x1b[2J'") != std::string::npos);
  for (size_t at = run.err.find('\n'); at != std::string::npos; at = run.err.find('\n', at + 1))
    CHECK(run.err.compare(at + 1, 10, "forge.json") != 0);
}

TEST_CASE("effect limits: validate reports a chain's missing input at its line") {
  const std::string path = fx::test::writeScratch("missing_input.chain.json", R"({
  "input": "no_such_image.hdr",
  "effects": []})");
  const auto run = fx::test::runCli(FXGRAPH_CLI, "validate --no-gl '" + path + "'");
  CHECK(run.code == 1);
  CHECK(run.err.find(path + ":2:12: error: input image '") != std::string::npos);
}
