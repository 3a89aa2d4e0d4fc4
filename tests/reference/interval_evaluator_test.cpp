// The interval evaluator encloses the double evaluator on whole programs: compositions of every
// op, over random boxes, sampled on a grid (corners included). Two-piece values (after a pole or
// a jump) flow through later ops, so this also checks the ops on two-piece operands.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/expr/program.h"
#include "common/expr/surface_code.h"
#include "common/interval/interval_evaluator.h"

namespace isotrace::interval {
namespace {

struct Box {
  Interval x, y, z;
};

Box random_box(std::mt19937_64& rng, double range) {
  std::uniform_real_distribution<double> c(-range, range), lw(-9.0, 0.5);
  auto one = [&] {
    const double m = c(rng), w = std::pow(10.0, lw(rng));
    return Interval{m - w / 2, m + w / 2};
  };
  return {one(), one(), one()};
}

// Point k of n + 1 spread over x, ends exact: lo + width * k / n can round past hi, and a point
// outside the box is not one the result has to enclose.
double grid_point(Interval x, int k, int n) {
  if (k == n) return x.hi;
  return std::min(x.hi, x.lo + x.width() * k / n);
}

// Checks f over `boxes` random boxes; returns the number of enclosure failures.
int check_program(const std::string& text, double range, int boxes, unsigned seed) {
  const std::vector<std::string> params = {"R", "r"};
  const double param_values[] = {1.0, 0.4};
  const expr::SurfaceCode code = expr::compile_surface(text, params);
  IntervalEvaluator ie(code.f);
  expr::Evaluator<double> pe(code.f);
  std::mt19937_64 rng(seed);
  int failures = 0;
  constexpr int kGrid = 9;
  for (int n = 0; n < boxes && failures < 3; ++n) {
    const Box b = random_box(rng, range);
    IntervalValue in[expr::kInputCount] = {IntervalValue(b.x),        IntervalValue(b.y),
                                           IntervalValue(b.z),        IntervalValue::point(0.0),
                                           IntervalValue::point(0.0), IntervalValue::point(0.0)};
    IntervalValue out;
    ie.run(in, param_values, &out);
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; j <= kGrid; ++j)
        for (int k = 0; k <= kGrid; ++k) {
          const double p[expr::kInputCount] = {grid_point(b.x, i, kGrid),
                                               grid_point(b.y, j, kGrid),
                                               grid_point(b.z, k, kGrid),
                                               0,
                                               0,
                                               0};
          double v = 0;
          pe.run(p, param_values, &v);
          const bool ok = std::isfinite(v) ? out.may_contain(v) : out.maybe_undefined();
          if (!ok && failures++ < 3)
            ADD_FAILURE() << text << " at (" << p[0] << ", " << p[1] << ", " << p[2] << ") = " << v
                          << " outside [" << out.hull().lo << ", " << out.hull().hi << "] ("
                          << out.count() << " pieces, undefined " << out.maybe_undefined() << ")";
        }
  }
  return failures;
}

TEST(IntervalEvaluator, EnclosesTheDoubleEvaluatorOnCompositionsOfEveryOp) {
  const std::vector<std::string> expressions = {
      "x^2 + y^2 + z^2 - 1",
      "(x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4*R^2*(x^2 + z^2)",
      "x^2 + y^2 + z^2 + sin(4*x) - cos(4*y) + sin(4*z) - 1",
      "tan(x) - 2",
      "floor(x) - 0.5",
      "1/(x - y) + z",
      "sin(1/x) * y",
      "sqrt(x) + log(y) - z",
      "atan2(y, x) - z",
      "pow(x, y) - z",
      "pow(abs(x), 2.5) - y",
      "x^-3 + y",
      "min(sqrt(x), y) + max(log(z), -1)",
      "sign(x) * abs(y) - floor(z)",
      "asin(x) + acos(y) * atan(z)",
      "exp(-x*x) * cos(40*y) - z",
      "x*y*z - 0.1",
      "atan(x/y) + tan(z)",
      "floor(x)*tan(y) - 1/z",
  };
  unsigned seed = 1;
  for (const auto& e : expressions) EXPECT_EQ(check_program(e, 2.0, 150, seed++), 0) << e;
}

TEST(IntervalEvaluator, SquaresOfOneValueAreNeverNegative) {
  // x^2 is mul(v, v) after CSE; the evaluator squares instead of multiplying [-1, 1] by itself.
  const expr::SurfaceCode code = expr::compile_surface("x^2 + y^2 - 1", {});
  IntervalEvaluator ie(code.f);
  IntervalValue in[expr::kInputCount] = {IntervalValue({-1.0, 1.0}), IntervalValue({-1.0, 1.0}),
                                         IntervalValue::point(0),    IntervalValue::point(0),
                                         IntervalValue::point(0),    IntervalValue::point(0)};
  IntervalValue out;
  ie.run(in, nullptr, &out);
  EXPECT_GE(out.hull().lo, -1.0 - 1e-15);
  EXPECT_LE(out.hull().lo, -1.0);
  EXPECT_LE(out.hull().hi, 1.0 + 1e-15);
}

TEST(IntervalEvaluator, TanMinusTwoExcludesZeroAcrossAPole) {
  const expr::SurfaceCode code = expr::compile_surface("tan(x) - 2", {});
  IntervalEvaluator ie(code.f);
  IntervalValue in[expr::kInputCount] = {IntervalValue({1.4, 1.8}), IntervalValue::point(0),
                                         IntervalValue::point(0),   IntervalValue::point(0),
                                         IntervalValue::point(0),   IntervalValue::point(0)};
  IntervalValue out;
  ie.run(in, nullptr, &out);
  EXPECT_FALSE(out.may_contain_zero());
  EXPECT_TRUE(out.maybe_discontinuous());
}

}  // namespace
}  // namespace isotrace::interval
