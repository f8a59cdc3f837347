#include "engine/effect/cube_lut.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>

#include "engine/core/error_ids.h"
#include "engine/core/limits.h"

namespace fx::effect {

namespace {

constexpr int kMinSize = limits::kLutSizeMin, kMaxSize = limits::kLutSizeMax;
constexpr const char* kChannel[3] = {"red", "green", "blue"};

struct Token {
  std::string_view text;
  int col = 0;  // 1-based byte column
};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Whitespace-separated tokens up to a '#' comment. A token starting with '"' runs to the next
// '"' (TITLE); `unterminated` is set when there is none.
std::vector<Token> tokenize(std::string_view line, bool& unterminated) {
  std::vector<Token> out;
  unterminated = false;
  size_t i = 0;
  while (i < line.size()) {
    if (isBlank(line[i])) {
      ++i;
      continue;
    }
    if (line[i] == '#') break;
    const size_t start = i;
    if (line[i] == '"') {
      const size_t close = line.find('"', i + 1);
      if (close == std::string_view::npos) {
        unterminated = true;
        i = line.size();
      } else {
        i = close + 1;
      }
    } else {
      while (i < line.size() && !isBlank(line[i])) ++i;
    }
    out.push_back({line.substr(start, i - start), int(start) + 1});
  }
  return out;
}

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

// A float32 value, or why not. Locale-independent; a leading '+' is allowed.
bool toNumber(std::string_view s, float& out, std::string& why) {
  std::string_view digits = s;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
  double d = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), d);
  auto fail = [&why](std::string message) {
    why = std::move(message);
    return false;
  };
  if (ec == std::errc::result_out_of_range) return fail(quoted(s) + " is out of range");
  if (ec != std::errc() || end != digits.data() + digits.size())
    return fail("expected a number, found " + quoted(s));
  if (!std::isfinite(d)) return fail(quoted(s) + " is not a finite number");
  if (std::fabs(d) > double(std::numeric_limits<float>::max()))
    return fail(quoted(s) + " is out of range for a 32-bit float");
  out = float(d);
  return true;
}

bool looksLikeNumber(std::string_view s) {
  float f;
  std::string why;
  return toNumber(s, f, why) || why.find("expected a number") == std::string::npos;
}

bool isKeyword(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  Result<CubeLut> run();

 private:
  Error error(ErrorId id, int col, std::string message) const {
    return makeError(id, SourceLoc{file_, line_, col}, std::move(message));
  }
  // Parses tokens [1, 1+n) as n numbers into out; the keyword is tokens[0].
  Status numbers(const std::vector<Token>& t, int n, float* out, std::string_view what);
  Status keyword(const std::vector<Token>& t);
  Status finishHeader();
  Status dataLine(const std::vector<Token>& t);

  const std::string& text_;
  const std::string& file_;
  int line_ = 0;
  CubeLut lut_;
  SourceLoc sizeLoc_, titleLoc_, minLoc_, maxLoc_;
  std::string minText_[3] = {"0", "0", "0"}, maxText_[3] = {"1", "1", "1"};
  bool inData_ = false;
  size_t expected_ = 0, found_ = 0;
  SourceLoc surplusLoc_;
};

Status Parser::numbers(const std::vector<Token>& t, int n, float* out, std::string_view what) {
  const std::string kw(t[0].text);
  if (int(t.size()) - 1 != n)
    return error(ErrorId::lut_bad_value, int(t.size()) - 1 > n ? t[size_t(n) + 1].col : t[0].col,
                 kw + " needs " + std::to_string(n) + " " + std::string(what) + ", found " +
                     std::to_string(t.size() - 1));
  for (int i = 0; i < n; ++i) {
    std::string why;
    if (!toNumber(t[size_t(i) + 1].text, out[i], why))
      return error(ErrorId::lut_bad_value, t[size_t(i) + 1].col, why);
  }
  return Ok{};
}

