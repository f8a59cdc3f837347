#include "engine/core/json_doc.h"

#include <optional>

#include "engine/core/error_ids.h"
#include "engine/core/file_read.h"
#include "engine/core/json_scan.h"
#include "engine/core/limits.h"

namespace fx::json {

struct DocumentData {
  std::string file;
  std::string text;
  Value root;
  LocationMap locs;
  std::optional<LineIndex> lines;  // views `text`, so built once text is final

  SourceLoc locOf(const std::string& pointer, bool key) const {
    const auto it = locs.find(pointer);
    if (it == locs.end()) return SourceLoc{file};
    return lines->at(key ? it->second.key : it->second.value, file);
  }
};

Node::Node(std::shared_ptr<const DocumentData> doc, const Value* value, std::string pointer,
           std::string key, std::string label)
    : doc_(std::move(doc)),
      value_(value),
      pointer_(std::move(pointer)),
      key_(std::move(key)),
      label_(std::move(label)) {}

SourceLoc Node::loc() const { return doc_->locOf(pointer_, false); }
SourceLoc Node::keyLoc() const { return doc_->locOf(pointer_, true); }
std::string Node::label() const { return label_; }

std::optional<Node> Node::find(std::string_view key) const {
  if (!value_->is_object()) return std::nullopt;
  const auto it = value_->find(std::string(key));
  if (it == value_->end()) return std::nullopt;
  return Node(doc_, &*it, pointerAppend(pointer_, key), std::string(key), std::string(key));
}

Node Node::at(size_t index) const {
  return Node(doc_, &(*value_)[index], pointerAppend(pointer_, index), std::string(),
              label_ + "[" + std::to_string(index) + "]");
}

std::vector<Node> Node::children() const {
  std::vector<Node> out;
  if (value_->is_array()) {
    for (size_t i = 0; i < value_->size(); ++i) out.push_back(at(i));
  } else if (value_->is_object()) {
    for (auto it = value_->begin(); it != value_->end(); ++it)
      out.push_back(Node(doc_, &it.value(), pointerAppend(pointer_, it.key()), it.key(), it.key()));
  }
  return out;
}

namespace {

// nlohmann reports a number too large for a double without a position; find it in the text.
Error numberOverflow(std::string_view text, const std::string& file, const std::string& what) {
  const size_t open = what.find('\''), close = what.rfind('\'');
  const std::string number =
      open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
  size_t offset = number.empty() ? std::string::npos : text.find(number);
  if (offset == std::string::npos) offset = 0;
  return makeError(ErrorId::json_number_range, LineIndex(text).at(offset, file),
                   "number " + number + " is out of range for a double");
}

}  // namespace

Result<Document> Document::parse(std::string text, std::string file) {
  // Limits first, so nlohmann never builds a value too deep or too large, and a NUL (where
  // nlohmann would stop reading) cannot hide the rest of the file.
  if (Status s = precheckText(text, file); !s) return s.errors();
  auto data = std::make_shared<DocumentData>();
  data->file = std::move(file);
  data->text = std::move(text);
  try {
    data->root = Value::parse(data->text);
  } catch (const nlohmann::json::parse_error& e) {
    return parseErrorAt(data->text, data->file, e.byte > 0 ? e.byte - 1 : 0, e.what());
  } catch (const nlohmann::json::exception& e) {
    return numberOverflow(data->text, data->file, e.what());
  }
  data->lines.emplace(data->text);
  const Status scanned = scanLocations(data->text, data->file, &data->locs);
  if (!scanned) return scanned.errors();
  return Document(std::move(data));
}

Result<Document> Document::load(const std::string& path) {
  Result<std::string> text = readTextFile(path);
  if (!text) return text.errors();
  return parse(std::move(text).value(), path);
}

Node Document::root() const { return Node(data_, &data_->root, "", "", ""); }
const std::string& Document::file() const { return data_->file; }
const std::string& Document::text() const { return data_->text; }
SourceLoc Document::loc(const std::string& pointer) const { return data_->locOf(pointer, false); }

Result<std::string> readTextFile(const std::string& path) {
  return readRegularFile(path, limits::kTextFileBytes, "file");
}

}  // namespace fx::json
