// Bad effect and chain files under tests/effect/bad/: each one's exact errors, with their
// file:line:col, as Error::str() prints them. "@" stands for this folder (tests/effect/).
#include <doctest/doctest.h>

#include <filesystem>
#include <set>

#include "tests/effect/effect_test_util.h"
#include "tests/expanded_lookup.h"

using namespace fx;
using namespace fx::effect;
using namespace fx::effect::test;

namespace {

struct Bad {
  const char* file;  // a folder with effect.json, or a .chain.json, under bad/
  std::vector<std::string> errors;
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
     {"@bad/bad_computed/effect.json:4:14: error: computed uniform 'other' is missing required key "
      "'sigma'",
      "@bad/bad_computed/effect.json:4:27: error: unknown function 'gauss'; expected one of "
      "'gaussian'",
      "@bad/bad_computed/effect.json:5:13: error: expected an object for 'fine', got a number (3)",
      "@bad/bad_computed/effect.json:7:27: error: 'pixels' must be between 0 and 16384, got -1",
      "@bad/bad_computed/effect.json:7:40: error: footprint 'scale' must be at least 0",
      "@bad/bad_computed/effect.json:7:44: error: unknown key 'params' in footprint; did you mean "
      "'param'?"}},
    // computed sigma and footprint naming unsuitable parameters
    {"computed_not_float",
     {"@bad/computed_not_float/effect.json:7:5: error: computed uniform 'blur': 'radius' is not a "
      "float parameter",
      "@bad/computed_not_float/effect.json:9:26: error: footprint parameter 'radius_px' is not a "
      "float or int parameter"}},
    // a default outside [min, max]: an error, not a clamp
    {"default_out_of_range",
     {"@bad/default_out_of_range/effect.json:4:42: error: default of 'gain' is out of range: 1.5 "
      "is above the maximum 1"}},
    // two passes writing one output; two passes with one name
    {"duplicate_output",
     {"@bad/duplicate_output/effect.json:5:5: error: two passes write 'result'",
      "@bad/duplicate_output/effect.json:6:5: error: duplicate pass name 'a'"}},
    // an enum default that is not among the choices
    {"enum_default",
     {"@bad/enum_default/effect.json:4:85: error: unknown choice 'acse' for 'operator'; did you "
      "mean 'aces'?"}},
    // names that cannot be GLSL identifiers, and a clash
    {"glsl_names",
     {"@bad/glsl_names/effect.json:4:5: error: parameter 'my-gain' is not a GLSL name (letters, "
      "digits and '_', not starting with a digit)",
      "@bad/glsl_names/effect.json:5:5: error: parameter 'fx_time' starts with 'fx_', which the "
      "engine's built-ins use",
      "@bad/glsl_names/effect.json:11:17: error: 'src_size' of sampler 'src' has the same GLSL "
      "name as parameter 'src_size'",
      "@bad/glsl_names/effect.json:11:33: error: sampler 'input' is a GLSL keyword",
      "@bad/glsl_names/effect.json:11:51: error: sampler 'tint' has the same GLSL name as "
      "parameter 'tint'",
      "@bad/glsl_names/effect.json:11:68: error: sampler 'sample' is a GLSL keyword"}},
    // a repeated output's history without an index
    {"history_repeated",
     {"@bad/history_repeated/effect.json:6:80: error: 'down' is repeated; pick an instance: "
      "'history:down[N-1]'"}},
    // an index expression that does not parse
    {"index_syntax",
     {"@bad/index_syntax/effect.json:5:33: error: bad index in 'down[i-]': expected a number, 'i' "
      "or 'N' at position 3 of 'i-'"}},
    // inputs of the wrong type or without from
    {"input_type",
     {"@bad/input_type/effect.json:4:57: error: expected a string or an object for 'src', got a "
      "number (3)",
      "@bad/input_type/effect.json:4:65: error: input 'b' is missing required key 'from'",
      "@bad/input_type/effect.json:5:49: error: expected an object for 'inputs', got an array"}},
    // reading a later pass's output without history
    {"later_pass",
     {"@bad/later_pass/effect.json:4:74: error: 'b' is written by a later pass; read 'history:b' "
      "for the previous frame's value"}},
    // malformed JSON: a trailing comma
    {"malformed_json",
     {"@bad/malformed_json/effect.json:4:66: error: unexpected '}'; expected a key in double "
      "quotes (JSON does not allow a trailing comma)"}},
    // many errors at once, reported together in file order
    {"many_errors",
     {"@bad/many_errors/effect.json:4:22: error: unknown parameter type 'flaot'; did you mean "
      "'float'?",
      "@bad/many_errors/effect.json:5:13: error: enum parameter 'mode' is missing required key "
      "'choices'",
      "@bad/many_errors/effect.json:8:47: error: unknown mode 'vertex'; expected one of 'auto', "
      "'compute', 'fragment'",
      "@bad/many_errors/effect.json:9:52: error: unknown filter 'bilinear'; did you mean 'linear'?",
      "@bad/many_errors/effect.json:9:72: error: unknown wrap 'clamp_to_edge'; expected one of "
      "'clamp', 'repeat', 'mirror'",
      "@bad/many_errors/effect.json:10:5: error: pass is missing required key 'name'",
      "@bad/many_errors/effect.json:10:43: error: expected a string or a number for 'N', got a "
      "boolean (true)",
      "@bad/many_errors/effect.json:12:16: error: expected an object for 'footprint', got a number "
      "(3)"}},
    // a missing shader file
    {"missing_shader",
     {"@bad/missing_shader/effect.json:4:29: error: shader file "
      "'@bad/missing_shader/shaders/nope.glsl' not found"}},
    // a missing texture file; 'file' and 'param' together or neither
    {"missing_texture_file",
     {"@bad/missing_texture_file/effect.json:4:23: error: texture file "
      "'@bad/missing_texture_file/noise.png' not found",
      "@bad/missing_texture_file/effect.json:5:32: error: texture 'both' needs exactly one of "
      "'file' or 'param'",
      "@bad/missing_texture_file/effect.json:6:16: error: texture 'neither' needs exactly one of "
      "'file' or 'param'"}},
    // a 'name' that is not the folder's
    {"name_mismatch",
     {"@bad/name_mismatch/effect.json:2:11: error: effect name 'other' does not match its folder "
      "'name_mismatch'"}},
    // no passes
    {"no_passes", {"@bad/no_passes/effect.json:3:13: error: an effect needs at least one pass"}},
    // an index on an output that is not repeated
    {"not_repeated_index",
     {"@bad/not_repeated_index/effect.json:5:57: error: 'bright' is not repeated; drop the index"}},
    // pass and output names that would break graph names
    {"pass_names",
     {"@bad/pass_names/effect.json:4:5: error: pass name 'a/b' may contain only letters, digits, "
      "'_' and '-'",
      "@bad/pass_names/effect.json:5:5: error: output name 'c[0]' may contain only letters, "
      "digits, '_' and '-'"}},
    // repeat naming a float parameter
    {"repeat_not_int",
     {"@bad/repeat_not_int/effect.json:7:5: error: pass 'a' repeats 'sigma', which is neither a "
      "count nor an int parameter"}},
    // repeat literals above kMaxRepeat, one too long for a long
    {"repeat_too_many",
     {"@bad/repeat_too_many/effect.json:4:5: error: pass 'a' repeats 100000 times; at most 256 are "
      "allowed",
      "@bad/repeat_too_many/effect.json:6:5: error: pass 'b' repeats 99999999999999999999999 "
      "times; at most 256 are allowed"}},
    // repeat and define values of the wrong type
    {"repeat_type",
     {"@bad/repeat_type/effect.json:4:49: error: expected an integer or the name of an int "
      "parameter for 'repeat', got a number (2.5)",
      "@bad/repeat_type/effect.json:5:56: error: expected a string or a number for 'N', got a "
      "boolean (true)"}},
    // reading a repeated output without an index
    {"repeated_no_index",
     {"@bad/repeated_no_index/effect.json:6:63: error: 'down' is repeated; pick an instance: "
      "'down[N-1]'"}},
    // an unknown scene buffer, with a suggestion
    {"scene_buffer",
     {"@bad/scene_buffer/effect.json:4:57: error: unknown scene buffer 'scene.colour'; did you "
      "mean 'scene.color'?"}},
    // a pass reading its own output
    {"self_read",
     {"@bad/self_read/effect.json:4:74: error: pass 'a' reads its own output 'a'; read 'history:a' "
      "for the previous frame's value"}},
    // sizes (the graph file's size reader): 'scale' with 'width', 'width' alone, scale 0, sides
    // out of range
    {"size_both",
     {"@bad/size_both/effect.json:4:47: error: size of pass 'a' mixes 'scale'/'of' with "
      "'width'/'height'; use one or the other",
      "@bad/size_both/effect.json:6:47: error: size of pass 'b' is missing required key 'height'",
      "@bad/size_both/effect.json:8:57: error: 'scale' must be greater than 0, got 0",
      "@bad/size_both/effect.json:10:57: error: 'width' must be between 1 and 16384, got 0",
      "@bad/size_both/effect.json:10:70: error: 'height' must be between 1 and 16384, got 99999"}},
    // a relative size naming a sampler the pass does not have
    {"size_of_non_input",
     {"@bad/size_of_non_input/effect.json:4:68: error: pass 'a' sizes its output from 'scr', which "
      "is not one of its inputs; did you mean 'src'?"}},
    // a relative size naming a texture sampler
    {"size_of_texture",
     {"@bad/size_of_texture/effect.json:7:54: error: pass 'a' sizes its output from 'noise', which "
      "is a texture, not a resource"}},
    // a texture naming a parameter that is not a file
    {"texture_not_file_param",
     {"@bad/texture_not_file_param/effect.json:7:5: error: texture 'noise' names 'strength', which "
      "is not a file parameter"}},
    // an unknown output format, with a suggestion
    {"unknown_format",
     {"@bad/unknown_format/effect.json:4:49: error: unknown output format 'rgba16'; did you mean "
      "'rgba16f'?"}},
    // an unknown input, with a suggestion
    {"unknown_input",
     {"@bad/unknown_input/effect.json:5:80: error: unknown input 'brigth'; did you mean 'bright'? "
      "(inputs are 'input', scene buffers, outputs of earlier passes, 'history:NAME' or "
      "'texture:NAME')"}},
    // unknown keys, with suggestions
    {"unknown_key",
     {"@bad/unknown_key/effect.json:3:3: error: unknown key 'descripton' in effect; did you mean "
      "'description'?",
      "@bad/unknown_key/effect.json:5:39: error: unknown key 'inptus' in pass 'a'; did you mean "
      "'inputs'?"}},
    // an unknown texture, with a suggestion
    {"unknown_texture",
     {"@bad/unknown_texture/effect.json:7:71: error: unknown texture 'nosie'; did you mean "
      "'noise'?"}},
    // a wrong type
    {"wrong_type",
     {"@bad/wrong_type/effect.json:4:29: error: expected a string for 'shader', got a number (3)"}},
};

