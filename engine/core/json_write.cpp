#include "engine/core/json_write.h"

#include <algorithm>

namespace fx::json {
namespace {

std::string scalar(const Value& v) {
  return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

bool allScalars(const Value& array) {
  return std::none_of(array.begin(), array.end(), [](const Value& e) { return e.is_structured(); });
}

void write(const Value& v, int depth, size_t column, int inlineWidth, std::string& out) {
  const std::string pad(size_t(depth + 1) * 2, ' '), closePad(size_t(depth) * 2, ' ');
  if (v.is_object()) {
    if (v.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    size_t i = 0;
    for (auto it = v.begin(); it != v.end(); ++it, ++i) {
      const std::string key = scalar(Value(it.key())) + ": ";
      out += pad + key;
      write(it.value(), depth + 1, pad.size() + key.size(), inlineWidth, out);
      out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out += closePad + "}";
  } else if (v.is_array()) {
    if (v.empty()) {
      out += "[]";
      return;
    }
    if (allScalars(v)) {
      std::string line = "[";
      for (size_t i = 0; i < v.size(); ++i) line += (i ? ", " : "") + scalar(v[i]);
      line += "]";
      if (column + line.size() + 1 <= size_t(inlineWidth)) {
        out += line;
        return;
      }
    }
    out += "[\n";
    for (size_t i = 0; i < v.size(); ++i) {
      out += pad;
      write(v[i], depth + 1, pad.size(), inlineWidth, out);
      out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out += closePad + "]";
  } else {
    out += scalar(v);
  }
}

}  // namespace

std::string dumpPretty(const Value& value, int inlineWidth) {
  std::string out;
  write(value, 0, 0, inlineWidth, out);
  out += "\n";
  return out;
}

}  // namespace fx::json
