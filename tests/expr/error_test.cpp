// Bad expressions: one isotrace::Error each, with the line, a caret under the column, and a
// location in the file.
#include <gtest/gtest.h>

#include "common/expr/ast.h"
#include "common/expr/surface_code.h"

namespace isotrace::expr {
namespace {

const std::vector<std::string> kParams = {"R", "radius"};

Error error_of(const std::string& text, const SourceLocation& where = {}) {
  try {
    compile_surface(text, kParams, where);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return Error("none");
}

// The message's second and third lines: the expression and the caret line.
std::string caret_lines(const std::string& text, int offset) {
  return "\n  " + text + "\n  " + std::string(static_cast<std::size_t>(offset), ' ') + "^";
}

TEST(ExpressionErrors, UnknownFunctionShowsCaretAndSuggestsTheCloseName) {
  const Error e = error_of("sine(x) + y", {"scene.toml", 12, 7});
  EXPECT_EQ(e.message(),
            "unknown function 'sine' (did you mean 'sin'?)" + caret_lines("sine(x) + y", 0));
  EXPECT_EQ(e.where().file, "scene.toml");
  EXPECT_EQ(e.where().line, 12);
  EXPECT_EQ(e.where().column, 7);
}

TEST(ExpressionErrors, ColumnIsTheStringsColumnPlusTheOffset) {
  const Error e = error_of("x + radiu*2", {"s.toml", 3, 10});
  EXPECT_EQ(e.message(),
            "unknown name 'radiu' (did you mean 'radius'?)" + caret_lines("x + radiu*2", 4));
  EXPECT_EQ(e.where().column, 14);
  // Without a location the column counts from 1.
  EXPECT_EQ(error_of("x + q").where().column, 5);
}

TEST(ExpressionErrors, WrongArgumentCountsPointAtTheFunction) {
  Error e = error_of("1 + sin(x, y)");
  EXPECT_EQ(e.message(), "sin takes 1 argument, got 2" + caret_lines("1 + sin(x, y)", 4));
  e = error_of("atan2(x)");
  EXPECT_EQ(e.message(), "atan2 takes 2 arguments, got 1" + caret_lines("atan2(x)", 0));
  e = error_of("max()");
  EXPECT_EQ(e.message(), "max takes 2 arguments, got 0" + caret_lines("max()", 0));
}

TEST(ExpressionErrors, UnbalancedBracketsAreCaughtWhereTheyGoWrong) {
  Error e = error_of("(x + 1", {"s.toml", 1, 5});
  EXPECT_EQ(e.message(),
            "expected ')' to close the '(' at column 5, found the end of the expression" +
                caret_lines("(x + 1", 6));
  e = error_of("x + 1)");
  EXPECT_EQ(e.message(), "unbalanced ')': no '(' to close" + caret_lines("x + 1)", 5));
  e = error_of("sin(x");
  EXPECT_NE(e.message().find("expected ')' to close the call of sin"), std::string::npos);
}

TEST(ExpressionErrors, TrailingGarbageAndMissingOperandsAreRejected) {
  EXPECT_EQ(error_of("x y").message(),
            "unexpected 'y' after a complete expression" + caret_lines("x y", 2));
  EXPECT_EQ(error_of("x + * 2").message(),
            "expected a number, a name or '(', found '*'" + caret_lines("x + * 2", 4));
  EXPECT_EQ(error_of("x +").message(),
            "expression ends where a number, a name or '(' was expected" + caret_lines("x +", 3));
  EXPECT_EQ(error_of("x $ 2").message(), "unexpected character '$'" + caret_lines("x $ 2", 2));
  EXPECT_EQ(error_of("x \xC3\xA9").message().substr(0, 70),
            "unexpected byte 0xC3; expressions are ASCII: numbers, names, + - * / ^");
  EXPECT_EQ(error_of("1e+ 2").message(),
            "malformed number: exponent without digits" + caret_lines("1e+ 2", 0));
  EXPECT_EQ(error_of("1e999").message(), "number too large: '1e999'" + caret_lines("1e999", 0));
}

TEST(ExpressionErrors, EmptyExpressionIsAnError) {
  EXPECT_EQ(error_of("").message(), "empty expression" + caret_lines("", 0));
  EXPECT_EQ(error_of("   ").message(), "empty expression" + caret_lines("   ", 3));
}

TEST(ExpressionErrors, FunctionWithoutCallAndVariableCalledAreExplained) {
  EXPECT_EQ(error_of("sin + 1").message(),
            "'sin' is a function: write sin(...)" + caret_lines("sin + 1", 0));
  EXPECT_NE(error_of("x(2)").message().find("unknown function 'x'"), std::string::npos);
}

TEST(ExpressionErrors, MultiLineTextReportsTheLineOfTheProblem) {
  const Error e = error_of("x^2 +\n  y^2 + foo", {"s.toml", 4, 9});
  EXPECT_EQ(e.message(), "unknown name 'foo'" + caret_lines("  y^2 + foo", 8));
  EXPECT_EQ(e.where().line, 5);
  EXPECT_EQ(e.where().column, 9);
}

TEST(ExpressionErrors, DeepNestingIsRefusedInsteadOfOverflowingTheStack) {
  const std::string fine = std::string(500, '(') + "x" + std::string(500, ')');
  EXPECT_NO_THROW(compile_surface(fine, kParams));
  const std::string nested = std::string(5000, '(') + "x" + std::string(5000, ')');
  EXPECT_NE(error_of(nested).message().find("nested too deeply"), std::string::npos);
}

TEST(ExpressionErrors, ALongFlatChainIsNotNestingAndCompiles) {
  std::string chain = "x";
  for (int i = 0; i < 5000; ++i) chain += "+x";
  EXPECT_NO_THROW(compile_surface(chain, kParams));
}

TEST(ExpressionErrors, ParameterNamedLikeAVariableOrFunctionIsRefused) {
  EXPECT_TRUE(is_reserved_name("x"));
  EXPECT_TRUE(is_reserved_name("atan2"));
  EXPECT_TRUE(is_reserved_name("pi"));
  EXPECT_FALSE(is_reserved_name("R"));
  EXPECT_THROW(compile_surface("x + 1", {"R", "x"}), Error);
  EXPECT_THROW(compile_surface("x + 1", {"sin"}), Error);
}

TEST(ExpressionErrors, FormatGivesFileLineColumnThenTheMessage) {
  const Error e = error_of("sine(x)", {"scenes/a.toml", 7, 5});
  EXPECT_EQ(e.format().substr(0, 42), "scenes/a.toml:7:5: unknown function 'sine'");
}

}  // namespace
}  // namespace isotrace::expr
