// Parameters: every type's declaration and value, range clamping and its messages, enums by
// name with suggestions, and the errors of malformed declarations.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "engine/core/json_doc.h"
#include "engine/effect/params.h"
#include "tests/effect/effect_test_util.h"

using namespace fx;
using namespace fx::effect;
using fx::effect::test::errorStrings;

namespace {

// A declaration parsed from `{"p": DECL}` in a fake file "p.json" whose folder is "fx/dir".
Result<ParamDesc> decl(const std::string& text) {
  auto doc = json::Document::parse("{\"p\": " + text + "}", "fx/dir/p.json");
  REQUIRE_MESSAGE(doc.ok(), errorText(doc));
  return parseParamDesc(doc->root().children().front(), "fx/dir");
}

ParamDesc good(const std::string& text) {
  auto d = decl(text);
  REQUIRE_MESSAGE(d.ok(), errorText(d));
  return d.value();
}

std::string badDecl(const std::string& text) {
  auto d = decl(text);
  REQUIRE_FALSE(d.ok());
  std::string out;
  for (const Error& e : d.errors()) out += e.str() + "\n";
  return out;
}

// A value for `desc` parsed from `{"v": VALUE}` in "chains/c.json".
Result<ParamValue> val(const ParamDesc& desc, const std::string& text) {
  auto doc = json::Document::parse("{\"v\": " + text + "}", "chains/c.json");
  REQUIRE_MESSAGE(doc.ok(), errorText(doc));
  return parseParamValue(doc->root().children().front(), desc, "chains");
}

}  // namespace

TEST_CASE("params: float with every optional key") {
  const ParamDesc d =
      good(R"({"type": "float", "default": 1.5, "min": 0, "max": 4, "step": 0.1,)"
           R"( "label": "Threshold", "description": "Luminance above which pixels glow",)"
           R"( "quality": true})");
  CHECK(d.name == "p");
  CHECK(d.type == ParamType::float_);
  CHECK(d.defaultValue.v[0] == 1.5);
  CHECK(d.hasMin);
  CHECK(d.hasMax);
  CHECK(d.min.v[0] == 0);
  CHECK(d.max.v[0] == 4);
  CHECK(d.step == 0.1);
  CHECK(d.label == "Threshold");
  CHECK(d.description == "Luminance above which pixels glow");
  CHECK(d.quality);
  CHECK(d.loc.file == "fx/dir/p.json");
  CHECK(d.loc.line == 1);
  CHECK(d.loc.col == 2);  // the key
}

TEST_CASE("params: defaults of the optional keys") {
  const ParamDesc d = good(R"({"type": "float", "default": 0})");
  CHECK(d.label == "p");  // the name
  CHECK(d.description.empty());
  CHECK(d.step == 0.0);
  CHECK_FALSE(d.quality);
  CHECK_FALSE(d.hasMin);
  CHECK_FALSE(d.hasMax);
}

TEST_CASE("params: int, bool and enum") {
  const ParamDesc i = good(R"({"type": "int", "default": 5, "min": 1, "max": 8})");
  CHECK(i.type == ParamType::int_);
  CHECK(i.defaultValue.v[0] == 5);
  CHECK(good(R"({"type": "int", "default": 2.0})").defaultValue.v[0] == 2);  // integral is fine

  const ParamDesc b = good(R"({"type": "bool", "default": true})");
  CHECK(b.type == ParamType::bool_);
  CHECK(b.defaultValue.v[0] == 1);
  CHECK(good(R"({"type": "bool", "default": false})").defaultValue.v[0] == 0);

  const ParamDesc e =
      good(R"({"type": "enum", "choices": ["reinhard", "aces_hill", "agx"], "default": "agx"})");
  CHECK(e.type == ParamType::enum_);
  CHECK(e.choices == std::vector<std::string>{"reinhard", "aces_hill", "agx"});
  CHECK(e.defaultValue.v[0] == 2);  // the index of the choice
}

TEST_CASE("params: vectors and colours, with scalar or per-component bounds") {
  const ParamDesc v2 = good(R"({"type": "vec2", "default": [0.5, -1], "min": -2, "max": [1, 0]})");
  CHECK(v2.type == ParamType::vec2);
  CHECK(v2.defaultValue.v[0] == 0.5);
  CHECK(v2.defaultValue.v[1] == -1);
  CHECK(v2.min.v[0] == -2);
  CHECK(v2.min.v[1] == -2);  // a scalar bound applies to every component
  CHECK(v2.max.v[0] == 1);
  CHECK(v2.max.v[1] == 0);

  const ParamDesc v3 = good(R"({"type": "vec3", "default": [1, 2, 3]})");
  CHECK(v3.defaultValue.v[2] == 3);
  const ParamDesc v4 = good(R"({"type": "vec4", "default": [1, 2, 3, 4]})");
  CHECK(v4.defaultValue.v[3] == 4);
  const ParamDesc c3 = good(R"({"type": "color3", "default": [1, 0.5, 0.25], "min": 0})");
  CHECK(c3.type == ParamType::color3);
  CHECK(c3.defaultValue.v[1] == 0.5);
  const ParamDesc c4 = good(R"({"type": "color4", "default": [0, 0, 0, 1], "min": 0, "max": 1})");
  CHECK(c4.type == ParamType::color4);
  CHECK(c4.defaultValue.v[3] == 1);

  CHECK(paramComponents(ParamType::float_) == 1);
  CHECK(paramComponents(ParamType::enum_) == 1);
  CHECK(paramComponents(ParamType::vec2) == 2);
  CHECK(paramComponents(ParamType::color3) == 3);
  CHECK(paramComponents(ParamType::color4) == 4);
}

