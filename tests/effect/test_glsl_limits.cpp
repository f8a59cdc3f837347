// GLSL source limits (issue 16): an include depth limit, a bound on the expanded size (files that
// include the next twice expand to 2^N), a size limit per file, only regular files, and #include
// and shader paths confined to the effect's search folder and the chain's folder. Each is checked
// before the work and has its own error id at the #include (or the shader) that breaks it. Line
// numbers past 100,000 map back to their own file (they were once encoded as file * 100000).
#include <doctest/doctest.h>

#include <sys/stat.h>

#include <filesystem>

#include "engine/core/error_ids.h"
#include "engine/effect/glsl_source.h"
#include "tests/cli_runner.h"
#include "tests/effect/effect_test_util.h"
#include "tests/error_id_lists.h"

using namespace fx;
using namespace fx::effect;
using fx::test::errorIds;
using fx::test::errorStrings;
using fx::test::scratchDir;
using fx::test::writeScratch;

namespace {

std::string scratch(const std::string& rel) { return (scratchDir() / rel).generic_string(); }

std::vector<std::string> ids(const std::string& path, const std::vector<std::string>& roots = {}) {
  auto src = loadGlsl(path, roots);
  return src ? std::vector<std::string>{} : errorIds(src.errors());
}

}  // namespace

TEST_CASE("glsl limits: includes nested deeper than the limit stop at the #include") {
  const int n = kMaxIncludeDepth + 5;
  for (int i = 0; i < n; ++i)
    writeScratch("deep/f" + std::to_string(i) + ".glsl",
                 "  #include \"f" + std::to_string(i + 1) + ".glsl\"\n");
  writeScratch("deep/f" + std::to_string(n) + ".glsl", "float x;\n");
  // f0 is depth 0; the #include in f<kMaxIncludeDepth> would open the 33rd nested file.
  CHECK(ids(scratch("deep/f0.glsl")) ==
        std::vector<std::string>{scratch("deep/f" + std::to_string(kMaxIncludeDepth) + ".glsl") +
                                 ":1:3: glsl_include_too_deep"});
  // At the limit itself everything loads.
  CHECK(ids(scratch("deep/f5.glsl")).empty());
}

TEST_CASE("glsl limits: files that include the next twice stop at the expanded size") {
  // 2^24 pastes of a 40-byte file, about 670 MB: refused within the 4 MiB bound.
  const int n = 24;
  for (int i = 0; i < n; ++i)
    writeScratch("twice/g" + std::to_string(i) + ".glsl", "#include \"g" + std::to_string(i + 1) +
                                                              ".glsl\"\n#include \"g" +
                                                              std::to_string(i + 1) + ".glsl\"\n");
  writeScratch("twice/g" + std::to_string(n) + ".glsl",
               "float forty_bytes_of_code_here_x = 1.0;\n");
  auto src = loadGlsl(scratch("twice/g0.glsl"));
  REQUIRE_FALSE(src.ok());
  REQUIRE(src.errors().size() == 1);
  CHECK(src.error().id == ErrorId::glsl_expanded_too_large);
  CHECK(src.error().message.find("larger than 4194304 bytes") != std::string::npos);
}

TEST_CASE("glsl limits: a file above the size limit is refused before it is read") {
  writeScratch("big/huge.glsl", std::string(kMaxGlslFileBytes + 1, ' '));
  writeScratch("big/main.glsl", "\n#include \"huge.glsl\"\n");
  CHECK(errorStrings(loadGlsl(scratch("big/main.glsl"))) ==
        std::vector<std::string>{scratch("big/main.glsl") + ":2:1: error: included file '" +
                                 scratch("big/huge.glsl") +
                                 "' has 1048577 bytes, above the limit "
                                 "of 1048576 for one GLSL file"});
  CHECK(ids(scratch("big/huge.glsl")) ==
        std::vector<std::string>{scratch("big/huge.glsl") + ": glsl_file_too_large"});
}

TEST_CASE("glsl limits: a FIFO or a folder is not read") {
  writeScratch("odd/main.glsl", "#include \"fifo.glsl\"\n#include \"dir.glsl\"\n");
  writeScratch("odd/dirmain.glsl", "#include \"dir.glsl\"\n");
  std::filesystem::create_directories(scratchDir() / "odd/dir.glsl");
  REQUIRE(mkfifo(scratch("odd/fifo.glsl").c_str(), 0600) == 0);
  CHECK(ids(scratch("odd/main.glsl")) ==
        std::vector<std::string>{scratch("odd/main.glsl") + ":1:1: glsl_not_a_file"});
  CHECK(ids(scratch("odd/dirmain.glsl")) ==
        std::vector<std::string>{scratch("odd/dirmain.glsl") + ":1:1: glsl_not_a_file"});
  CHECK(ids("/dev/zero") == std::vector<std::string>{"/dev/zero: glsl_not_a_file"});
}

