// The GLSL of a fused pass (chain_fuse.h). Each member's source is pasted in its own section,
// where macros rename what it defines at the top level of its own file (effect() included) and
// the uniforms and samplers it declares, to fx_m<k>_NAME. A follower's input sampler becomes
// fx_fused_in, for which fx_fetch and fx_sample return the value the member before it computed.
// Files a member includes are pasted once, by the first member that includes them, and are not
// renamed: they hold shared helpers (effects/common), guarded or not.
#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "engine/effect/chain_fuse.h"
#include "engine/effect/glsl_source.h"

namespace fx::effect {
namespace {

const char* kFusedPrelude = R"(struct fx_fused_t { int unused; };
fx_fused_t fx_fused_in;
vec4 fx_fused_value;
vec4 fx_fetch(fx_fused_t s, ivec2 p) { return fx_fused_value; }
vec4 fx_sample(fx_fused_t s, vec2 uv) { return fx_fused_value; }
vec4 fx_sample_lod(fx_fused_t s, vec2 uv, float lod) { return fx_fused_value; }
)";

bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// "#line N S": the source string S, or -1 for any other line.
int lineFile(const std::string& line) {
  if (line.compare(0, 6, "#line ") != 0) return -1;
  const size_t space = line.find(' ', 6);
  return space == std::string::npos ? -1 : std::atoi(line.c_str() + space + 1);
}

// Names the member's own file defines at the top level: functions, constants and structs, the
// identifier before the first '(', '=', '[' or ';' of each top-level statement (after `struct`,
// the one that follows it). Comments, preprocessor lines and included files are skipped.
std::set<std::string> topLevelNames(const std::string& text, int ownFile) {
  std::set<std::string> names;
  int depth = 0, paren = 0, file = -1;
  bool inComment = false, named = false, afterStruct = false;
  std::string last;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (int f = lineFile(line); f >= 0) file = f;
    const size_t first = line.find_first_not_of(" \t");
    if (file != ownFile || (first != std::string::npos && line[first] == '#' && !inComment))
      continue;
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (inComment) {
        if (c == '*' && i + 1 < line.size() && line[i + 1] == '/') inComment = false, ++i;
        continue;
      }
      if (c == '/' && i + 1 < line.size() && line[i + 1] == '/') break;
      if (c == '/' && i + 1 < line.size() && line[i + 1] == '*') {
        inComment = true;
        ++i;
        continue;
      }
      if (identStart(c)) {
        size_t j = i;
        while (j < line.size() && identChar(line[j])) ++j;
        last = line.substr(i, j - i);
        if (depth == 0 && afterStruct && !named) names.insert(last), named = true;
        if (depth == 0 && last == "struct") afterStruct = true;
        i = j - 1;
        continue;
      }
      if (depth == 0 && paren == 0 && !named && !last.empty() &&
          (c == '(' || c == '=' || c == '[' || c == ';')) {
        names.insert(last);
        named = true;
      }
      if (c == '(') ++paren;
      if (c == ')') --paren;
      if (c == '{') ++depth;
      if (c == '}' && --depth == 0 && !afterStruct) named = false, last.clear();
      if (c == ';' && depth == 0) named = false, afterStruct = false, last.clear();
    }
  }
  names.erase("");
  return names;
}

// Appends `src`, its #line directives renumbered into `files`, leaving out the files an earlier
// member already pasted (its own file is always pasted: an effect can follow itself).
void pasteSource(const ShaderSource& src, std::vector<std::string>& files, std::string& out,
                 std::set<std::string>& pasted) {
  std::map<std::string, bool> skipped;  // per file of this member, decided where it first shows
  bool skip = false;
  size_t start = 0;
  while (start < src.text.size()) {
    size_t end = src.text.find('\n', start);
    if (end == std::string::npos) end = src.text.size();
    const std::string line = src.text.substr(start, end - start);
    start = end + 1;
    if (int f = lineFile(line); f >= 0 && size_t(f) < src.files.size()) {
      const std::string& path = src.files[size_t(f)];
      skip = skipped.emplace(path, !skipped.empty() && pasted.count(path)).first->second;
      auto it = std::find(files.begin(), files.end(), path);
      const int index = int(it - files.begin());
      if (it == files.end()) files.push_back(path);
      const int lineNo = std::atoi(line.c_str() + 6);
      if (!skip) out += lineDirective(lineNo, index);
      continue;
    }
    if (!skip) out += line + "\n";
  }
  for (const auto& entry : skipped) pasted.insert(entry.first);
}