TEST_CASE("params: file paths resolve against the declaring file's folder") {
  const ParamDesc f = good(R"({"type": "file", "default": "../luts/warm.cube"})");
  CHECK(f.type == ParamType::file);
  CHECK(f.defaultValue.path == "fx/luts/warm.cube");
  auto v = val(f, R"("luts/cold.cube")");
  REQUIRE(v.ok());
  CHECK(v->path == "chains/luts/cold.cube");  // a chain's value: relative to the chain
}

TEST_CASE("params: type names") {
  const std::vector<std::string> names = {"float", "int",  "bool",   "enum",   "vec2",
                                          "vec3",  "vec4", "color3", "color4", "file"};
  for (size_t k = 0; k < names.size(); ++k) CHECK(paramTypeName(ParamType(k)) == names[k]);
}

TEST_CASE("params: declaration errors, each at its key or value") {
  CHECK(badDecl(R"({"default": 1})") ==
        "fx/dir/p.json:1:7: error: parameter 'p' is missing required key 'type'\n");
  CHECK(badDecl(R"({"type": "flaot", "default": 1})") ==
        "fx/dir/p.json:1:16: error: unknown parameter type 'flaot'; did you mean 'float'?\n");
  CHECK(badDecl(R"({"type": "float"})") ==
        "fx/dir/p.json:1:7: error: parameter 'p' is missing required key 'default'\n");
  CHECK(badDecl(R"({"type": "float", "default": 1, "maxx": 2})") ==
        "fx/dir/p.json:1:39: error: unknown key 'maxx' in parameter 'p'; did you mean 'max'?\n");
  CHECK(badDecl(R"({"type": "float", "default": "1"})") ==
        "fx/dir/p.json:1:36: error: expected a number for 'default', got a string (\"1\")\n");
  CHECK(badDecl(R"({"type": "int", "default": 2.5})") ==
        "fx/dir/p.json:1:34: error: expected an integer for 'default', got a number (2.5)\n");
  CHECK(badDecl(R"({"type": "bool", "default": 1})") ==
        "fx/dir/p.json:1:35: error: expected a boolean for 'default', got a number (1)\n");
  CHECK(badDecl(R"({"type": "vec3", "default": [1, 2]})") ==
        "fx/dir/p.json:1:35: error: expected an array of 3 numbers for 'default', got an array of "
        "2\n");
  CHECK(badDecl(R"({"type": "vec2", "default": [1, "x"]})") ==
        "fx/dir/p.json:1:39: error: expected a number for 'default[1]', got a string (\"x\")\n");
  CHECK(badDecl(R"({"type": "file", "default": ""})") ==
        "fx/dir/p.json:1:35: error: empty path for 'p'\n");
  CHECK(badDecl(R"({"type": "bool", "default": true, "min": 0})") ==
        "fx/dir/p.json:1:41: error: 'min' is only for numeric parameters\n");
  CHECK(badDecl(R"({"type": "vec2", "default": [0, 0], "max": [1, 2, 3]})") ==
        "fx/dir/p.json:1:50: error: expected a number or an array of 2 numbers for 'max', got an "
        "array of 3\n");
  CHECK(badDecl(R"({"type": "float", "default": 1, "min": 2, "max": 1})") ==
        "fx/dir/p.json:1:7: error: 'min' is above 'max' for 'p'\n");
  CHECK(badDecl(R"({"type": "float", "default": 1, "choices": ["a"]})") ==
        "fx/dir/p.json:1:39: error: 'choices' is only for enum parameters\n");
  CHECK(badDecl(R"({"type": "enum", "default": "a"})") ==
        "fx/dir/p.json:1:7: error: enum parameter 'p' is missing required key 'choices'\n");
  CHECK(badDecl(R"({"type": "enum", "choices": [], "default": "a"})") ==
        "fx/dir/p.json:1:35: error: an enum needs at least one choice\n");
  CHECK(badDecl(R"({"type": "enum", "choices": ["a", 2], "default": "a"})") ==
        "fx/dir/p.json:1:41: error: expected a string for 'choices[1]', got a number (2)\n");
  CHECK(badDecl("3") == "fx/dir/p.json:1:7: error: expected an object for 'p', got a number (3)\n");
}

