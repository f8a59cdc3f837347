// mapCompileLog (glsl_source.h): a driver's info log read line by line with a plain scanner
// (no std::regex, whose matcher recurses once per character of a long quoted identifier), each
// error placed at the user's file, line and column, follow-on errors folded and a hint added
// where the mistake is a common one.
#include <cctype>
#include <sstream>
#include <vector>

#include "engine/core/error_ids.h"
#include "engine/effect/glsl_source.h"

namespace fx::effect {
namespace {

// At most this many errors of one shader are listed; later ones are counted.
constexpr size_t kMaxListedErrors = 10;

struct Scanner {
  std::string_view s;
  size_t i = 0;

  void blanks() {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  }
  bool lit(std::string_view t) {
    if (s.substr(i, t.size()) != t) return false;
    i += t.size();
    return true;
  }
  // A decimal number, saturated far below LONG_MAX so that a hostile log cannot overflow it.
  bool number(long& v) {
    const size_t start = i;
    v = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      if (v < 1000000000L) v = v * 10 + (s[i] - '0');
      ++i;
    }
    return i > start;
  }
  std::string_view rest() const { return s.substr(i); }
};

struct LogLine {
  long line = 0, col = 0;
  bool rawColumn = false;  // a preprocessor column, which counts the user's text
  bool error = false;
  std::string message;
};

// After "S:L(C):" or "S(L) :": "error", "warning", "preprocessor error", "error C1008", then ':'.
bool severity(Scanner& sc, LogLine& out) {
  sc.blanks();
  if (sc.lit("preprocessor ")) out.rawColumn = true;
  if (sc.lit("error"))
    out.error = true;
  else if (!sc.lit("warning"))
    return false;
  while (sc.i < sc.s.size() && sc.s[sc.i] != ':') ++sc.i;  // an NVIDIA code such as " C1008"
  if (!sc.lit(":")) return false;
  sc.blanks();
  out.message = std::string(sc.rest());
  if (out.rawColumn) out.message = "preprocessor: " + out.message;
  return true;
}

// Mesa "S:L(C): error: msg", NVIDIA "S(L) : error C1008: msg", or "ERROR: S:L: msg".
bool parseLine(std::string_view text, LogLine& out) {
  Scanner sc{text};
  sc.blanks();
  long source = 0;
  out.error = sc.lit("ERROR: ");
  if (out.error || sc.lit("WARNING: ")) {
    if (!sc.number(source) || !sc.lit(":") || !sc.number(out.line) || !sc.lit(":")) return false;
    sc.blanks();
    out.message = std::string(sc.rest());
    return true;
  }
  if (!sc.number(source)) return false;
  if (sc.lit(":")) {
    if (!sc.number(out.line) || !sc.lit("(") || !sc.number(out.col) || !sc.lit("):")) return false;
    return severity(sc, out);
  }
  if (!sc.lit("(") || !sc.number(out.line) || !sc.lit(")")) return false;
  sc.blanks();
  return sc.lit(":") && severity(sc, out);
}

// The identifier a "not declared" message names: Mesa's "`x' undeclared", NVIDIA's "undefined
// variable \"x\"" or "'x' : undeclared identifier"; "" for other messages.
std::string undeclaredName(const std::string& m) {
  auto between = [&](size_t open, char close) {
    const size_t end = m.find(close, open + 1);
    return end == std::string::npos ? std::string() : m.substr(open + 1, end - open - 1);
  };
  if (m.size() > 2 && m[0] == '`' && m.find("' undeclared") != std::string::npos)
    return between(0, '\'');
  if (m.compare(0, 19, "undefined variable ") == 0 && m.size() > 20) return between(19, '"');
  if (!m.empty() && m[0] == '\'' && m.find("undeclared identifier") != std::string::npos)
    return between(0, '\'');
  return "";
}

// Whether `line` passes `name` to a texture read, as a sampler would be.
bool readsAsSampler(const std::string& line, const std::string& name) {
  for (const char* f : {"fx_fetch", "fx_sample_lod", "fx_sample", "texelFetch", "textureLod",
                        "textureSize", "textureGather", "texture"}) {
    for (size_t at = line.find(f); at != std::string::npos; at = line.find(f, at + 1)) {
      size_t i = at + std::string(f).size();
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i >= line.size() || line[i] != '(') continue;
      ++i;
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (line.compare(i, name.size(), name) == 0 &&
          (i + name.size() == line.size() ||
           !(std::isalnum(static_cast<unsigned char>(line[i + name.size()])) ||
             line[i + name.size()] == '_')))
        return true;
    }
  }
  return false;
}

