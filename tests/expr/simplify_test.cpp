// Simplification and sharing: the rules fire, and they never change a value.
#include <gtest/gtest.h>

#include <cmath>

#include "common/expr/graph.h"
#include "common/expr/surface_code.h"
#include "expr_test_support.h"

namespace isotrace::expr {
namespace {

std::string simplified(const std::string& text) {
  return compile_surface(text, {"a", "b"}).simplified;
}

int count_ops(const Program& p, Op op) {
  int n = 0;
  for (const Instr& in : p.code) n += in.op == op;
  return n;
}

TEST(ExprSimplify, IdentitiesAndConstantsFold) {
  EXPECT_EQ(simplified("x + 0"), "x");
  EXPECT_EQ(simplified("0 + x"), "x");
  EXPECT_EQ(simplified("x*1"), "x");
  EXPECT_EQ(simplified("x*0 + y"), "y");
  EXPECT_EQ(simplified("x - x"), "0");
  EXPECT_EQ(simplified("--x"), "x");
  EXPECT_EQ(simplified("x^1"), "x");
  EXPECT_EQ(simplified("x^0"), "1");
  EXPECT_EQ(simplified("2*(3*x)"), "6*x");
  EXPECT_EQ(simplified("(1 + 2)*x"), "3*x");
  EXPECT_EQ(simplified("sin(0) + cos(0)*x"), "x");
  EXPECT_EQ(simplified("x/1 - 0/y"), "x");
  EXPECT_EQ(simplified("x/2"), "0.5*x");  // exact: 2 is a power of two
  EXPECT_EQ(simplified("x/3"), "x/3");    // 1/3 is not exact, so the division stays
  EXPECT_EQ(simplified("1 + (2 + x) - 4"), "-1 + x");
  EXPECT_EQ(simplified("x + x"), "2*x");
  EXPECT_EQ(simplified("(-x)*(-y)"), simplified("x*y"));
  EXPECT_EQ(simplified("abs(-x)"), "abs(x)");
  EXPECT_EQ(simplified("min(x, x)"), "x");
}

TEST(ExprSimplify, IntegerExponentsBecomeProductsAndOthersStayPow) {
  SurfaceCode sc = compile_surface("x^3", {});
  EXPECT_EQ(count_ops(sc.f, Op::mul), 2);
  EXPECT_EQ(count_ops(sc.f, Op::pow), 0);
  sc = compile_surface("x^8", {});  // by squaring: three multiplications
  EXPECT_EQ(count_ops(sc.f, Op::mul), 3);
  sc = compile_surface("x^-2", {});
  EXPECT_EQ(count_ops(sc.f, Op::mul), 1);
  EXPECT_EQ(count_ops(sc.f, Op::div), 1);
  EXPECT_EQ(count_ops(sc.f, Op::pow), 0);
  sc = compile_surface("x^2.5 + y^a", {"a"});
  EXPECT_EQ(count_ops(sc.f, Op::pow), 2);
  sc = compile_surface("x^0.5", {});
  EXPECT_EQ(count_ops(sc.f, Op::sqrt), 1);
  // Products are exact for negative bases, where GLSL's pow is undefined.
  const double in[kInputCount] = {-2, 0, 0, 0, 0, 0};
  EXPECT_EQ(test::run_double(compile_surface("x^3", {}).f, in, nullptr), -8.0);
  EXPECT_EQ(test::run_double(compile_surface("x^-3", {}).f, in, nullptr), -0.125);
}

TEST(ExprSimplify, IdenticalSubexpressionsAreOneInstruction) {
  SurfaceCode sc = compile_surface("sin(x*y)*sin(x*y) + sin(y*x) + cos(x*y)", {});
  EXPECT_EQ(count_ops(sc.f, Op::sin), 1);
  EXPECT_EQ(count_ops(sc.f, Op::cos), 1);
  EXPECT_EQ(count_ops(sc.f, Op::mul), 2);  // x*y once, the square once
  sc = compile_surface("x*y - y*x", {});
  EXPECT_EQ(sc.simplified, "0");
  EXPECT_EQ(sc.f.code.size(), 1u);
  // The gradient reuses f's nodes: d/dx exp(x*y) = y*exp(x*y) computes exp once.
  sc = compile_surface("exp(x*y)", {});
  EXPECT_EQ(count_ops(sc.f_dfdt, Op::exp), 1);
}

TEST(ExprSimplify, GraphSharesNodesStructurally) {
  Graph g;
  const NodeId x = g.input(Input::x), y = g.input(Input::y);
  const NodeId a = g.apply(Op::sin, g.add(x, y));
  const NodeId b = g.apply(Op::sin, g.add(y, x));
  EXPECT_EQ(a, b);
  EXPECT_EQ(g.mul(x, g.constant(2)), g.mul(g.constant(2), x));
  EXPECT_NE(g.sub(x, y), g.sub(y, x));
}

// The value of the expression as written (the parse tree, pow kept) against the compiled,
// simplified program, relative to the size of the intermediate values.
void expect_same_values(const std::string& text, int points, unsigned seed) {
  const std::vector<std::string> params = {"a", "b"};
  const double param_values[] = {0.8, -1.3};
  const auto tree = parse(text, params);
  const SurfaceCode sc = compile_surface(text, params);
  const auto reparsed = parse(sc.simplified, params);
  for (const test::Point& pt : test::random_points(points, seed)) {
    const double want = test::eval_ast(*tree, pt.in, param_values);
    if (!std::isfinite(want)) continue;
    const double got = test::run_double(sc.f, pt.in, param_values);
    const double scale = 1.0 + test::magnitude(sc.f, pt.in, param_values) + std::fabs(want);
    ASSERT_NEAR(got, want, 1e-12 * scale) << text << "\n  simplified: " << sc.simplified;
    // The printed simplified form is an expression of the language with the same value.
    const double printed = test::eval_ast(*reparsed, pt.in, param_values);
    ASSERT_NEAR(printed, want, 1e-12 * scale) << sc.simplified;
  }
}

TEST(ExprSimplify, KnownExpressionsKeepTheirValues) {
  for (const char* text : {
           "(x^2+y^2+z^2+a^2-b^2)^2 - 4*a^2*(x^2+z^2)",
           "x^2 + y^2 + z^2 + sin(4x) - cos(4y) + sin(4z) - 1",
           "x - (y - (z - x)) + -(-(a*b))",
           "2*(3*(x*4)) - 24*x + x/8 + (x + 0)*1 - 0*y",
           "(x*y)/(x*y) + (x - x)*exp(y)",
           "1 - (2 - x) + (3 + y) - 4",
           "x^-3 + (x + 1)^5 - pow(abs(y) + 1, 2.5)",
           "max(x, -x) - abs(x) + min(y, z) + floor(2*x) + sign(z)",
       })
    expect_same_values(text, 200, 3);
}

TEST(ExprSimplify, RandomExpressionsKeepTheirValues) {
  test::RandomExpression gen(2024);
  for (int i = 0; i < 200; ++i) expect_same_values(gen.make(5), 50, 100 + i);
}

// Found by the expression fuzz target: "R*1e308*r*2 - pi" moved the 2 outward to meet 1e308
// and folded them to inf, so the program gave inf where the expression, step by step, is about
// 1.17e308. Constants are combined only when the combination is as representable as the steps.
TEST(ExprSimplify, CombiningConstantsNeverOverflowsOrUnderflowsWhereTheStepsDoNot) {
  const SurfaceCode code = compile_surface("R*1e308*r*2 - pi", {"R", "r"});
  const double in[kInputCount] = {0, 0, 0, 0, 0, 1};
  const double params[2] = {1.3, 0.45};
  EXPECT_NEAR(test::run_double(code.f, in, params) / 1.17e308, 1.0, 1e-12);

  const SurfaceCode tiny = compile_surface("1e-200*(1e-200*x)", {});
  const double big_x[kInputCount] = {1e300, 0, 0, 0, 0, 1};
  EXPECT_NEAR(test::run_double(tiny.f, big_x, nullptr) / 1e-100, 1.0, 1e-12);

  const SurfaceCode sum = compile_surface("1e308 + (1e308 - x)", {});
  const double x_big[kInputCount] = {1e308, 0, 0, 0, 0, 1};
  EXPECT_EQ(test::run_double(sum.f, x_big, nullptr), 1e308);
  // Representable combinations still fold.
  EXPECT_EQ(simplified("2*(1e300*x)"), "2e300*x");
  EXPECT_EQ(simplified("1e300 + (1e300 + x)"), "2e300 + x");
}

// Found by the expression fuzz target: (0.58*x)^2106 expanded by squaring moved the 0.58 out
// of every product, so the program computed 0.58^k * x^k, and x^2106 is inf at x = 1.7 where
// the power is 1.3e-13. A power's products keep their base as it is; only a sign moves out.
TEST(ExprSimplify, IntegerPowersNeverOverflowWhereThePowerDoesNot) {
  const double in[kInputCount] = {1.7, 0, 0, 0, 0, 1};
  const double want = std::pow(0.58 * 1.7, 2106);
  const SurfaceCode big = compile_surface("(0.58*x + 0)^2106 - 1883", {});
  EXPECT_NEAR(test::run_double(big.f, in, nullptr), want - 1883, 1e-9);
  const SurfaceCode inverse = compile_surface("(0.58*x)^-25", {});
  const double in_big[kInputCount] = {3e12, 0, 0, 0, 0, 1};  // x^25 = 8e311 overflows alone
  EXPECT_NEAR(test::run_double(inverse.f, in_big, nullptr) / std::pow(0.58 * 3e12, -25), 1.0,
              1e-12);
  // The sign still moves out, exactly.
  EXPECT_EQ(simplified("(-x)^2"), "x^2");
  EXPECT_EQ(simplified("(-x)^3"), "-(x*x^2)");
}

}  // namespace
}  // namespace isotrace::expr
