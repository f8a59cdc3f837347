#include "engine/effect/glsl_source.h"

#include <filesystem>
#include <regex>
#include <sstream>
#include <vector>

#include "engine/core/error_ids.h"
#include "engine/core/json_doc.h"

namespace fx::effect {
namespace {

namespace fs = std::filesystem;

struct Loader {
  ShaderSource out;
  std::vector<std::string> stack;  // files being included, for cycle detection

  int fileIndex(const std::string& path) {
    for (size_t k = 0; k < out.files.size(); ++k)
      if (out.files[k] == path) return int(k);
    out.files.push_back(path);
    return int(out.files.size()) - 1;
  }

  Status load(const std::string& path, const SourceLoc& includedAt) {
    for (size_t k = 0; k < stack.size(); ++k)
      if (stack[k] == path) {
        // Name the whole loop, relative to its first file: "x.glsl -> y.glsl -> x.glsl".
        const fs::path base = fs::path(path).parent_path();
        std::string loop;
        for (size_t j = k; j < stack.size(); ++j)
          loop += fs::path(stack[j]).lexically_relative(base).generic_string() + " -> ";
        loop += fs::path(path).filename().generic_string();
        return makeError(ErrorId::glsl_include_cycle, includedAt, "#include cycle: " + loop);
      }
    auto text = json::readTextFile(path);
    if (!text) {
      if (includedAt.file.empty()) return text.errors();
      return makeError(ErrorId::glsl_include_missing, includedAt,
                       "cannot open included file '" + path + "'");
    }
    const int index = fileIndex(path);
    stack.push_back(path);
    out.text += lineDirective(1, index);
    std::istringstream in(text.value());
    int line = 1;
    for (std::string l; std::getline(in, l); ++line) {
      if (!l.empty() && l.back() == '\r') l.pop_back();
      const size_t first = l.find_first_not_of(" \t");
      if (first != std::string::npos && l.compare(first, 8, "#include") == 0) {
        const SourceLoc at{path, line, int(first) + 1};
        const size_t q1 = l.find('"', first + 8);
        const size_t q2 = q1 == std::string::npos ? q1 : l.find('"', q1 + 1);
        if (q2 == std::string::npos)
          return makeError(ErrorId::glsl_include_syntax, at, "expected #include \"file.glsl\"");
        const std::string rel = l.substr(q1 + 1, q2 - q1 - 1);
        const std::string target =
            (fs::path(path).parent_path() / rel).lexically_normal().generic_string();
        if (Status st = load(target, at); !st) return st;
        out.text += lineDirective(line + 1, index);
      } else if (first != std::string::npos && l.compare(first, 8, "#version") == 0) {
        return makeError(ErrorId::glsl_version_line, {path, line, int(first) + 1},
                         "remove the #version line: the engine injects '#version 450 core'");
      } else {
        out.text += l;
        out.text += '\n';
      }
    }
    stack.pop_back();
    return Ok{};
  }
};

}  // namespace

std::string lineDirective(int line, int file) {
  return "#line " + std::to_string(file * kLineStride + line) + " " + std::to_string(file) + "\n";
}

Result<ShaderSource> loadGlsl(const std::string& path) {
  Loader loader;
  loader.out.files.push_back(kPreludeName);
  if (Status st = loader.load(fs::path(path).lexically_normal().generic_string(), {}); !st)
    return st.errors();
  return std::move(loader.out);
}

Errors mapCompileLog(const std::string& log, const ShaderSource& source,
                     const SourceLoc& fallback) {
  // Mesa: "1:12(5): error: msg"; NVIDIA: "1(12) : error C1008: msg".
  static const std::regex mesa(R"(^\s*(\d+):(\d+)\((\d+)\):\s*(error|warning):\s*(.*)$)");
  static const std::regex nvidia(R"(^\s*(\d+)\((\d+)\)\s*:\s*(error|warning)\s*\w*:\s*(.*)$)");
  Errors errors;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    // ECMAScript's '.' and '$' stop at '\r', so a CRLF log would match neither form.
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::smatch m;
    int file = -1, ln = 0, col = 0;
    std::string severity, message;
    if (std::regex_match(line, m, mesa)) {
      file = std::stoi(m[1]);
      ln = std::stoi(m[2]);
      col = std::stoi(m[3]);
      severity = m[4];
      message = m[5];
    } else if (std::regex_match(line, m, nvidia)) {
      file = std::stoi(m[1]);
      ln = std::stoi(m[2]);
      severity = m[3];
      message = m[4];
    } else {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      // Keep unparsed lines (warnings/errors in other formats) so nothing is lost.
      if (line.find("error") == std::string::npos) continue;
      errors.push_back(makeError(ErrorId::glsl_compile, fallback, line));
      continue;
    }
    if (severity == "warning") continue;
    if (ln >= kLineStride) {  // the file is in the line (see glsl_source.h)
      file = ln / kLineStride;
      ln %= kLineStride;
    }
    SourceLoc loc = fallback;
    if (file >= 0 && size_t(file) < source.files.size())
      loc = {source.files[size_t(file)], ln, col};
    errors.push_back(makeError(ErrorId::glsl_compile, loc, message));
  }
  if (errors.empty() && !log.empty())
    errors.push_back(makeError(ErrorId::glsl_compile, fallback, log));
  return errors;
}

}  // namespace fx::effect