Status Parser::keyword(const std::vector<Token>& t) {
  const std::string_view kw = t[0].text;
  const SourceLoc here{file_, line_, t[0].col};
  if (inData_)
    return error(ErrorId::lut_keyword_order, t[0].col,
                 "keyword " + quoted(kw) + " after the table data: keywords come first");
  auto duplicate = [&](const SourceLoc& first) -> Status {
    if (first.line == 0) return Ok{};
    return error(
        ErrorId::lut_duplicate_keyword, t[0].col,
        "duplicate " + std::string(kw) + " (first on line " + std::to_string(first.line) + ")");
  };
  if (kw == "TITLE") {
    if (Status s = duplicate(titleLoc_); !s) return s;
    titleLoc_ = here;
    if (t.size() < 2) return error(ErrorId::lut_bad_value, t[0].col, "TITLE needs a quoted string");
    if (t[1].text.front() == '"') {
      if (t.size() > 2)
        return error(ErrorId::lut_bad_value, t[2].col,
                     "unexpected " + quoted(t[2].text) + " after TITLE");
      lut_.title = std::string(t[1].text.substr(1, t[1].text.size() - 2));
    } else {  // unquoted: the rest of the line, as some tools write it
      lut_.title = std::string(
          t[1].text.data(), size_t(t.back().text.data() + t.back().text.size() - t[1].text.data()));
    }
    return Ok{};
  }
  if (kw == "LUT_3D_SIZE") {
    if (Status s = duplicate(sizeLoc_); !s) return s;
    sizeLoc_ = here;
    const std::string want = "an integer from 2 to 256";
    if (t.size() < 2)
      return error(ErrorId::lut_bad_value, t[0].col, "LUT_3D_SIZE needs a value: " + want);
    if (t.size() > 2)
      return error(ErrorId::lut_bad_value, t[2].col,
                   "unexpected " + quoted(t[2].text) + " after LUT_3D_SIZE");
    int n = 0;
    const auto [end, ec] =
        std::from_chars(t[1].text.data(), t[1].text.data() + t[1].text.size(), n);
    const bool integer = ec == std::errc() && end == t[1].text.data() + t[1].text.size();
    if (integer && n > kMaxSize)
      return error(ErrorId::lut_too_large, t[1].col,
                   "LUT_3D_SIZE must be " + want + ", found " + quoted(t[1].text));
    if (!integer || n < kMinSize)
      return error(ErrorId::lut_bad_value, t[1].col,
                   "LUT_3D_SIZE must be " + want + ", found " + quoted(t[1].text));
    lut_.size = n;
    expected_ = size_t(n) * size_t(n) * size_t(n);
    return Ok{};
  }
  if (kw == "LUT_1D_SIZE" || kw == "LUT_1D_INPUT_RANGE")
    return error(ErrorId::lut_unsupported, t[0].col,
                 "1D LUTs (" + std::string(kw) + ") are not supported: only 3D LUTs (LUT_3D_SIZE)");
  if (kw == "DOMAIN_MIN" || kw == "DOMAIN_MAX") {
    const bool isMin = kw == "DOMAIN_MIN";
    if (Status s = duplicate(isMin ? minLoc_ : maxLoc_); !s) return s;
    (isMin ? minLoc_ : maxLoc_) = here;
    if (Status s = numbers(t, 3, isMin ? lut_.domainMin : lut_.domainMax, "numbers"); !s) return s;
    for (int c = 0; c < 3; ++c)
      (isMin ? minText_ : maxText_)[c] = std::string(t[size_t(c) + 1].text);
    return Ok{};
  }
  if (kw == "LUT_3D_INPUT_RANGE") {
    if (Status s = duplicate(minLoc_); !s) return s;
    minLoc_ = maxLoc_ = here;
    float range[2];
    if (Status s = numbers(t, 2, range, "numbers"); !s) return s;
    for (int c = 0; c < 3; ++c) {
      lut_.domainMin[c] = range[0];
      lut_.domainMax[c] = range[1];
      minText_[c] = std::string(t[1].text);
      maxText_[c] = std::string(t[2].text);
    }
    return Ok{};
  }
  return error(ErrorId::lut_unknown_keyword, t[0].col, "unknown keyword " + quoted(kw));
}

// The keywords are over (first table line or end of file): check what they set.
Status Parser::finishHeader() {
  for (int c = 0; c < 3; ++c) {
    if (lut_.domainMin[c] < lut_.domainMax[c]) continue;
    const SourceLoc& at = minLoc_.line > maxLoc_.line ? minLoc_ : maxLoc_;
    return makeError(ErrorId::lut_domain, at,
                     std::string("DOMAIN_MIN must be less than DOMAIN_MAX in every channel (") +
                         kChannel[c] + ": " + minText_[c] + " >= " + maxText_[c] + ")");
  }
  return Ok{};
}

Status Parser::dataLine(const std::vector<Token>& t) {
  if (lut_.size == 0)
    return error(ErrorId::lut_keyword_order, t[0].col, "table data before LUT_3D_SIZE");
  if (!inData_) {
    inData_ = true;
    if (Status s = finishHeader(); !s) return s;
    lut_.rgb.reserve(expected_ * 3);
  }
  if (t.size() != 3)
    return error(ErrorId::lut_table_size, t.size() > 3 ? t[3].col : t[0].col,
                 "expected 3 numbers on a table line, found " + std::to_string(t.size()));
  float v[3];
  for (size_t i = 0; i < 3; ++i) {
    std::string why;
    if (!toNumber(t[i].text, v[i], why)) return error(ErrorId::lut_bad_value, t[i].col, why);
  }
  if (++found_ > expected_) {
    if (surplusLoc_.line == 0) surplusLoc_ = SourceLoc{file_, line_, t[0].col};
    return Ok{};
  }
  lut_.rgb.insert(lut_.rgb.end(), v, v + 3);
  return Ok{};
}

Result<CubeLut> Parser::run() {
  std::string_view rest(text_);
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);
  while (!rest.empty()) {
    const size_t nl = rest.find('\n');
    const std::string_view line = rest.substr(0, nl);
    rest.remove_prefix(nl == std::string_view::npos ? rest.size() : nl + 1);
    ++line_;
    bool unterminated = false;
    const std::vector<Token> t = tokenize(line, unterminated);
    if (unterminated) return error(ErrorId::lut_syntax, t.back().col, "unterminated string");
    if (t.empty()) continue;
    Status s = Ok{};
    if (looksLikeNumber(t[0].text))
      s = dataLine(t);
    else if (isKeyword(t[0].text))
      s = keyword(t);
    else
      s = error(ErrorId::lut_syntax, t[0].col,
                "expected a keyword or 3 numbers, found " + quoted(t[0].text));
    if (!s) return s.errors();
  }
  if (lut_.size == 0)
    return makeError(ErrorId::lut_missing_size, SourceLoc{file_, 0, 0}, "missing LUT_3D_SIZE");
  if (!inData_) {
    if (Status s = finishHeader(); !s) return s.errors();
  }
  if (found_ != expected_) {
    const std::string msg = "expected " + std::to_string(expected_) + " entries for LUT_3D_SIZE " +
                            std::to_string(lut_.size) + ", found " + std::to_string(found_);
    return makeError(ErrorId::lut_table_size, found_ > expected_ ? surplusLoc_ : sizeLoc_, msg);
  }
  return std::move(lut_);
}

}  // namespace

Result<CubeLut> parseCube(const std::string& text, const std::string& file) {
  return Parser(text, file).run();
}

}  // namespace fx::effect