TEST_CASE("params: several declaration errors are reported together, in file order") {
  CHECK(badDecl(R"({"type": "float", "default": 1, "lable": "x", "step": "big"})") ==
        "fx/dir/p.json:1:39: error: unknown key 'lable' in parameter 'p'; did you mean "
        "'label'?\n"
        "fx/dir/p.json:1:61: error: expected a number for 'step', got a string (\"big\")\n");
}

TEST_CASE("params: a default out of range is an error, not a clamp") {
  CHECK(badDecl(R"({"type": "float", "default": 5, "min": 0, "max": 4})") ==
        "fx/dir/p.json:1:36: error: default of 'p' is out of range: 5 is above the maximum 4\n");
  CHECK(badDecl(R"({"type": "color3", "default": [1, -0.5, 0], "min": 0})") ==
        "fx/dir/p.json:1:37: error: default of 'p' is out of range: -0.5 is below the minimum "
        "0\n");
}

TEST_CASE("params: enum values by name, with a suggestion for near misses") {
  const ParamDesc e =
      good(R"({"type": "enum", "choices": ["reinhard", "aces_hill", "agx"], "default": "agx"})");
  auto v = val(e, R"("aces_hill")");
  REQUIRE(v.ok());
  CHECK(v->v[0] == 1);
  CHECK(errorStrings(val(e, R"("aces_hil")")) ==
        std::vector<std::string>{"chains/c.json:1:7: error: unknown choice 'aces_hil' for 'p'; "
                                 "did you mean 'aces_hill'?"});
  CHECK(errorStrings(val(e, R"("filmic")")) ==
        std::vector<std::string>{"chains/c.json:1:7: error: unknown choice 'filmic' for 'p'; "
                                 "expected one of 'reinhard', 'aces_hill', 'agx'"});
  CHECK(errorStrings(val(e, "1")) ==
        std::vector<std::string>{
            "chains/c.json:1:7: error: expected a string for 'v', got a number (1)"});
}

TEST_CASE("params: clamping into range, with the message a warning shows") {
  const ParamDesc f = good(R"({"type": "float", "default": 1, "min": 0, "max": 4})");
  ParamValue v;
  v.v[0] = 4.5;
  CHECK(clampParam(v, f) == "4.5 is above the maximum 4; clamped to 4");
  CHECK(v.v[0] == 4);
  v.v[0] = -0.25;
  CHECK(clampParam(v, f) == "-0.25 is below the minimum 0; clamped to 0");
  CHECK(v.v[0] == 0);
  v.v[0] = 2;
  CHECK(clampParam(v, f) == "");
  CHECK(v.v[0] == 2);
  v.v[0] = std::numeric_limits<double>::quiet_NaN();
  CHECK(clampParam(v, f) == "nan is not a number; set to 0");
  CHECK(v.v[0] == 0);

  // Open-ended ranges clamp only on their bounded side.
  const ParamDesc low = good(R"({"type": "float", "default": 1, "min": 0})");
  v.v[0] = 1e30;
  CHECK(clampParam(v, low) == "");
  v.v[0] = -1;
  CHECK(clampParam(v, low) == "-1 is below the minimum 0; clamped to 0");
}

TEST_CASE("params: NaN goes to the nearest bound there is, else stays") {
  ParamValue v;
  v.v[0] = std::numeric_limits<double>::quiet_NaN();
  CHECK(clampParam(v, good(R"({"type": "float", "default": 1, "max": 4})")) ==
        "nan is not a number; set to 4");
  CHECK(v.v[0] == 4);
  v.v[0] = std::numeric_limits<double>::quiet_NaN();
  CHECK(clampParam(v, good(R"({"type": "float", "default": 1})")) == "");
  CHECK(std::isnan(v.v[0]));
}

TEST_CASE("params: vectors clamp per component and the first change is reported") {
  const ParamDesc c =
      good(R"({"type": "color3", "default": [0, 0, 0], "min": 0, "max": [1, 2, 3]})");
  ParamValue v;
  v.v[0] = 0.5;
  v.v[1] = 2.5;
  v.v[2] = 4;
  CHECK(clampParam(v, c) == "2.5 is above the maximum 2; clamped to 2");
  CHECK(v.v[0] == 0.5);
  CHECK(v.v[1] == 2);
  CHECK(v.v[2] == 3);
}

TEST_CASE("params: ints round before clamping and rounding alone is no change") {
  const ParamDesc i = good(R"({"type": "int", "default": 3, "min": 3, "max": 8})");
  ParamValue v;
  v.v[0] = 2.6;  // a slider's value: rounds to 3, in range
  CHECK(clampParam(v, i) == "");
  CHECK(v.v[0] == 3);
  v.v[0] = 9.4;
  CHECK(clampParam(v, i) == "9 is above the maximum 8; clamped to 8");
  CHECK(v.v[0] == 8);
}

TEST_CASE("params: bool, enum and file values are never clamped") {
  const ParamDesc b = good(R"({"type": "bool", "default": true})");
  ParamValue v;
  v.v[0] = 7;
  CHECK(clampParam(v, b) == "");
  CHECK(v.v[0] == 7);
}
