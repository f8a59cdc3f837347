#include "engine/effect/glsl_source.h"

#include <filesystem>
#include <map>
#include <sstream>
#include <system_error>
#include <vector>

#include "engine/core/error_ids.h"
#include "engine/core/json_doc.h"

namespace fx::effect {
namespace {

namespace fs = std::filesystem;

// Whether `path` lies inside `root` once both are made absolute with symbolic links resolved,
// so that neither "../.." nor a link can reach outside.
bool inside(const fs::path& path, const std::string& root) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  const fs::path r = fs::weakly_canonical(fs::absolute(root, ec), ec);
  if (ec) return false;
  auto pi = p.begin();
  for (auto ri = r.begin(); ri != r.end(); ++ri, ++pi) {
    if (ri->empty()) continue;  // the trailing "" of a root written with a final '/'
    if (pi == p.end() || *pi != *ri) return false;
  }
  return true;
}

struct Loader {
  const std::vector<std::string>& roots;
  ShaderSource out;
  std::vector<std::string> stack;  // files being included, for cycle detection
  std::map<std::string, Result<std::string>> texts;

  int fileIndex(const std::string& path) {
    for (size_t k = 0; k < out.files.size(); ++k)
      if (out.files[k] == path) return int(k);
    out.files.push_back(path);
    return int(out.files.size()) - 1;
  }

  // Where the error about `path` goes: at the #include, or (top file) at no line, which the
  // caller replaces with the "shader" value.
  Error fileError(ErrorId id, const SourceLoc& includedAt, const std::string& path,
                  const std::string& what) {
    const SourceLoc at = includedAt.file.empty() ? SourceLoc{path, 0, 0} : includedAt;
    return makeError(
        id, at, (includedAt.file.empty() ? "shader '" : "included file '") + path + "' " + what);
  }

  // The checks made before a file is read: where it is, what it is and how large.
  Status checkFile(const std::string& path, const SourceLoc& includedAt) {
    if (!roots.empty()) {
      bool ok = false;
      for (const std::string& root : roots) ok = ok || inside(path, root);
      if (!ok) {
        std::string list;
        for (const std::string& root : roots) list += (list.empty() ? "'" : ", '") + root + "'";
        return fileError(ErrorId::glsl_path_outside, includedAt, path,
                         "is outside the folders shaders may come from (" + list + ")");
      }
    }
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) {
      if (includedAt.file.empty()) return json::readTextFile(path).errors();
      return makeError(ErrorId::glsl_include_missing, includedAt,
                       "cannot open included file '" + path + "'");
    }
    if (!fs::is_regular_file(status))
      return fileError(ErrorId::glsl_not_a_file, includedAt, path, "is not a regular file");
    const uintmax_t size = fs::file_size(path, ec);
    if (ec) return fileError(ErrorId::file_unreadable, includedAt, path, "cannot be read");
    if (size > kMaxGlslFileBytes)
      return fileError(ErrorId::glsl_file_too_large, includedAt, path,
                       "has " + std::to_string(size) + " bytes, above the limit of " +
                           std::to_string(kMaxGlslFileBytes) + " for one GLSL file");
    return Ok{};
  }

  Status cycle(const std::string& path, const SourceLoc& includedAt) const {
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
    return Ok{};
  }

  Status include(const std::string& path, const std::string& l, size_t first, int line) {
    const SourceLoc at{path, line, int(first) + 1};
    const size_t q1 = l.find('"', first + 8);
    const size_t q2 = q1 == std::string::npos ? q1 : l.find('"', q1 + 1);
    if (q2 == std::string::npos)
      return makeError(ErrorId::glsl_include_syntax, at, "expected #include \"file.glsl\"");
    if (stack.size() > size_t(kMaxIncludeDepth))
      return makeError(
          ErrorId::glsl_include_too_deep, at,
          "#include files nest deeper than " + std::to_string(kMaxIncludeDepth) + " levels");
    const std::string rel = l.substr(q1 + 1, q2 - q1 - 1);
    return load((fs::path(path).parent_path() / rel).lexically_normal().generic_string(), at);
  }

  Status load(const std::string& path, const SourceLoc& includedAt) {
    if (Status st = cycle(path, includedAt); !st) return st;
    // Each file is checked and read once, however often it is pasted.
    auto cached = texts.find(path);
    if (cached == texts.end()) {
      if (Status st = checkFile(path, includedAt); !st) return st;
      cached = texts.emplace(path, json::readTextFile(path)).first;
    }
    const Result<std::string>& text = cached->second;
    if (text && out.text.size() + text.value().size() > kMaxGlslExpandedBytes)
      return fileError(ErrorId::glsl_expanded_too_large, includedAt, path,
                       "would make the shader's expanded source larger than " +
                           std::to_string(kMaxGlslExpandedBytes) +
                           " bytes (a file included twice is pasted twice)");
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
      const bool directive = first != std::string::npos && l[first] == '#';
      if (directive && l.compare(first, 8, "#include") == 0) {
        if (Status st = include(path, l, first, line); !st) return st;
        out.text += lineDirective(line + 1, index);
      } else if (directive && l.compare(first, 8, "#version") == 0) {
        return makeError(ErrorId::glsl_version_line, {path, line, int(first) + 1},
                         "remove the #version line: the engine injects '#version 450 core'");
      } else if (directive && l.compare(first, 5, "#line") == 0) {
        return makeError(ErrorId::glsl_line_directive, {path, line, int(first) + 1},
                         "remove the #line directive: the engine numbers lines itself, so that "
                         "errors point at this file");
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
  return "#line " + std::to_string(line) + " " + std::to_string(file) + "\n";
}

Result<ShaderSource> loadGlsl(const std::string& path, const std::vector<std::string>& roots) {
  Loader loader{roots, {}, {}, {}};
  loader.out.files.push_back(kPreludeName);
  if (Status st = loader.load(fs::path(path).lexically_normal().generic_string(), {}); !st)
    return st.errors();
  return std::move(loader.out);
}

}  // namespace fx::effect
