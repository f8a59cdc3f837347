// Every effect of the library, wrapped as compute and as fragment shader, passes Khronos'
// reference compiler (glslangValidator from glslang-tools) offline: no driver's leniency hides
// a portability error.
#include <doctest/doctest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "engine/effect/chain_expand.h"
#include "engine/effect/chain_load.h"
#include "engine/effect/glsl_wrap.h"
#include "engine/effect/library.h"

namespace fs = std::filesystem;

namespace {

// Compiles `source` with glslangValidator; returns its output ("" on success).
std::string glslang(const std::string& source, const std::string& stage, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "fxgraph-glslang";
  fs::create_directories(dir);
  const fs::path file = dir / (name + "." + stage);
  const fs::path log = dir / (name + "." + stage + ".log");
  std::ofstream(file) << source;
  const std::string cmd =
      "glslangValidator -S " + stage + " " + file.string() + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc == 0) return "";
  std::ifstream in(log);
  return std::string(std::istreambuf_iterator<char>(in), {}) + "(exit " + std::to_string(rc) + ")";
}

// Every program of `chain` (loaded against the library and the test fixtures), in both modes.
void checkChain(const std::string& text) {
  const std::string root = FXGRAPH_SOURCE_DIR;
  auto expanded =
      fx::effect::loadAndExpandChain(fx::effect::ChainSource::text(text, "fused.json"),
                                     {root + "/effects", root + "/tests/effect/fixtures/effects"});
  REQUIRE_MESSAGE(expanded.ok(), fx::errorText(expanded));
  for (const fx::effect::PassProgram& prog : expanded->programs) {
    std::string tag = prog.pass;
    for (char& c : tag)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    // Not a structured binding: doctest's message captures `stage` in a lambda, which clang
    // refuses for a binding before C++20 (the sanitizer build is clang).
    for (const auto& modeStage : {std::pair{fx::effect::PassMode::compute, "comp"},
                                  std::pair{fx::effect::PassMode::fragment, "frag"}}) {
      const fx::effect::PassMode mode = modeStage.first;
      const char* stage = modeStage.second;
      const std::string log = glslang(fx::effect::wrapShader(prog, mode), stage, tag);
      CHECK_MESSAGE(log.empty(), prog.pass << " (" << stage << "):\n" << log);
    }
  }
}

}  // namespace

TEST_CASE("fused programs compile with glslangValidator in both modes") {
  // Five pointwise effects, negative three times; bloom's combine with grade, tint and tonemap;
  // an effect with its own helper, constant and struct fused with itself.
  checkChain(R"({"effects": [{"effect": "negative"}, {"effect": "color_grade"},
    {"effect": "negative"}, {"effect": "tint_gradient"}, {"effect": "negative"}]})");
  checkChain(R"({"effects": [{"effect": "bloom"}, {"effect": "color_grade"},
    {"effect": "tint_gradient"}, {"effect": "tonemap"}]})");
  checkChain(R"({"effects": [{"effect": "shade"}, {"effect": "shade"}, {"effect": "negative"}]})");
}

TEST_CASE("every library effect compiles with glslangValidator in both modes") {
  if (std::system("glslangValidator --version > /dev/null 2>&1") != 0) {
    FAIL("glslangValidator not found: install glslang-tools (tools/install-deps.sh does)");
  }
  const std::string effects = std::string(FXGRAPH_SOURCE_DIR) + "/effects";
  fx::effect::EffectLibrary library({effects});
  const std::vector<std::string> names = library.available();
  REQUIRE(names.size() >= 1);
  int checked = 0;
  for (const std::string& name : names) {
    fx::effect::Chain chain;
    chain.file = effects + "/" + name + "/effect.json";
    fx::effect::ChainEntry entry;
    entry.effect = name;
    chain.entries.push_back(entry);
    auto expanded = fx::effect::expandChain(chain, library);
    REQUIRE_MESSAGE(expanded.ok(), name << ": " << fx::errorText(expanded));
    for (const fx::effect::PassProgram& prog : expanded->programs) {
      std::string tag = prog.pass;
      for (char& c : tag)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      const std::string compute =
          glslang(fx::effect::wrapShader(prog, fx::effect::PassMode::compute), "comp", tag);
      CHECK_MESSAGE(compute.empty(), prog.pass << " (compute):\n" << compute);
      const std::string fragment =
          glslang(fx::effect::wrapShader(prog, fx::effect::PassMode::fragment), "frag", tag);
      CHECK_MESSAGE(fragment.empty(), prog.pass << " (fragment):\n" << fragment);
      checked += 2;
    }
  }
  MESSAGE(checked << " shaders of " << names.size() << " effects checked");
}