// Effects that load, and fail only when a chain expands them (their GLSL, their indices).
const std::vector<std::string> kExpandOnly = {"include_cycle", "include_missing", "no_fallback",
                                              "self_forward",  "unbounded_count", "version_line"};

// Chains, expanded against the fixture effects and the bad effects above.
const std::vector<Bad> kBadChains = {
    // a broken effect's error, in the effect's file
    {"broken_effect.chain.json",
     {"@bad/missing_shader/effect.json:4:29: error: shader file "
      "'@bad/missing_shader/shaders/nope.glsl' not found"}},
    // enum values not among the choices; bool and file values of the wrong kind
    {"enum_value.chain.json",
     {"@bad/enum_value.chain.json:3:48: error: unknown choice 'worm' for 'look'; did you mean "
      "'warm'?",
      "@bad/enum_value.chain.json:4:48: error: unknown choice 'sepia' for 'look'; expected one of "
      "'neutral', 'warm', 'cold.blue'",
      "@bad/enum_value.chain.json:4:63: error: expected a boolean for 'on', got a number (1)",
      "@bad/enum_value.chain.json:4:75: error: empty path for 'image'"}},
    // an #include cycle, at the #include that closes it
    {"include_cycle.chain.json",
     {"@bad/include_cycle/two.glsl:3:5: error: #include cycle: one.glsl -> two.glsl -> one.glsl"}},
    // a GLSL #include of a missing file, at the #include
    {"include_missing.chain.json",
     {"@bad/include_missing/a.glsl:2:1: error: cannot open included file '@bad/common/nope.glsl'"}},
    // instance names with '/' or '#'
    {"instance_name.chain.json",
     {"@bad/instance_name.chain.json:3:32: error: instance name 'glow/wide' may not contain '/', "
      "'[', ']' or '#'",
      "@bad/instance_name.chain.json:4:32: error: instance name 'glow#2' may not contain '/', '[', "
      "']' or '#'"}},
    // malformed JSON: a missing comma
    {"malformed.chain.json",
     {"@bad/malformed.chain.json:4:23: error: unexpected string; expected '}'"}},
    // a mask when the input has no scene masks
    {"mask.chain.json",
     {"@bad/mask.chain.json:3:32: error: unknown mask 'window': neither the chain nor the scene "
      "declares masks"}},
    // areas: a centre of 2 numbers, a zero edge and an unknown key, both a mask and an area, no
    // centre
    {"area.chain.json",
     {"@bad/area.chain.json:3:43: error: 'center' must be 3 numbers [x, y, z], got 2",
      "@bad/area.chain.json:4:62: error: area 'size' must be positive and finite",
      "@bad/area.chain.json:4:73: error: unknown key 'radius' in area; expected one of 'center', "
      "'size'",
      "@bad/area.chain.json:5:50: error: an entry has either 'mask' or 'area', not both",
      "@bad/area.chain.json:6:32: error: area is missing required key 'center'"}},
    // chain masks: a self-crossing polygon, a line, no polygons, a misspelt key
    {"masks.chain.json",
     {"@bad/masks.chain.json:3:29: error: mask 'bowtie': polygon 0 is not a simple polygon with "
      "area: it needs 3 or more points in order around its edge, not all on a line and not "
      "crossing itself",
      "@bad/masks.chain.json:4:27: error: mask 'line': polygon 0 is not a simple polygon with "
      "area: it needs 3 or more points in order around its edge, not all on a line and not "
      "crossing itself",
      "@bad/masks.chain.json:5:27: error: mask 'empty' has no polygons",
      "@bad/masks.chain.json:6:13: error: mask 'typo' is missing required key 'polygons'",
      "@bad/masks.chain.json:6:14: error: unknown key 'polygon' in mask 'typo'; did you mean "
      "'polygons'?"}},
    // an index out of range without a fallback
    {"no_fallback.chain.json",
     {"@bad/no_fallback/effect.json:4:73: error: 'down[i-1]' is -1 at i=0, outside 0..1, and the "
      "input has no 'fallback'"}},
    // an effect named by a path instead of a folder name
    {"effect_path.chain.json",
     {"@bad/effect_path.chain.json:3:16: error: effect '../fixtures/effects/glow' is a path; name "
      "the effect's folder and add its parent to 'effect_path'",
      "@bad/effect_path.chain.json:4:16: error: effect '..' is a path; name the effect's folder "
      "and add its parent to 'effect_path'"}},
    // a chain that is not an object
    {"not_an_object.chain.json",
     {"@bad/not_an_object.chain.json:1:1: error: expected an object, got an array"}},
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
    // an unknown effect, with a suggestion and the search path
    {"unknown_effect.chain.json",
     {"@bad/unknown_effect.chain.json:4:5: error: unknown effect 'glwo'; did you mean 'glow'? "
      "(search path: @fixtures/effects, @bad)"}},
    // unknown keys, with suggestions
    {"unknown_key.chain.json",
     {"@bad/unknown_key.chain.json:3:3: error: unknown key 'efects' in chain; did you mean "
      "'effects'?",
      "@bad/unknown_key.chain.json:5:24: error: unknown key 'parms' in chain entry; did you mean "
      "'params'?"}},
    // an unknown parameter, with a suggestion; wrong value types
    {"unknown_param.chain.json",
     {"@bad/unknown_param.chain.json:3:35: error: effect 'glow' has no parameter 'treshold'; did "
      "you mean 'threshold'?",
      "@bad/unknown_param.chain.json:3:61: error: expected a number for 'sigma', got a string "
      "(\"wide\")",
      "@bad/unknown_param.chain.json:3:77: error: expected an array of 3 numbers for 'tint', got "
      "an array"}},
    // a #version line in a shader
    {"version_line.chain.json",
     {"@bad/version_line/a.glsl:1:1: error: remove the #version line: the engine injects '#version "
      "450 core'"}},
    // wrong types everywhere, an entry without effect
    {"wrong_types.chain.json",
     {"@bad/wrong_types.chain.json:2:18: error: expected an array of strings for 'effect_path', "
      "got a string (\"../fixtures/effects\")",
      "@bad/wrong_types.chain.json:3:20: error: unknown output format 'rgb8'; did you mean "
      "'rgba8'?",
      "@bad/wrong_types.chain.json:5:35: error: expected a boolean for 'enabled', got a string "
      "(\"yes\")",
      "@bad/wrong_types.chain.json:5:52: error: expected an object for 'params', got an array",
      "@bad/wrong_types.chain.json:6:5: error: chain entry is missing required key 'effect'",
      "@bad/wrong_types.chain.json:7:5: error: expected an object for 'effects[2]', got a string "
      "(\"tonemap\")"}},
};

}  // namespace

TEST_CASE("bad files: every bad effect fails with exactly its errors") {
  for (const Bad& b : kBadEffects) {
    const std::string file = b.file;
    CAPTURE(file);
    auto r = loadEffectFile(bad(std::string(b.file) + "/effect.json"), b.file);
    CHECK(errorStrings(r) == at(b.errors));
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
    CHECK(errorStrings(r) == at(b.errors));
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
  for (const std::string& n : kExpandOnly) listed.insert(n);
  CHECK(kBadEffects.size() + kBadChains.size() + 1 >= 15);
  for (const auto& entry : fs::directory_iterator(bad(""))) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".cube") continue;  // the .cube parser's own bad files
    CAPTURE(name);
    CHECK(listed.count(name) == 1);
  }
}
