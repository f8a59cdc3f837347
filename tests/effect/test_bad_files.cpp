// Bad effect and chain files under tests/effect/bad/: each one's errors as catalogue ids with
// their file:line:col (tests/error_id_lists.h), and for a few of them the full messages as
// Error::str() prints them. "@" stands for this folder (tests/effect/).
#include <doctest/doctest.h>

#include <filesystem>
#include <set>

#include "tests/effect/effect_test_util.h"
#include "tests/error_id_lists.h"
#include "tests/expanded_lookup.h"

using namespace fx;
using namespace fx::effect;
using namespace fx::effect::test;
using fx::test::errorIds;

namespace {

struct Bad {
  const char* file;                 // a folder with effect.json, or a .chain.json, under bad/
  std::vector<std::string> errors;  // "file:line:col: id", or full messages in kFullMessages
};

std::string at(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '@' ? testDir() + "/" : std::string(1, c);
  return out;
}

std::vector<std::string> at(const std::vector<std::string>& v) {
  std::vector<std::string> out;
  for (const std::string& s : v) out.push_back(at(s));
  return out;
}

// Effects loaded on their own, as the library loads them (the folder is the expected name).
const std::vector<Bad> kBadEffects = {
    // computed uniform and footprint syntax
    {"bad_computed",
     {"@bad/bad_computed/effect.json:4:14: json_missing_key",
      "@bad/bad_computed/effect.json:4:27: json_unknown_choice",
      "@bad/bad_computed/effect.json:5:13: json_type",
      "@bad/bad_computed/effect.json:7:27: json_out_of_range",
      "@bad/bad_computed/effect.json:7:40: effect_footprint",
      "@bad/bad_computed/effect.json:7:44: json_unknown_key"}},
    // computed sigma and footprint naming unsuitable parameters
    {"computed_not_float",
     {"@bad/computed_not_float/effect.json:7:5: effect_computed_param",
      "@bad/computed_not_float/effect.json:9:26: effect_footprint_param"}},
    // a default outside [min, max]: an error, not a clamp
    {"default_out_of_range",
     {"@bad/default_out_of_range/effect.json:4:42: param_default_out_of_range"}},
    // two passes writing one output; two passes with one name
    {"duplicate_output",
     {"@bad/duplicate_output/effect.json:5:5: effect_duplicate_output",
      "@bad/duplicate_output/effect.json:6:5: effect_duplicate_pass"}},
    // an enum default that is not among the choices
    {"enum_default", {"@bad/enum_default/effect.json:4:85: json_unknown_choice"}},
    // names that cannot be GLSL identifiers, and a clash
    {"glsl_names",
     {"@bad/glsl_names/effect.json:4:5: effect_glsl_name",
      "@bad/glsl_names/effect.json:5:5: effect_glsl_name",
      "@bad/glsl_names/effect.json:11:17: effect_glsl_clash",
      "@bad/glsl_names/effect.json:11:33: effect_glsl_name",
      "@bad/glsl_names/effect.json:11:51: effect_glsl_clash",
      "@bad/glsl_names/effect.json:11:68: effect_glsl_name"}},
    // a repeated output's history without an index
    {"history_repeated", {"@bad/history_repeated/effect.json:6:80: effect_repeated_no_index"}},
    // a level that is not TEXTURE.mip[EXPR], one whose index does not parse, and a layer's mip
    // level, which effects do not take
    {"level_syntax",
     {"@bad/level_syntax/effect.json:4:48: effect_level_malformed",
      "@bad/level_syntax/effect.json:5:48: effect_bad_index",
      "@bad/level_syntax/effect.json:6:48: effect_level_layer_mip"}},
    // layers of one texture in two formats, a texture written as layers and as a mip level, a
    // layer read with mipmap filtering and as history
    {"layer_use",
     {"@bad/layer_use/effect.json:5:69: effect_level_format",
      "@bad/layer_use/effect.json:6:48: effect_level_mixed",
      "@bad/layer_use/effect.json:8:17: effect_level_use",
      "@bad/layer_use/effect.json:8:59: effect_level_use"}},
    // levels of one texture in two formats, a texture named like an output, a level read as
    // history and with mipmap filtering, a texture name with a space, a level on the last pass
    {"level_use",
     {"@bad/level_use/effect.json:5:69: effect_level_format",
      "@bad/level_use/effect.json:7:48: effect_level_clash",
      "@bad/level_use/effect.json:8:48: effect_level_malformed",
      "@bad/level_use/effect.json:10:48: effect_level_use",
      "@bad/level_use/effect.json:7:71: effect_level_use",
      "@bad/level_use/effect.json:9:17: effect_level_use"}},
    // an index expression that does not parse
    {"index_syntax", {"@bad/index_syntax/effect.json:5:33: effect_bad_index"}},
    // inputs of the wrong type or without from
    {"input_type",
     {"@bad/input_type/effect.json:4:57: json_type",
      "@bad/input_type/effect.json:4:65: json_missing_key",
      "@bad/input_type/effect.json:5:49: json_type"}},
    // reading a later pass's output without history
    {"later_pass", {"@bad/later_pass/effect.json:4:74: effect_later_pass"}},
    // malformed JSON: a trailing comma
    {"malformed_json", {"@bad/malformed_json/effect.json:4:66: json_syntax"}},
    // many errors at once, reported together in file order
    {"many_errors",
     {"@bad/many_errors/effect.json:4:22: json_unknown_choice",
      "@bad/many_errors/effect.json:5:13: json_missing_key",
      "@bad/many_errors/effect.json:8:47: json_unknown_choice",
      "@bad/many_errors/effect.json:9:52: json_unknown_choice",
      "@bad/many_errors/effect.json:9:72: json_unknown_choice",
      "@bad/many_errors/effect.json:10:5: json_missing_key",
      "@bad/many_errors/effect.json:10:43: json_type",
      "@bad/many_errors/effect.json:12:16: json_type"}},
    // a missing shader file
    {"missing_shader", {"@bad/missing_shader/effect.json:4:29: file_not_found"}},
    // a missing texture file; 'file' and 'param' together or neither
    {"missing_texture_file",
     {"@bad/missing_texture_file/effect.json:4:23: file_not_found",
      "@bad/missing_texture_file/effect.json:5:32: effect_texture_source",
      "@bad/missing_texture_file/effect.json:6:16: effect_texture_source"}},
    // a 'name' that is not the folder's
    {"name_mismatch", {"@bad/name_mismatch/effect.json:2:11: effect_name_mismatch"}},
    // no passes
    {"no_passes", {"@bad/no_passes/effect.json:3:13: effect_no_passes"}},
    // an index on an output that is not repeated
    {"not_repeated_index", {"@bad/not_repeated_index/effect.json:5:57: effect_not_repeated_index"}},
    // pass and output names that would break graph names
    {"pass_names",
     {"@bad/pass_names/effect.json:4:5: effect_plain_name",
      "@bad/pass_names/effect.json:5:5: effect_plain_name"}},
    // repeat naming a float parameter
    {"repeat_not_int", {"@bad/repeat_not_int/effect.json:7:5: effect_repeat_param"}},
    // repeat literals above kMaxRepeat, one too long for a long
    {"repeat_too_many",
     {"@bad/repeat_too_many/effect.json:4:5: effect_repeat_too_many",
      "@bad/repeat_too_many/effect.json:6:5: effect_repeat_too_many"}},
    // repeat and define values of the wrong type
    {"repeat_type",
     {"@bad/repeat_type/effect.json:4:49: json_type",
      "@bad/repeat_type/effect.json:5:56: json_type"}},
    // reading a repeated output without an index
    {"repeated_no_index", {"@bad/repeated_no_index/effect.json:6:63: effect_repeated_no_index"}},
    // an unknown scene buffer, with a suggestion
    {"scene_buffer", {"@bad/scene_buffer/effect.json:4:57: effect_unknown_scene_buffer"}},
    // a pass reading its own output
    {"self_read", {"@bad/self_read/effect.json:4:74: effect_self_read"}},
    // sizes: 'scale' with 'width', 'width' alone, scale 0, sides out of range
    {"size_both",
     {"@bad/size_both/effect.json:4:47: size_mixed",
      "@bad/size_both/effect.json:6:47: json_missing_key",
      "@bad/size_both/effect.json:8:57: size_scale_not_positive",
      "@bad/size_both/effect.json:10:57: json_out_of_range",
      "@bad/size_both/effect.json:10:70: json_out_of_range"}},
    // a relative size naming a sampler the pass does not have
    {"size_of_non_input", {"@bad/size_of_non_input/effect.json:4:68: effect_size_of_unknown"}},
    // a relative size naming a texture sampler
    {"size_of_texture", {"@bad/size_of_texture/effect.json:7:54: effect_size_of_texture"}},
    // a texture naming a parameter that is not a file
    {"texture_not_file_param",
     {"@bad/texture_not_file_param/effect.json:7:5: effect_texture_param"}},
    // an unknown output format, with a suggestion
    {"unknown_format", {"@bad/unknown_format/effect.json:4:49: json_unknown_choice"}},
    // an unknown input, with a suggestion
    {"unknown_input", {"@bad/unknown_input/effect.json:5:80: effect_unknown_input"}},
    // unknown keys, with suggestions
    {"unknown_key",
     {"@bad/unknown_key/effect.json:3:3: json_unknown_key",
      "@bad/unknown_key/effect.json:5:39: json_unknown_key"}},
    // an unknown texture, with a suggestion
    {"unknown_texture", {"@bad/unknown_texture/effect.json:7:71: effect_unknown_texture"}},
    // a wrong type
    {"wrong_type", {"@bad/wrong_type/effect.json:4:29: json_type"}},
};

// Effects that load, and fail only when a chain expands them (their GLSL, their indices).
const std::vector<std::string> kExpandOnly = {"include_cycle",   "include_missing", "layer_expand",
                                              "level_expand",    "no_fallback",     "self_forward",
                                              "unbounded_count", "version_line"};

// Chains, expanded against the fixture effects and the bad effects above.
const std::vector<Bad> kBadChains = {
    // a broken effect's error, in the effect's file
    {"broken_effect.chain.json", {"@bad/missing_shader/effect.json:4:29: file_not_found"}},
    // enum values not among the choices; bool and file values of the wrong kind
    {"enum_value.chain.json",
     {"@bad/enum_value.chain.json:3:48: json_unknown_choice",
      "@bad/enum_value.chain.json:4:48: json_unknown_choice",
      "@bad/enum_value.chain.json:4:63: json_type",
      "@bad/enum_value.chain.json:4:75: param_empty_path"}},
    // an #include cycle, at the #include that closes it
    {"include_cycle.chain.json", {"@bad/include_cycle/two.glsl:3:5: glsl_include_cycle"}},
    // a GLSL #include of a missing file, at the #include
    {"include_missing.chain.json", {"@bad/include_missing/a.glsl:2:1: glsl_include_missing"}},
    // instance names with '/' or '#'
    {"instance_name.chain.json",
     {"@bad/instance_name.chain.json:3:32: chain_instance_name",
      "@bad/instance_name.chain.json:4:32: chain_instance_name"}},
    // malformed JSON: a missing comma
    {"malformed.chain.json", {"@bad/malformed.chain.json:4:23: json_syntax"}},
    // levels checked at expansion: a gap (levels 0, 1 and 3), a level above 15, a level not
    // half the one above, a level written twice, a level that is the effect's result
    {"level_expand.chain.json",
     {"@bad/level_expand/effect.json:5:48: effect_level_index",
      "@bad/level_expand/effect.json:8:48: effect_level_index",
      "@bad/level_expand/effect.json:10:73: effect_level_size",
      "@bad/level_expand/effect.json:13:48: effect_level_index",
      "@bad/level_expand/effect.json:13:48: effect_level_use"}},
    // layers checked at expansion: a gap (layers 0, 1 and 3), layer 2048, a layer not the size
    // of layer 0, a layer written twice, a layer that is the effect's result
    {"layer_expand.chain.json",
     {"@bad/layer_expand/effect.json:5:48: effect_layer_index",
      "@bad/layer_expand/effect.json:8:48: effect_layer_index",
      "@bad/layer_expand/effect.json:10:72: effect_layer_size",
      "@bad/layer_expand/effect.json:13:48: effect_layer_index",
      "@bad/layer_expand/effect.json:13:48: effect_level_use"}},
    // an index out of range without a fallback
    {"no_fallback.chain.json", {"@bad/no_fallback/effect.json:4:73: effect_index_out_of_range"}},
    // a repeated pass reading its own later iteration, once per iteration
    {"self_forward.chain.json",
     {"@bad/self_forward/effect.json:5:33: effect_index_forward",
      "@bad/self_forward/effect.json:5:33: effect_index_forward"}},
    // a count parameter set above kMaxRepeat
    {"too_many_repeats.chain.json",
     {"@bad/too_many_repeats.chain.json:3:5: effect_repeat_too_many"}},
    // an unknown effect
    {"unknown_effect.chain.json", {"@bad/unknown_effect.chain.json:4:16: effect_unknown"}},
    // a mask when the input has no scene masks
    {"mask.chain.json", {"@bad/mask.chain.json:3:32: mask_unknown"}},
    // areas: a centre of 2 numbers, a zero edge and an unknown key, both a mask and an area, no
    // centre
    {"area.chain.json",
     {"@bad/area.chain.json:3:43: chain_bad_vector", "@bad/area.chain.json:4:62: chain_area_size",
      "@bad/area.chain.json:4:73: json_unknown_key",
      "@bad/area.chain.json:5:50: chain_mask_and_area",
      "@bad/area.chain.json:6:32: json_missing_key"}},
    // chain masks: a self-crossing polygon, a line, no polygons, a misspelt key
    {"masks.chain.json",
     {"@bad/masks.chain.json:3:29: mask_bad_polygon",
      "@bad/masks.chain.json:4:27: mask_bad_polygon",
      "@bad/masks.chain.json:5:27: mask_no_polygons",
      "@bad/masks.chain.json:6:13: json_missing_key",
      "@bad/masks.chain.json:6:14: json_unknown_key"}},
    // an effect named by a path instead of a folder name
    {"effect_path.chain.json",
     {"@bad/effect_path.chain.json:3:16: chain_effect_path",
      "@bad/effect_path.chain.json:4:16: chain_effect_path"}},
    // a chain that is not an object
    {"not_an_object.chain.json", {"@bad/not_an_object.chain.json:1:1: json_type"}},
    // unknown keys, with suggestions
    {"unknown_key.chain.json",
     {"@bad/unknown_key.chain.json:3:3: json_unknown_key",
      "@bad/unknown_key.chain.json:5:24: json_unknown_key"}},
    // an unknown parameter, with a suggestion; wrong value types
    {"unknown_param.chain.json",
     {"@bad/unknown_param.chain.json:3:35: param_unknown",
      "@bad/unknown_param.chain.json:3:61: json_type",
      "@bad/unknown_param.chain.json:3:77: json_type"}},
    // a #version line in a shader
    {"version_line.chain.json", {"@bad/version_line/a.glsl:1:1: glsl_version_line"}},
    // wrong types everywhere, an entry without effect
    {"wrong_types.chain.json",
     {"@bad/wrong_types.chain.json:2:18: json_type",
      "@bad/wrong_types.chain.json:3:20: json_unknown_choice",
      "@bad/wrong_types.chain.json:5:35: json_type", "@bad/wrong_types.chain.json:5:52: json_type",
      "@bad/wrong_types.chain.json:6:5: json_missing_key",
      "@bad/wrong_types.chain.json:7:5: json_type"}},
};

// Full messages: a few of the files above (the wording of the shared size reader, hints that
// list what would have been valid, errors in a file other than the one loaded), and the chains
// whose errors come from expansion and the effect library, which raise them without an id yet.
const std::vector<Bad> kFullMessages = {
    {"size_both",
     {"@bad/size_both/effect.json:4:47: error: size of pass 'a' mixes 'scale'/'of' with "
      "'width'/'height'; use one or the other",
      "@bad/size_both/effect.json:6:47: error: size of pass 'b' is missing required key 'height'",
      "@bad/size_both/effect.json:8:57: error: 'scale' must be greater than 0, got 0",
      "@bad/size_both/effect.json:10:57: error: 'width' must be between 1 and 16384, got 0",
      "@bad/size_both/effect.json:10:70: error: 'height' must be between 1 and 16384, got 99999"}},
    {"unknown_input",
     {"@bad/unknown_input/effect.json:5:80: error: unknown input 'brigth'; did you mean 'bright'? "
      "(inputs are 'input', scene buffers, outputs of earlier passes, 'history:NAME' or "
      "'texture:NAME')"}},
    {"size_of_non_input",
     {"@bad/size_of_non_input/effect.json:4:68: error: pass 'a' sizes its output from 'scr', which "
      "is not one of its inputs; did you mean 'src'?"}},
    {"enum_value.chain.json",
     {"@bad/enum_value.chain.json:3:48: error: unknown choice 'worm' for 'look'; did you mean "
      "'warm'?",
      "@bad/enum_value.chain.json:4:48: error: unknown choice 'sepia' for 'look'; expected one of "
      "'neutral', 'warm', 'cold.blue'",
      "@bad/enum_value.chain.json:4:63: error: expected a boolean for 'on', got a number (1)",
      "@bad/enum_value.chain.json:4:75: error: empty path for 'image'"}},
    {"include_cycle.chain.json",
     {"@bad/include_cycle/two.glsl:3:5: error: #include cycle: one.glsl -> two.glsl -> one.glsl"}},
    // an unknown effect, with a suggestion and the search path
    {"unknown_effect.chain.json",
     {"@bad/unknown_effect.chain.json:4:16: error: unknown effect 'glwo'; did you mean 'glow'? "
      "(search path: @fixtures/effects, @bad)"}},
    // levels checked at expansion: a gap (levels 0, 1 and 3), a level above 15, a level not
    // half the one above, a level written twice, a level that is the effect's result
    {"level_expand.chain.json",
     {"@bad/level_expand/effect.json:5:48: error: level 2 of 'level_expand/gap' is written by no "
      "pass; its levels 0 to 3 must all be written",
      "@bad/level_expand/effect.json:8:48: error: 'level_expand/c' as level 16 of "
      "'level_expand/far': levels are 0 to 14",
      "@bad/level_expand/effect.json:10:73: error: 'level_expand/e' as level 1 of "
      "'level_expand/quarter' is not the size of level 0 ('level_expand/d') halved once at every "
      "viewport size; size its pass by \"scale\" 0.5 of the level above (or another whole number "
      "of halvings of what level 0 is sized from)",
      "@bad/level_expand/effect.json:13:48: error: 'level_expand/g' as level 0 of "
      "'level_expand/twice': 'level_expand/f' writes that level already",
      "@bad/level_expand/effect.json:13:48: error: 'level_expand/g' as level 0 of "
      "'level_expand/twice' is the effect's result, which the next effect reads as a texture of "
      "its own"}},
    // an index out of range without a fallback
    {"no_fallback.chain.json",
     {"@bad/no_fallback/effect.json:4:73: error: 'down[i-1]' is -1 at i=0, outside 0..1, and the "
      "input has no 'fallback'"}},
    // a repeated pass reading its own later iteration
    {"self_forward.chain.json",
     {"@bad/self_forward/effect.json:5:33: error: 'iter[i+1]' is 1 at i=0; a repeated pass reads "
      "only its own earlier iterations (an index below i)",
      "@bad/self_forward/effect.json:5:33: error: 'iter[i+1]' is 2 at i=1; a repeated pass reads "
      "only its own earlier iterations (an index below i)"}},
    // a count parameter set above kMaxRepeat
    {"too_many_repeats.chain.json",
     {"@bad/too_many_repeats.chain.json:3:5: error: pass 'iter' of 'unbounded_count' repeats 1000 "
      "times ('count'); at most 256 are allowed"}},
};

bool isChain(const std::string& file) {
  return file.size() > 11 && file.compare(file.size() - 11, 11, ".chain.json") == 0;
}

}  // namespace