// A hint for an undeclared name that the line reads as an image, or that is a sampler's _size.
std::string samplerHint(const std::string& message, const std::string& line) {
  std::string name = undeclaredName(message);
  if (name.empty()) return "";
  const bool size = name.size() > 5 && name.compare(name.size() - 5, 5, "_size") == 0;
  if (size) name.resize(name.size() - 5);
  if (!size && !readsAsSampler(line, name)) return "";
  return "; to read an image as '" + name +
         "', declare it in the pass's \"inputs\" in effect.json, for example \"inputs\": {\"" +
         name + "\": \"input\"}";
}

// The top file of the shader, for errors about the shader as a whole.
std::string topFile(const ShaderSource& source) {
  return source.files.size() > 1 ? source.files[1] : std::string();
}

bool missingEffect(const std::string& line) {
  return line.find("effect") != std::string::npos &&
         (line.find("unresolved") != std::string::npos ||
          line.find("undefined") != std::string::npos);
}

}  // namespace

Errors mapCompileLog(const std::string& log, const ShaderSource& source, const SourceLoc& fallback,
                     const MacroList& engineMacros) {
  Errors errors;
  std::vector<bool> located;  // whether errors[k] is at a line the log named
  size_t folded = 0;
  auto add = [&](Error e, bool atLine) {
    for (size_t k = 0; k < errors.size() && atLine; ++k)
      if (located[k] && errors[k].loc.file == e.loc.file && errors[k].loc.line == e.loc.line)
        return void(++folded);
    if (errors.size() >= kMaxListedErrors) return void(++folded);
    errors.push_back(std::move(e));
    located.push_back(atLine);
  };
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    LogLine parsed;
    if (!parseLine(line, parsed)) {
      if (line.find("error") == std::string::npos) continue;  // notes, blank lines
      if (missingEffect(line)) {
        add(makeError(ErrorId::glsl_no_effect, {topFile(source), 0, 0},
                      "the shader does not define the entry point 'vec4 effect(vec2 uv, ivec2 "
                      "pixel)' that a pass calls"),
            false);
        continue;
      }
      // Another form: kept, less its own "error: " so that it is not printed twice.
      size_t start = line.find_first_not_of(" \t");
      for (const char* prefix : {"error: ", "ERROR: "})
        if (line.compare(start, 7, prefix) == 0) start += 7;
      add(makeError(ErrorId::glsl_compile, fallback, line.substr(start)), false);
      continue;
    }
    if (!parsed.error) continue;
    std::string text;
    SourceLoc loc =
        userLocation(source, parsed.line, parsed.col, parsed.rawColumn, engineMacros, &text);
    if (loc.file.empty() && loc.line > 0) loc.file = kPreludeName;
    const bool atLine = !loc.file.empty();
    if (!atLine) loc = fallback;
    add(makeError(ErrorId::glsl_compile, loc, parsed.message + samplerHint(parsed.message, text)),
        atLine);
  }
  if (errors.empty() && !log.empty())
    errors.push_back(makeError(ErrorId::glsl_compile, fallback, log));
  if (folded && !errors.empty())
    errors.back().message += " (and " + std::to_string(folded) + " more error" +
                             (folded == 1 ? "" : "s") + " in this shader)";
  return errors;
}

}  // namespace fx::effect
