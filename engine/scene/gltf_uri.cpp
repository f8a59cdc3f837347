// URI confinement: a glTF may only name files inside its own folder. resolveUri gives the
// precheck a readable reason; confinedFs makes tinygltf itself unable to open anything else
// (its default callbacks also try "./uri" and run paths through wordexp).
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "engine/scene/gltf_internal.h"

namespace fx::scene::detail {

namespace fs = std::filesystem;

namespace {

// tinygltf's dlib::urldecode, reproduced so we check exactly the name it will open: '+' is a
// space, "%XX" a byte (bad hex digits count as 0).
int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return 0;
}

std::string urlDecode(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out += ' ';
    } else if (s[i] == '%' && s.size() > i + 2) {
      out += char(hexValue(s[i + 1]) << 4 | hexValue(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// RFC 3986 scheme: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":".
std::string schemeOf(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return "";
  for (size_t i = 1; i < s.size(); ++i) {
    const char c = s[i];
    if (c == ':') return s.substr(0, i + 1);
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') return "";
  }
  return "";
}

bool isPrefix(const fs::path& root, const fs::path& p) {
  auto r = root.begin();
  auto q = p.begin();
  for (; r != root.end(); ++r, ++q) {
    if (r->empty()) continue;  // a trailing separator
    if (q == p.end() || *r != *q) return false;
  }
  return true;
}

bool fileExists(const std::string& path, void* userData) {
  const std::string& root = *static_cast<const std::string*>(userData);
  std::error_code ec;
  return insideRoot(root, path) && fs::is_regular_file(path, ec);
}

std::string expandNothing(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* userData) {
  const std::string& root = *static_cast<const std::string*>(userData);
  auto refuse = [err](const char* why) {
    if (err) *err += why;
    return false;
  };
  std::error_code ec;
  if (!insideRoot(root, path) || !fs::is_regular_file(path, ec))
    return refuse("refused: not a file inside the asset's folder");
  const auto size = fs::file_size(path, ec);
  if (ec || size > kMaxBufferBytes) return refuse("file is too large or unreadable");
  std::ifstream in(path, std::ios::binary);
  if (!in) return refuse("cannot open file");
  out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

bool writeNothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the scene loader never writes files";
  return false;
}

}  // namespace

bool insideRoot(const std::string& root, const std::string& path) {
  std::error_code ec;
  // weakly_canonical resolves symlinks and ".." in the existing part of the path, so a link
  // inside the folder that points out of it is caught too.
  const fs::path real = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  return isPrefix(fs::path(root), real);
}

UriTarget resolveUri(const std::string& root, const std::string& uri) {
  if (uri.rfind("data:", 0) == 0) return {};
  const std::string decoded = urlDecode(uri);
  if (decoded.empty()) return {"", "is empty"};
  if (decoded.find('\0') != std::string::npos) return {"", "contains a NUL byte"};
  std::string scheme = schemeOf(uri);
  if (scheme.empty()) scheme = schemeOf(decoded);
  if (!scheme.empty())
    return {"", "uses the scheme '" + scheme + "'; only relative paths and data: URIs are allowed"};
  if (decoded[0] == '/' || decoded[0] == '\\')
    return {"", "is an absolute path; URIs must be relative to the asset's folder"};
  const fs::path target = (fs::path(root) / decoded).lexically_normal();
  if (!isPrefix(fs::path(root), target) || !insideRoot(root, target.string()))
    return {"", "leaves the asset's folder"};
  return {target.string(), ""};
}

tinygltf::FsCallbacks confinedFs(const std::string* root) {
  tinygltf::FsCallbacks cb{};
  cb.FileExists = &fileExists;
  cb.ExpandFilePath = &expandNothing;
  cb.ReadWholeFile = &readWholeFile;
  cb.WriteWholeFile = &writeNothing;
  cb.user_data = const_cast<std::string*>(root);
  return cb;
}

}  // namespace fx::scene::detail