TEST_CASE("bad files: every bad effect fails with exactly its errors") {
  for (const Bad& b : kBadEffects) {
    const std::string file = b.file;
    CAPTURE(file);
    auto r = loadEffectFile(bad(std::string(b.file) + "/effect.json"), b.file);
    CHECK(errorIds(r) == at(b.errors));
  }
}

TEST_CASE("bad files: effects whose problems only expansion finds still load") {
  for (const std::string& name : kExpandOnly) {
    CAPTURE(name);
    auto r = loadEffectFile(bad(name + "/effect.json"), name);
    CHECK_MESSAGE(r.ok(), errorText(r));
  }
}

TEST_CASE("bad files: every bad chain fails with exactly its errors") {
  for (const Bad& b : kBadChains) {
    const std::string file = b.file;
    CAPTURE(file);
    auto r = expandFixtureChain(bad(b.file));
    CHECK(errorIds(r) == at(b.errors));
  }
}

TEST_CASE("bad files: a few bad files with their full messages") {
  for (const Bad& b : kFullMessages) {
    const std::string file = b.file;
    CAPTURE(file);
    const std::vector<std::string> messages =
        isChain(file) ? errorStrings(expandFixtureChain(bad(file)))
                      : errorStrings(loadEffectFile(bad(file + "/effect.json"), file));
    CHECK(messages == at(b.errors));
  }
}

