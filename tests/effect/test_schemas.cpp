// docs/schemas/effect.schema.json and chain.schema.json: every key and enum matches what the
// loader accepts (read back from the loader's own "expected one of" messages), and every effect
// and chain in the repository validates (tests/effect/validate_schemas.py, python3-jsonschema).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/effect/effect_test_util.h"

using namespace fx;
using namespace fx::effect;
using namespace fx::effect::test;

namespace {

using Names = std::vector<std::string>;

json::Value schema(const std::string& kind) {
  auto doc = json::Document::load(std::string(FXGRAPH_SOURCE_DIR) + "/docs/schemas/" + kind +
                                  ".schema.json");
  REQUIRE_MESSAGE(doc.ok(), errorText(doc));
  return doc->root().value();
}

// Sorted: the order of keys carries no meaning.
Names keys(const json::Value& object) {
  Names out;
  for (auto it = object.begin(); it != object.end(); ++it) out.push_back(it.key());
  std::sort(out.begin(), out.end());
  return out;
}

Names sorted(Names v) {
  std::sort(v.begin(), v.end());
  return v;
}

// The names listed after "expected one of " in the only error of `r`.
template <class T>
Names expectedOneOf(const Result<T>& r) {
  REQUIRE_FALSE(r.ok());
  REQUIRE(r.errors().size() == 1);
  const std::string& m = r.error().message;
  const size_t at = m.find("expected one of ");
  REQUIRE_MESSAGE(at != std::string::npos, m);
  Names out;
  std::string rest = m.substr(at + 16);
  size_t start = 0;
  while ((start = rest.find('\'', start)) != std::string::npos) {
    const size_t end = rest.find('\'', start + 1);
    out.push_back(rest.substr(start + 1, end - start - 1));
    start = end + 1;
  }
  std::sort(out.begin(), out.end());
  return out;
}

// An effect whose one pass (and one of each other object) can take an extra key or value.
std::string effectWith(const std::string& top, const std::string& param, const std::string& tex,
                       const std::string& comp, const std::string& pass, const std::string& input,
                       const std::string& size) {
  return R"({"params": {"s": {"type": "float", "default": 1)" + param +
         R"(}, "f": {"type": "file", "default": "x.png"}},
             "textures": {"t": {"param": "f")" +
         tex + R"(}},
             "computed": {"c": {"function": "gaussian", "sigma": "s")" +
         comp + R"(}},
             "passes": [{"name": "a", "shader": "a.glsl", "size": {"scale": 1)" +
         size + R"(}, "inputs": {"i": {"from": "input")" + input + "}}" + pass + "}]" + top + "}";
}

Result<EffectDesc> effectText(const std::string& text) {
  // The folder of tests/effect/bad/wrong_type holds an a.glsl, so the shader exists.
  return effectFromText(text, bad("input_type/effect.json"));
}

Result<Chain> chainText(const std::string& text) {
  auto doc = json::Document::parse(text, "c.json");
  REQUIRE_MESSAGE(doc.ok(), errorText(doc));
  return parseChain(doc.value());
}

const std::string kX = R"(, "zzzzzzzz": 1)";

}  // namespace

TEST_CASE("schemas: the base effect used below loads") {
  auto e = effectText(effectWith("", "", "", "", "", "", ""));
  CHECK_MESSAGE(e.ok(), errorText(e));
}

TEST_CASE("schemas: effect keys are the loader's keys") {
  const json::Value s = schema("effect");
  const json::Value& d = s["$defs"];
  CHECK(keys(s["properties"]) == expectedOneOf(effectText(effectWith(kX, "", "", "", "", "", ""))));
  CHECK(keys(d["param"]["properties"]) ==
        expectedOneOf(effectText(effectWith("", kX, "", "", "", "", ""))));
  CHECK(keys(d["texture"]["properties"]) ==
        expectedOneOf(effectText(effectWith("", "", kX, "", "", "", ""))));
  CHECK(keys(d["computed"]["properties"]) ==
        expectedOneOf(effectText(effectWith("", "", "", kX, "", "", ""))));
  CHECK(keys(d["pass"]["properties"]) ==
        expectedOneOf(effectText(effectWith("", "", "", "", kX, "", ""))));
  CHECK(keys(d["input"]["anyOf"][1]["properties"]) ==
        expectedOneOf(effectText(effectWith("", "", "", "", "", kX, ""))));
  Names sizeKeys = keys(d["size"]["oneOf"][0]["properties"]);
  for (const std::string& k : keys(d["size"]["oneOf"][1]["properties"])) sizeKeys.push_back(k);
  std::sort(sizeKeys.begin(), sizeKeys.end());
  CHECK(sizeKeys == expectedOneOf(effectText(effectWith("", "", "", "", "", "", kX))));
  CHECK(keys(s["properties"]["footprint"]["oneOf"][1]["properties"]) ==
        expectedOneOf(
            effectText(effectWith(R"(, "footprint": {"zzzzzzzz": 1})", "", "", "", "", "", ""))));
}

TEST_CASE("schemas: effect enums are the loader's choices") {
  const json::Value s = schema("effect");
  const json::Value& d = s["$defs"];
  auto e = [](const std::string& pass, const std::string& input) {
    return effectText(effectWith("", "", "", "", pass, input, ""));
  };
  CHECK(sorted(d["pass"]["properties"]["format"]["enum"].get<Names>()) ==
        expectedOneOf(e(R"(, "format": "zzzzzzzz")", "")));
  CHECK(sorted(d["pass"]["properties"]["mode"]["enum"].get<Names>()) ==
        expectedOneOf(e(R"(, "mode": "zzzzzzzz")", "")));
  const json::Value& in = d["input"]["anyOf"][1]["properties"];
  CHECK(sorted(in["filter"]["enum"].get<Names>()) ==
        expectedOneOf(e("", R"(, "filter": "zzzzzzzz")")));
  CHECK(sorted(in["wrap"]["enum"].get<Names>()) == expectedOneOf(e("", R"(, "wrap": "zzzzzzzz")")));
  CHECK(sorted(d["param"]["properties"]["type"]["enum"].get<Names>()) ==
        expectedOneOf(effectText(R"({"params": {"p": {"type": "zzzzzzzz", "default": 1}},
                                     "passes": [{"name": "a", "shader": "a.glsl"}]})")));
  Names types;
  for (int k = 0; k <= int(ParamType::file); ++k) types.emplace_back(paramTypeName(ParamType(k)));
  CHECK(d["param"]["properties"]["type"]["enum"].get<Names>() == types);
  CHECK(Names{d["computed"]["properties"]["function"]["const"].get<std::string>()} ==
        expectedOneOf(effectText(R"({"params": {"s": {"type": "float", "default": 1}},
              "computed": {"c": {"function": "zzzzzzzz", "sigma": "s"}},
              "passes": [{"name": "a", "shader": "a.glsl"}]})")));
  CHECK(d["pass"]["properties"]["repeat"]["anyOf"][0]["maximum"].get<int>() == kMaxRepeat);
}

TEST_CASE("schemas: chain keys and enums are the loader's") {
  const json::Value s = schema("chain");
  CHECK(keys(s["properties"]) == expectedOneOf(chainText(R"({"effects": [], "zzzzzzzz": 1})")));
  CHECK(keys(s["$defs"]["entry"]["properties"]) ==
        expectedOneOf(chainText(R"({"effects": [{"effect": "a", "zzzzzzzz": 1}]})")));
  CHECK(sorted(s["properties"]["output_format"]["enum"].get<Names>()) ==
        expectedOneOf(chainText(R"({"effects": [], "output_format": "zzzzzzzz"})")));
}

TEST_CASE("schemas: every effect and chain in the repository validates (python3-jsonschema)") {
  const std::string root = FXGRAPH_SOURCE_DIR;
  const std::string log =
      (std::filesystem::temp_directory_path() / "fxgraph_validate_schemas.log").string();
  REQUIRE_MESSAGE(std::filesystem::exists("/usr/bin/python3"), "Debian's python3 is missing");
  const std::string cmd = "/usr/bin/python3 " + root + "/tests/effect/validate_schemas.py " + root +
                          " > " + log + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  CHECK_MESSAGE(rc == 0, text.str());
  CHECK(text.str().find(" 0 problems") != std::string::npos);
}