TEST_CASE("glsl limits: #include paths stay inside the allowed folders") {
  writeScratch("conf/fx/e/main.glsl",
               "#include \"../common/ok.glsl\"\n#include \"../../outside.glsl\"\n");
  writeScratch("conf/fx/common/ok.glsl", "float ok;\n");
  writeScratch("conf/outside.glsl", "float secret;\n");
  writeScratch("conf/fx/e/abs.glsl", "#include \"/etc/passwd\"\n");
  const std::vector<std::string> roots{scratch("conf/fx")};
  CHECK(ids(scratch("conf/fx/e/main.glsl"), roots) ==
        std::vector<std::string>{scratch("conf/fx/e/main.glsl") + ":2:1: glsl_path_outside"});
  CHECK(ids(scratch("conf/fx/e/abs.glsl"), roots) ==
        std::vector<std::string>{scratch("conf/fx/e/abs.glsl") + ":1:1: glsl_path_outside"});
  // A symbolic link inside the folder that points outside it is outside too.
  std::filesystem::create_symlink(scratchDir() / "conf/outside.glsl",
                                  scratchDir() / "conf/fx/common/link.glsl");
  writeScratch("conf/fx/e/link.glsl", "#include \"../common/link.glsl\"\n");
  CHECK(ids(scratch("conf/fx/e/link.glsl"), roots) ==
        std::vector<std::string>{scratch("conf/fx/e/link.glsl") + ":1:1: glsl_path_outside"});
  // The top file itself is checked (its error has no line; the caller puts it at "shader").
  CHECK(ids(scratch("conf/outside.glsl"), roots) ==
        std::vector<std::string>{scratch("conf/outside.glsl") + ": glsl_path_outside"});
  CHECK(ids(scratch("conf/fx/common/ok.glsl"), roots).empty());
}

TEST_CASE("glsl limits: a shader's own #line is refused, since the engine numbers lines") {
  writeScratch("line/l.glsl", "float a;\n  #line 40\n");
  CHECK(ids(scratch("line/l.glsl")) ==
        std::vector<std::string>{scratch("line/l.glsl") + ":2:3: glsl_line_directive"});
}

TEST_CASE("glsl limits: an error past line 100,000 of a file is reported in that file") {
  std::string big;
  for (int i = 1; i <= 100005; ++i) big += i == 100003 ? "float here;\n" : "\n";
  writeScratch("long/big.glsl", big);
  writeScratch("long/main.glsl", "float before;\n#include \"big.glsl\"\nfloat after;\n");
  auto src = loadGlsl(scratch("long/main.glsl"));
  REQUIRE_MESSAGE(src.ok(), errorText(src));
  // The driver numbers each line by its position in the text (glsl_source.h).
  const size_t at = src->text.find("float here;");
  const long line = 1 + long(std::count(src->text.begin(), src->text.begin() + long(at), '\n'));
  const Errors e = mapCompileLog("0:" + std::to_string(line) + "(1): error: boom\n" +
                                     "0:" + std::to_string(line + 4) + "(1): error: after\n",
                                 src.value(), {});
  CHECK(errorStrings(Result<Ok>(e)) ==
        std::vector<std::string>{scratch("long/big.glsl") + ":100003:1: error: boom",
                                 scratch("long/main.glsl") + ":3:1: error: after"});
}

TEST_CASE("glsl limits: an effect's shader path outside its search folder fails at \"shader\"") {
  const std::string json =
      R"({"name": "esc", "passes": [{"name": "main", "shader": "../../outside.glsl", )"
      R"("inputs": {"src": "input"}}]})";
  writeScratch("conf3/fx/esc/effect.json", json);
  writeScratch("conf3/outside.glsl", "vec4 effect(vec2 uv, ivec2 pixel) { return vec4(0); }\n");
  Chain chain;
  chain.file = scratch("conf3/chains/c.json");
  ChainEntry entry;
  entry.effect = "esc";
  entry.loc = {chain.file, 1, 1};
  chain.entries.push_back(entry);
  auto expanded = resolveAndExpand(chain, {scratch("conf3/fx")});
  REQUIRE_FALSE(expanded.ok());
  const int col = int(json.find("\"../../outside.glsl\"")) + 1;
  CHECK(errorIds(expanded.errors()) ==
        std::vector<std::string>{scratch("conf3/fx/esc/effect.json") + ":1:" + std::to_string(col) +
                                 ": glsl_path_outside"});
  // Another effect's shader in the same search folder is allowed (docs/effect-format.md).
  writeScratch("conf3/fx/base/shared.glsl",
               "vec4 effect(vec2 uv, ivec2 pixel) { return vec4(0); }\n");
  writeScratch("conf3/fx/esc/effect.json",
               R"({"name": "esc", "passes": [{"name": "main", "shader": "../base/shared.glsl", )"
               R"("inputs": {"src": "input"}}]})");
  CHECK(resolveAndExpand(chain, {scratch("conf3/fx")}).ok());
}