TEST_CASE("bad files: values out of range in a chain are warnings, and are clamped") {
  auto r = expandFixtureChain(bad("out_of_range.chain.json"));
  REQUIRE_MESSAGE(r.ok(), errorText(r));
  CHECK(warningStrings(r->warnings) ==
        at(std::vector<std::string>{
            "@bad/out_of_range.chain.json:3:48: warning: 'threshold' out of range: 20 is above "
            "the maximum 16; clamped to 16",
            "@bad/out_of_range.chain.json:3:60: warning: 'tint' out of range: -1 is below the "
            "minimum 0; clamped to 0",
            "@bad/out_of_range.chain.json:3:85: warning: 'sigma' out of range: -3 is below the "
            "minimum 0; clamped to 0",
            "@bad/out_of_range.chain.json:4:48: warning: 'levels' out of range: 9 is above the "
            "maximum 8; clamped to 8"}));
  const PassProgram* p = fx::test::findProgram(r.value(), "glow/combine");
  REQUIRE(p);
  for (const UniformValue& u : p->uniforms) {
    if (u.name == "threshold") CHECK(u.v[0] == 16);
    if (u.name == "tint")
      CHECK(std::vector<float>{u.v[0], u.v[1], u.v[2]} == std::vector<float>{0, 0.5f, 0.5f});
    if (u.name == "sigma") CHECK(u.v[0] == 0);
    if (u.name == "kernel_radius") CHECK(u.v[0] == 0);  // sigma 0: the identity kernel
  }
  // levels clamped to 8: eight down and eight up passes.
  CHECK(fx::test::findProgram(r.value(), "pyramid/down[7]") != nullptr);
  CHECK(fx::test::findProgram(r.value(), "pyramid/down[8]") == nullptr);
  CHECK(fx::test::findProgram(r.value(), "pyramid/up[7]") != nullptr);
}

TEST_CASE("bad files: every file under bad/ has its expectation here") {
  namespace fs = std::filesystem;
  std::set<std::string> listed = {"out_of_range.chain.json"};
  for (const Bad& b : kBadEffects) listed.insert(b.file);
  for (const Bad& b : kBadChains) listed.insert(b.file);
  for (const Bad& b : kFullMessages) listed.insert(b.file);
  for (const std::string& n : kExpandOnly) listed.insert(n);
  CHECK(kBadEffects.size() + kBadChains.size() + 1 >= 15);
  for (const auto& entry : fs::directory_iterator(bad(""))) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".cube") continue;  // the .cube parser's own bad files
    CAPTURE(name);
    CHECK(listed.count(name) == 1);
  }
}
