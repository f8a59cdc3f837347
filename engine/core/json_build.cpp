#include "engine/core/json_build.h"

#include <deque>
#include <optional>

#include "engine/core/error_ids.h"
#include "engine/core/error_text.h"
#include "engine/core/json_scan.h"
#include "engine/core/limits.h"

namespace fx::json::detail {
namespace {

// nlohmann's exception id for a number that does not fit a double ("number overflow").
constexpr int kNumberOverflow = 406;

// The SAX handler; the cursor (json_scan.h) gives each value's offset.
class Builder {
 public:
  using string_t = Value::string_t;

  Builder(std::string_view text, const std::string& file, Built* out)
      : text_(text), file_(file), out_(out), cursor_(text) {
    levels_.resize(1);
  }

  bool null() { return scalar(nullptr); }
  bool boolean(bool b) { return scalar(b); }
  bool number_integer(Value::number_integer_t n) { return scalar(n); }
  bool number_unsigned(Value::number_unsigned_t n) { return scalar(n); }
  bool number_float(Value::number_float_t n, const string_t& /*text*/) { return scalar(n); }
  bool string(string_t& s) {
    if (!insert(std::move(s))) return false;
    cursor_.skipString();
    return true;
  }
  bool binary(Value::binary_t& /*bytes*/) { return false; }  // JSON text has no binary values
  bool start_object(size_t /*elements*/) { return open(Value::value_t::object); }
  bool start_array(size_t /*elements*/) { return open(Value::value_t::array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(string_t& k) {
    keyOffset_ = uint32_t(cursor_.next());
    cursor_.skipString();
    auto& members = stack_.back()->get_ref<Value::object_t&>();
    if (const auto it = members.find(k); it != members.end()) {
      duplicate(size_t(it - members.begin()), k);
      member_ = &discarded_.emplace_back();  // the parse goes on, to report every duplicate
      return errors_.size() <= limits::kErrorsShown;
    }
    member_ = &members.emplace(std::move(k)).first->second;
    return true;
  }

  bool parse_error(size_t position, const std::string& token,
                   const nlohmann::detail::exception& e) {
    if (e.id == kNumberOverflow) {
      // The cursor is at the number: its event never came.
      syntax_ = makeError(ErrorId::json_number_range, lines().at(cursor_.next(), file_),
                          "number " + token + " is out of range for a double");
    } else {
      syntax_ = parseErrorAt(text_, file_, position > 0 ? position - 1 : 0, e.what());
    }
    return false;
  }

  Status finish(bool parsed) {
    if (syntax_) return *syntax_;
    if (!errors_.empty()) return errors_;
    if (!parsed || levels_[0].size() != 1) {  // unreachable: nlohmann reports why it stopped
      return makeError(ErrorId::json_syntax, SourceLoc{file_, 1, 1}, "JSON text did not parse");
    }
    out_->rootEntry = uint32_t(out_->entries.size());
    out_->entries.push_back(levels_[0][0]);
    return Ok{};
  }

 private:
  const LineIndex& lines() {
    if (!lines_) lines_.emplace(text_);
    return *lines_;
  }

  // Puts `v` where the parser is (the root, the open array's next element, or the member whose
  // key came last), records its offsets and returns it; nullptr (with an error) when too deep.
  template <class V>
  Value* insert(V&& v) {
    const size_t pos = cursor_.next();
    const size_t depth = stack_.size();
    if (depth > size_t(kMaxDepth)) {
      errors_.push_back(
          makeError(ErrorId::json_too_deep, lines().at(pos, file_),
                    "JSON nesting is deeper than " + std::to_string(kMaxDepth) + " levels"));
      return nullptr;
    }
    const bool inArray = depth == 0 || stack_.back()->is_array();
    levels_[depth].push_back(Entry{uint32_t(pos), inArray ? uint32_t(pos) : keyOffset_, 0});
    if (depth == 0) {
      out_->root = Value(std::forward<V>(v));
      return &out_->root;
    }
    if (inArray) {
      auto& elements = stack_.back()->get_ref<Value::array_t&>();
      elements.emplace_back(std::forward<V>(v));
      return &elements.back();
    }
    *member_ = Value(std::forward<V>(v));
    return member_;
  }

  template <class V>
  bool scalar(V v) {
    if (!insert(v)) return false;
    cursor_.skipScalar();
    return true;
  }

  bool open(Value::value_t type) {
    Value* v = insert(Value(type));
    if (!v) return false;
    cursor_.skipBracket();  // '{' or '['
    stack_.push_back(v);
    if (levels_.size() <= stack_.size()) {
      levels_.resize(stack_.size() + 1);
      duplicates_.resize(stack_.size() + 1);
    }
    levels_[stack_.size()].clear();
    duplicates_[stack_.size()].clear();
    return true;
  }

  // The container's children entries become one block, which its own entry points at.
  bool close() {
    cursor_.close();
    const size_t depth = stack_.size();
    std::vector<Entry>& block = levels_[depth];
    levels_[depth - 1].back().children = uint32_t(out_->entries.size());
    out_->entries.insert(out_->entries.end(), block.begin(), block.end());
    stack_.pop_back();
    return true;
  }

  // A key already in the open object, whose first occurrence is member `member`. Members whose
  // value went to discarded_ have entries too, so the first occurrence's entry is `member` plus
  // the duplicates before it.
  void duplicate(size_t member, const std::string& key) {
    const size_t depth = stack_.size();
    size_t entry = member;
    for (const size_t d : duplicates_[depth]) entry += d <= entry ? 1 : 0;
    duplicates_[depth].push_back(levels_[depth].size());
    const SourceLoc first = lines().at(levels_[depth][entry].key, file_);
    errors_.push_back(makeError(ErrorId::json_duplicate_key, lines().at(keyOffset_, file_),
                                "duplicate key " + quoteValue(key) + " (first defined at line " +
                                    std::to_string(first.line) + ", column " +
                                    std::to_string(first.col) + ")"));
  }

  std::string_view text_;
  const std::string& file_;
  Built* out_;
  TokenCursor cursor_;
  std::optional<LineIndex> lines_;  // only for errors
  std::vector<Value*> stack_;       // the open objects and arrays
  Value* member_ = nullptr;         // where the value of the last key goes
  uint32_t keyOffset_ = 0;          // the last key's opening quote
  // levels_[d]: the entries of the values at depth d so far, in the container open at depth d - 1.
  std::vector<std::vector<Entry>> levels_;
  std::vector<std::vector<size_t>> duplicates_;  // per depth: entries of duplicate members
  std::deque<Value> discarded_;                  // values of duplicate keys (stable addresses)
  Errors errors_;
  std::optional<Error> syntax_;
};

}  // namespace

Status build(std::string_view text, const std::string& file, Built* out) {
  Builder builder(text, file, out);
  const bool parsed = Value::sax_parse(text.data(), text.data() + text.size(), &builder);
  return builder.finish(parsed);
}

}  // namespace fx::json::detail
