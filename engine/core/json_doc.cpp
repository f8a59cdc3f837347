#include "engine/core/json_doc.h"

#include <optional>

#include "engine/core/error_ids.h"
#include "engine/core/file_read.h"
#include "engine/core/json_build.h"
#include "engine/core/json_scan.h"
#include "engine/core/limits.h"

namespace fx::json {

struct DocumentData {
  std::string file;
  std::string text;
  detail::Built built;
  std::optional<LineIndex> lines;  // views `text`, so built once text is final

  SourceLoc locOf(uint32_t entry, bool key) const {
    const detail::Entry& e = built.entries[entry];
    return lines->at(key ? e.key : e.value, file);
  }
};

Node::Node(std::shared_ptr<const DocumentData> doc, const Value* value, uint32_t entry,
           std::string key, std::string label)
    : doc_(std::move(doc)),
      value_(value),
      entry_(entry),
      key_(std::move(key)),
      label_(std::move(label)) {}

SourceLoc Node::loc() const { return doc_->locOf(entry_, false); }
SourceLoc Node::keyLoc() const { return doc_->locOf(entry_, true); }
std::string Node::label() const { return label_; }

uint32_t Node::childEntry(size_t index) const {
  return doc_->built.entries[entry_].children + uint32_t(index);
}

namespace {

// Extends `path` (the pointer of `v`) to the pointer of `target` inside `v`; false if not there.
bool pointerTo(const Value& v, const Value* target, std::string& path) {
  if (&v == target) return true;
  const std::string here = path;
  if (v.is_object()) {
    for (const auto& [key, child] : v.get_ref<const Value::object_t&>()) {
      path = pointerAppend(here, key);
      if (pointerTo(child, target, path)) return true;
    }
  } else if (v.is_array()) {
    for (size_t i = 0; i < v.size(); ++i) {
      path = pointerAppend(here, i);
      if (pointerTo(v[i], target, path)) return true;
    }
  }
  path = here;
  return false;
}

}  // namespace

std::string Node::pointer() const {
  std::string path;
  return pointerTo(doc_->built.root, value_, path) ? path : std::string();
}

std::optional<Node> Node::find(std::string_view key) const {
  if (!value_->is_object()) return std::nullopt;
  const auto& members = value_->get_ref<const Value::object_t&>();
  const auto it = members.find(key);
  if (it == members.end()) return std::nullopt;
  return Node(doc_, &it->second, childEntry(size_t(it - members.begin())), std::string(key),
              std::string(key));
}

Node Node::at(size_t index) const {
  return Node(doc_, &(*value_)[index], childEntry(index), std::string(),
              label_ + "[" + std::to_string(index) + "]");
}

std::vector<Node> Node::children() const {
  std::vector<Node> out;
  if (value_->is_array()) {
    out.reserve(value_->size());
    for (size_t i = 0; i < value_->size(); ++i) out.push_back(at(i));
  } else if (value_->is_object()) {
    const auto& members = value_->get_ref<const Value::object_t&>();
    out.reserve(members.size());
    size_t i = 0;
    for (const auto& [key, value] : members)
      out.push_back(Node(doc_, &value, childEntry(i++), key, key));
  }
  return out;
}

Result<Document> Document::parse(std::string text, std::string file) {
  // Limits first, so no value is built too deep or too large, and a NUL (where nlohmann would
  // stop reading) cannot hide the rest of the file.
  if (Status s = precheckText(text, file); !s) return s.errors();
  auto data = std::make_shared<DocumentData>();
  data->file = std::move(file);
  data->text = std::move(text);
  if (Status s = detail::build(data->text, data->file, &data->built); !s) return s.errors();
  data->lines.emplace(data->text);
  return Document(std::move(data));
}

Result<Document> Document::load(const std::string& path) {
  Result<std::string> text = readTextFile(path);
  if (!text) return text.errors();
  return parse(std::move(text).value(), path);
}

Node Document::root() const {
  return Node(data_, &data_->built.root, data_->built.rootEntry, "", "");
}
const std::string& Document::file() const { return data_->file; }
const std::string& Document::text() const { return data_->text; }
SourceLoc Document::loc(const std::string& pointer) const {
  std::optional<Node> node = root();
  // Each "/token" of the RFC 6901 pointer, unescaped ("~1" is '/', "~0" is '~'), is a key of an
  // object or the decimal index of an array element.
  for (size_t p = 0; node && p < pointer.size();) {
    if (pointer[p] != '/') return SourceLoc{data_->file};
    const size_t end = std::min(pointer.find('/', p + 1), pointer.size());
    std::string token;
    for (size_t i = p + 1; i < end; ++i) {
      if (pointer[i] == '~' && i + 1 < end && (pointer[i + 1] == '0' || pointer[i + 1] == '1'))
        token += pointer[++i] == '0' ? '~' : '/';
      else
        token += pointer[i];
    }
    p = end;
    if (node->isArray()) {
      const bool digits = !token.empty() && token.size() < 10 &&
                          token.find_first_not_of("0123456789") == std::string::npos;
      if (!digits || std::stoul(token) >= node->size()) return SourceLoc{data_->file};
      node = node->at(std::stoul(token));
    } else {
      node = node->find(token);
    }
  }
  return node ? node->loc() : SourceLoc{data_->file};
}

Result<std::string> readTextFile(const std::string& path) {
  return readRegularFile(path, limits::kTextFileBytes, "file");
}

}  // namespace fx::json
