// Index expressions of repeated passes: values for every form the docs show, and errors that
// name the position of the problem.
#include <doctest/doctest.h>

#include <string>

#include "engine/effect/index_expr.h"

using fx::effect::evalIndexExpr;

namespace {

long value(const std::string& text, long i, long n) {
  std::string why;
  auto v = evalIndexExpr(text, i, n, &why);
  REQUIRE_MESSAGE(v.has_value(), why);
  return *v;
}

std::string error(const std::string& text, long i = 0, long n = 1) {
  std::string why;
  auto v = evalIndexExpr(text, i, n, &why);
  REQUIRE_FALSE(v.has_value());
  return why;
}

}  // namespace

TEST_CASE("index_expr: i, N and literals") {
  CHECK(value("i", 3, 5) == 3);
  CHECK(value("N", 3, 5) == 5);
  CHECK(value("0", 3, 5) == 0);
  CHECK(value("42", 0, 1) == 42);
}

TEST_CASE("index_expr: the forms repeated passes use") {
  for (long i = 0; i < 6; ++i) {
    CAPTURE(i);
    CHECK(value("i-1", i, 6) == i - 1);
    CHECK(value("i+1", i, 6) == i + 1);
    CHECK(value("N-1", i, 6) == 5);
    CHECK(value("N-2-i", i, 6) == 4 - i);  // left-associative: (N-2)-i
    CHECK(value("N-1-i", i, 6) == 5 - i);
    CHECK(value("2*i+1", i, 6) == 2 * i + 1);
  }
}

TEST_CASE("index_expr: precedence, parentheses, unary minus and spaces") {
  CHECK(value("1+2*3", 0, 1) == 7);
  CHECK(value("(1+2)*3", 0, 1) == 9);
  CHECK(value("N-(2-i)", 1, 6) == 5);
  CHECK(value("((i))", 4, 6) == 4);
  CHECK(value("-i", 2, 6) == -2);
  CHECK(value("--i", 2, 6) == 2);
  CHECK(value("-(i+1)*2", 2, 6) == -6);
  CHECK(value("  N - 1 - i  ", 1, 6) == 4);
  CHECK(value("i*-1", 3, 6) == -3);
}

TEST_CASE("index_expr: errors say what was expected and where (1-based)") {
  CHECK(error("") == "expected a number, 'i' or 'N' at position 1 of ''");
  CHECK(error("i-") == "expected a number, 'i' or 'N' at position 3 of 'i-'");
  CHECK(error("(i") == "expected ')' at position 3 of '(i'");
  CHECK(error("i)") == "unexpected text at position 2 of 'i)'");
  CHECK(error("i i") == "unexpected text at position 3 of 'i i'");
  CHECK(error("n-1") == "unexpected 'n' at position 1 of 'n-1'");
  CHECK(error("i/2") == "unexpected text at position 2 of 'i/2'");
  CHECK(error("2*j") == "unexpected 'j' at position 3 of '2*j'");
  CHECK(error("10000000") == "number too large at position 1 of '10000000'");
  CHECK(error("i+10000000") == "number too large at position 3 of 'i+10000000'");
}

TEST_CASE("index_expr: results stay in range, so nothing overflows") {
  CHECK(value("1000*1000", 0, 1) == 1000000);
  CHECK(error("1000*1000*1000") == "value out of range at position 10 of '1000*1000*1000'");
  CHECK(error("1000000+1") == "value out of range at position 8 of '1000000+1'");
  CHECK(error("-1000000-1") == "value out of range at position 9 of '-1000000-1'");
}

TEST_CASE("index_expr: a null error pointer is allowed") {
  CHECK_FALSE(evalIndexExpr("i-", 0, 1, nullptr).has_value());
  CHECK(evalIndexExpr("i-1", 1, 2, nullptr) == 0L);
}
