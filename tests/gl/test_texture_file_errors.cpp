// Errors about a texture file a chain names (a LUT or an image parameter that can't be opened,
// is not a regular file, or is too large) are reported at the chain entry's value that names it,
// with the file's path leading the message; errors inside the file keep the file's own line.
#include <doctest/doctest.h>

#include <filesystem>

#include "engine/gl/chain_renderer.h"
#include "tests/cli_runner.h"
#include "tests/error_id_lists.h"
#include "tests/gl/gl_test_context.h"

namespace {

fx::Errors loadErrors(const std::string& chainPath) {
  fx::test::glContext();
  fx::gl::RenderSettings s;
  s.inputImage.width = s.inputImage.height = 4;
  s.inputImage.rgba.assign(64, 0.25f);
  s.searchPath = {std::string(FXGRAPH_SOURCE_DIR) + "/effects"};
  fx::gl::ChainRenderer renderer;
  const fx::Status st = renderer.load(chainPath, s);
  return st ? fx::Errors{} : st.errors();
}

}  // namespace

TEST_CASE("texture files: a LUT that can't be opened is an error at the chain's value") {
  const std::string dir = fx::test::scratchDir().string();
  const std::string chain = fx::test::writeScratch("lut_missing.json", R"({"effects": [
  {"effect": "color_grade",
   "params": {"lut": "missing.cube", "lut_strength": 1}}]})");
  const fx::Errors e = loadErrors(chain);
  CHECK(fx::test::errorIds(e) == std::vector<std::string>{chain + ":3:22: file_unreadable"});
  REQUIRE(e.size() == 1);
  CHECK(e[0].message ==
        "'" + dir + "/missing.cube': cannot open LUT file: No such file or directory");

  // A folder where a LUT should be: the same place, its own id.
  std::filesystem::create_directories(dir + "/folder.cube");
  const std::string folder = fx::test::writeScratch(
      "lut_folder.json",
      R"({"effects": [{"effect": "color_grade", "params": {"lut": "folder.cube"}}]})");
  CHECK(fx::test::errorIds(loadErrors(folder)) ==
        std::vector<std::string>{folder + ":1:58: file_unreadable"});
}

TEST_CASE("texture files: an error at a line of the LUT itself keeps that line") {
  fx::test::writeScratch("bad_table.cube", "LUT_3D_SIZE 2\n0 0 0\n");
  const std::string chain = fx::test::writeScratch(
      "lut_bad.json",
      R"({"effects": [{"effect": "color_grade", "params": {"lut": "bad_table.cube"}}]})");
  const std::vector<std::string> ids = fx::test::errorIds(loadErrors(chain));
  REQUIRE(ids.size() == 1);
  CHECK(ids[0].rfind(fx::test::scratchDir().string() + "/bad_table.cube:", 0) == 0);
}
