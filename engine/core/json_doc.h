// JSON documents that remember where every value came from.
//
//   auto doc = fx::json::Document::load("effects/bloom/effect.json");
//   if (!doc) return doc.errors();  // "file:3:7: error: unexpected '}'; expected a value"
//   if (auto passes = doc->root().find("passes")) ...  // passes->loc() is the '[' in the file
//
// Values are nlohmann::basic_json with an object type that keeps the file's key order and finds
// a key in constant time (json_object_map.h), so loading is linear in the file's size. Duplicate
// keys are an error at parse time. Typed getters and key checks that report at a value's location
// are in json_read.h.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/json_object_map.h"

namespace fx::json {

using Value = nlohmann::basic_json<IndexedMap>;

struct DocumentData;  // text, values and locations; shared by a Document and its Nodes

// One value of a Document plus its JSON pointer, so errors about it can name its file:line:col.
// Cheap to copy; keeps its document alive.
class Node {
 public:
  [[nodiscard]] const Value& value() const { return *value_; }
  // RFC 6901 pointer from the root, e.g. "/passes/3/reads/0"; "" for the root. Found by a walk
  // of the document, so it costs O(document): for tests and messages, never per value (nodes do
  // not carry it, which kept loading a 100,000-pass file from building a string per value).
  [[nodiscard]] std::string pointer() const;
  // Where the value starts: its first character ('{', '"', a digit, ...).
  [[nodiscard]] SourceLoc loc() const;
  // Where the member's key starts; the value's location for array elements and the root.
  [[nodiscard]] SourceLoc keyLoc() const;
  // The member's key, or "" for array elements and the root.
  [[nodiscard]] const std::string& key() const { return key_; }
  // Short readable name for messages: "name", "reads[0]", "size.scale"; "" for the root.
  [[nodiscard]] std::string label() const;

  [[nodiscard]] bool isObject() const { return value_->is_object(); }
  [[nodiscard]] bool isArray() const { return value_->is_array(); }
  [[nodiscard]] bool isString() const { return value_->is_string(); }
  [[nodiscard]] size_t size() const { return value_->size(); }

  // Object member by key; nullopt when absent or when this is not an object.
  [[nodiscard]] std::optional<Node> find(std::string_view key) const;
  // Array element; `index` must be < size() and this an array.
  [[nodiscard]] Node at(size_t index) const;
  // Array elements, or an object's members in file order (with key() set); empty otherwise.
  [[nodiscard]] std::vector<Node> children() const;

  // An error at the value, or at the member's key; the id comes from engine/core/error_ids.h.
  [[nodiscard]] Error error(ErrorId id, std::string message) const {
    return makeError(id, loc(), std::move(message));
  }
  [[nodiscard]] Error keyError(ErrorId id, std::string message) const {
    return makeError(id, keyLoc(), std::move(message));
  }

 private:
  friend class Document;
  Node(std::shared_ptr<const DocumentData> doc, const Value* value, uint32_t entry, std::string key,
       std::string label);
  // The entry (json_build.h) of this node's child `index`.
  [[nodiscard]] uint32_t childEntry(size_t index) const;

  std::shared_ptr<const DocumentData> doc_;
  const Value* value_ = nullptr;
  uint32_t entry_ = 0;  // where the value is in the text
  std::string key_;
  std::string label_;
};

class Document {
 public:
  // Parses `text`; `file` is only used in locations. Syntax errors are reported at the line:col of
  // the offending token with nlohmann's message made readable; duplicate keys are errors too.
  [[nodiscard]] static Result<Document> parse(std::string text, std::string file);
  // Reads and parses a file. A missing or unreadable file is an error at `path`.
  [[nodiscard]] static Result<Document> load(const std::string& path);

  [[nodiscard]] Node root() const;
  [[nodiscard]] const std::string& file() const;
  [[nodiscard]] const std::string& text() const;
  // Location of the value at `pointer`, or just the file when there is no such value.
  [[nodiscard]] SourceLoc loc(const std::string& pointer) const;

 private:
  explicit Document(std::shared_ptr<const DocumentData> data) : data_(std::move(data)) {}
  std::shared_ptr<const DocumentData> data_;
};

// Reads a whole file. Errors carry the path and the OS's reason.
[[nodiscard]] Result<std::string> readTextFile(const std::string& path);

// The readable form of a parse failure at `offset` (nlohmann's `e.byte` - 1) in `text`:
// the location of the offending token and a message without nlohmann's prefix. Exposed for tests.
[[nodiscard]] Error parseErrorAt(std::string_view text, const std::string& file, size_t offset,
                                 const std::string& nlohmannWhat);

}  // namespace fx::json
