#include "engine/effect/index_expr.h"

#include <cctype>

#include "engine/core/limits.h"

namespace fx::effect {
namespace {

// Recursive descent over: expr = term (('+'|'-') term)*; term = unary ('*' unary)*;
// unary = '-' unary | atom; atom = integer | 'i' | 'N' | '(' expr ')'.
struct Parser {
  const std::string& s;
  size_t pos = 0;
  long i = 0, n = 0;
  std::string error;
  int depth = 0;  // open parentheses and unary minuses around the current position
  bool tooDeep = false;

  // Entering one more level of nesting; false (and an error) past the limit.
  bool enter() {
    if (++depth <= limits::kIndexExprDepth) return true;
    tooDeep = error.empty();
    fail("nesting deeper than " + std::to_string(limits::kIndexExprDepth) + " levels");
    return false;
  }

  void skip() {
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
  }
  bool eat(char c) {
    skip();
    if (pos < s.size() && s[pos] == c) {
      ++pos;
      return true;
    }
    return false;
  }
  // Operands and results stay within +-kLimit, so no product of two can overflow a long.
  static constexpr long kLimit = 1000000;

  std::optional<long> checked(long v, size_t at) {
    if (v > kLimit || v < -kLimit) return pos = at, fail("value out of range");
    return v;
  }
  std::optional<long> fail(const std::string& what) {
    if (error.empty()) error = what + " at position " + std::to_string(pos + 1) + " of '" + s + "'";
    return std::nullopt;
  }
  std::optional<long> atom() {
    skip();
    if (pos >= s.size()) return fail("expected a number, 'i' or 'N'");
    const char c = s[pos];
    if (c == 'i') return ++pos, i;
    if (c == 'N') return ++pos, n;
    if (std::isdigit(static_cast<unsigned char>(c))) {
      const size_t start = pos;
      long v = 0;
      while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) {
        v = v * 10 + (s[pos++] - '0');
        if (v > kLimit) return pos = start, fail("number too large");
      }
      return v;
    }
    if (eat('(')) {
      if (!enter()) return std::nullopt;
      auto v = expr();
      --depth;
      if (!v) return v;
      if (!eat(')')) return fail("expected ')'");
      return v;
    }
    return fail(std::string("unexpected '") + c + "'");
  }
  std::optional<long> unary() {
    if (eat('-')) {
      if (!enter()) return std::nullopt;
      auto v = unary();
      --depth;
      return v ? std::optional<long>(-*v) : v;
    }
    return atom();
  }
  std::optional<long> term() {
    auto v = unary();
    while (v && eat('*')) {
      const size_t at = pos - 1;
      auto r = unary();
      if (!r) return r;
      v = checked(*v * *r, at);
    }
    return v;
  }
  std::optional<long> expr() {
    auto v = term();
    while (v) {
      const bool plus = eat('+');
      if (!plus && !eat('-')) break;
      const size_t at = pos - 1;
      auto r = term();
      if (!r) return r;
      v = checked(plus ? *v + *r : *v - *r, at);
    }
    return v;
  }
};

}  // namespace

std::optional<long> evalIndexExpr(const std::string& text, long i, long n, std::string* error,
                                  bool* tooDeep) {
  Parser p{text};
  p.i = i;
  p.n = n;
  auto v = p.expr();
  p.skip();
  if (v && p.pos != text.size()) v = p.fail("unexpected text");
  if (!v && error) *error = p.error;
  if (tooDeep) *tooDeep = !v && p.tooDeep;
  return v;
}

}  // namespace fx::effect