std::string prefix(size_t k) { return "fx_m" + std::to_string(k) + "_"; }

// The macro name of a "#define NAME VALUE" line.
std::string definedName(const std::string& line) {
  const size_t a = line.find_first_not_of(" \t", 7);
  size_t b = a;
  while (b < line.size() && identChar(line[b])) ++b;
  return a == std::string::npos ? "" : line.substr(a, b - a);
}

}  // namespace

PassProgram fusedProgram(const std::vector<const PassProgram*>& members,
                         const std::vector<std::string>& inputs) {
  const PassProgram& head = *members.front();
  PassProgram fused = head;
  fused.pass.clear();
  fused.samplers.clear();
  fused.uniforms.clear();
  fused.defines.clear();
  fused.enumConstants.clear();
  fused.output = members.back()->output;
  fused.format = members.back()->format;
  fused.source.files = {kPreludeName};
  if (fused.tile) {
    fused.tile->sampler = prefix(0) + fused.tile->sampler;
    fused.tile->radiusUniform = prefix(0) + fused.tile->radiusUniform;
  }
  std::string text = lineDirective(1, 0) + kFusedPrelude;
  std::set<std::string> pasted;
  for (size_t k = 0; k < members.size(); ++k) {
    const PassProgram& m = *members[k];
    fused.pass += (k ? "+" : "") + m.pass;
    std::vector<std::string> undefine;
    auto define = [&](const std::string& name, const std::string& value) {
      text += "#define " + name + " " + value + "\n";
      undefine.push_back(name);
    };
    for (const auto& [name, value] : m.defines) define(name, value);
    for (const std::string& line : m.enumConstants) {
      text += line + "\n";
      undefine.push_back(definedName(line));
    }
    for (const UniformValue& u : m.uniforms) {
      define(u.name, prefix(k) + u.name);
      fused.uniforms.push_back(u);
      fused.uniforms.back().name = prefix(k) + u.name;
    }
    for (const SamplerBinding& b : m.samplers) {
      if (k > 0 && b.sampler == inputs[k]) {
        define(b.sampler, "fx_fused_in");
        define(b.sampler + "_size", "vec4(fx_resolution, fx_texel)");
        continue;
      }
      for (const char* suffix : {"", "_size", "_domain_min", "_domain_max"})
        define(b.sampler + suffix, prefix(k) + b.sampler + suffix);
      fused.samplers.push_back(b);
      fused.samplers.back().sampler = prefix(k) + b.sampler;
    }
    if (k > 0) {
      define("fx_iteration", "0");
      define("fx_iterations", "1");
    }
    const int ownFile = m.source.text.empty() ? -1 : lineFile(m.source.text);
    for (const std::string& name : topLevelNames(m.source.text, ownFile))
      if (std::find(undefine.begin(), undefine.end(), name) == undefine.end())
        define(name, prefix(k) + name);
    pasteSource(m.source, fused.source.files, text, pasted);
    for (const std::string& name : undefine) text += "#undef " + name + "\n";
  }
  text += lineDirective(1, 0) + "vec4 effect(vec2 uv, ivec2 pixel) {\n";
  for (size_t k = 0; k < members.size(); ++k)
    text += "  fx_fused_value = " + prefix(k) + "effect(uv, pixel);\n";
  text += "  return fx_fused_value;\n}\n";
  fused.source.text = std::move(text);
  return fused;
}

}  // namespace fx::effect
