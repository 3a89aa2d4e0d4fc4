// The grammar: precedence, associativity, numbers, and printing that parses back.
#include <gtest/gtest.h>

#include "common/expr/ast.h"
#include "expr_test_support.h"

namespace isotrace::expr {
namespace {

const std::vector<std::string> kParams = {"R", "r"};

void expect_same_tree(const std::string& text, const std::string& bracketed) {
  const auto a = parse(text, kParams);
  const auto b = parse(bracketed, kParams);
  EXPECT_TRUE(same_tree(*a, *b)) << text << " parsed as " << print_ast(*a, kParams) << ", expected "
                                 << bracketed;
}

double value_of(const std::string& text) {
  const double in[kInputCount] = {0.5, -2.0, 3.0, 0, 0, 0};
  const double params[] = {1.0, 0.25};
  return test::eval_ast(*parse(text, kParams), in, params);
}

TEST(ExprParser, UnaryMinusBindsLooserThanPowerAsInMathematics) {
  expect_same_tree("-x^2", "-(x^2)");
  expect_same_tree("-x*y", "(-x)*y");
  expect_same_tree("x*-y", "x*(-y)");
  expect_same_tree("--x", "-(-x)");
  EXPECT_EQ(value_of("-2^2"), -4.0);
  EXPECT_EQ(value_of("(-2)^2"), 4.0);
}

TEST(ExprParser, PowerIsRightAssociativeAndTakesASignedExponent) {
  expect_same_tree("x^y^z", "x^(y^z)");
  expect_same_tree("2^-x^2", "2^(-(x^2))");
  EXPECT_EQ(value_of("2^3^2"), 512.0);
  EXPECT_EQ(value_of("2^-1"), 0.5);
}

TEST(ExprParser, ProductsBindTighterThanSumsAndBothAreLeftAssociative) {
  expect_same_tree("x + y*z", "x + (y*z)");
  expect_same_tree("x - y - z", "(x - y) - z");
  expect_same_tree("x / y / z", "(x / y) / z");
  expect_same_tree("x - y + z", "(x - y) + z");
  expect_same_tree("x*y^2", "x*(y^2)");
  EXPECT_DOUBLE_EQ(value_of("8 / 4 / 2"), 1.0);
  EXPECT_DOUBLE_EQ(value_of("1 - 2 - 3"), -4.0);
}

TEST(ExprParser, NumberDirectlyBeforeANameOrBracketMultiplies) {
  expect_same_tree("4x", "4*x");
  expect_same_tree("4x^2", "4*(x^2)");
  expect_same_tree("2(x + 1)", "2*(x + 1)");
  expect_same_tree("sin(4x) - cos(4y)", "sin(4*x) - cos(4*y)");
}

TEST(ExprParser, ReadsEveryNumberForm) {
  EXPECT_EQ(value_of("1"), 1.0);
  EXPECT_EQ(value_of("1.5"), 1.5);
  EXPECT_EQ(value_of("1e-3"), 1e-3);
  EXPECT_EQ(value_of(".5"), 0.5);
  EXPECT_EQ(value_of("2."), 2.0);
  EXPECT_EQ(value_of("2E+2"), 200.0);
  EXPECT_DOUBLE_EQ(value_of("pi"), 3.14159265358979323846);
}

TEST(ExprParser, ResolvesVariablesParametersAndFunctions) {
  EXPECT_EQ(value_of("x + y + z"), 1.5);
  EXPECT_EQ(value_of("R - r"), 0.75);
  EXPECT_DOUBLE_EQ(value_of("atan2(1, 1)"), std::atan(1.0));
  EXPECT_EQ(value_of("min(x, y) + max(x, y)"), -1.5);
  EXPECT_EQ(value_of("pow(2, 3) + floor(x) + abs(y) + sign(y)"), 9.0);
  EXPECT_DOUBLE_EQ(value_of("sqrt(z^2) + exp(log(z))"), 6.0);
}

TEST(ExprPrinter, PrintedTreesParseBackToTheSameTree) {
  const char* cases[] = {
      "(x^2+y^2+z^2+R^2-r^2)^2 - 4*R^2*(x^2+z^2)",
      "x^2 + y^2 + z^2 + sin(4x) - cos(4y) + sin(4z) - 1",
      "-x^2",
      "(-x)^2",
      "x^y^z",
      "(x^y)^z",
      "x - (y - z)",
      "x/(y*z)",
      "x*(-y)",
      "-(x*y)",
      "2^-x",
      "--x",
      "atan2(y, -x) + min(x, max(y, z))",
      "pow(x, 2.5) / floor(y)",
      "x - -y",
      "(x + y)*(x - y)",
      "1e-30 + 0.1 + 123456789.125",
      "-(-(x))^2",
  };
  for (const char* text : cases) {
    const auto tree = parse(text, kParams);
    const std::string printed = print_ast(*tree, kParams);
    const auto again = parse(printed, kParams);
    EXPECT_TRUE(same_tree(*tree, *again)) << text << " printed as " << printed;
  }
}

TEST(ExprPrinter, RandomTreesRoundTrip) {
  test::RandomExpression gen(7);
  const std::vector<std::string> params = {"a", "b"};
  for (int i = 0; i < 300; ++i) {
    const std::string text = gen.make(4);
    const auto tree = parse(text, params);
    const std::string printed = print_ast(*tree, params);
    const auto again = parse(printed, params);
    ASSERT_TRUE(same_tree(*tree, *again)) << text << "\nprinted as " << printed;
  }
}

TEST(ExprPrinter, NumbersPrintShortestAndReadBackExactly) {
  EXPECT_EQ(format_number(2.0), "2");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.3333333333333333");
  for (double v : {1.0 / 3.0, 1e-300, 6.02214076e23, 0.30000000000000004})
    EXPECT_EQ(std::strtod(format_number(v).c_str(), nullptr), v);
}

}  // namespace
}  // namespace isotrace::expr
