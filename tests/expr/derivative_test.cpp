// Every operation's symbolic derivative against a central difference, in double, at many
// random points inside the operation's domain and away from its kinks and jumps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "common/expr/surface_code.h"
#include "expr_test_support.h"

namespace isotrace::expr {
namespace {

const std::vector<std::string> kParams = {"a", "b"};
const double kParamValues[] = {0.7, -0.4};

// u and v are smooth in x, y, z; on [-1, 1]^3 |u| <= 0.6 and |v| <= 0.65, so every argument
// below stays inside its function's domain.
const std::string kU = "(0.3*x + 0.2*y*z + 0.1*a)";
const std::string kV = "(0.25*y - 0.2*x*z + 0.5*b^2)";

struct Case {
  std::string text;
  // A point is used only where this holds: away from non-differentiable points, where a
  // central difference would straddle a kink or a jump.
  std::function<bool(double u, double v)> smooth_at = [](double, double) { return true; };
};

// One case per operation of ISOTRACE_EXPR_OPS; the test fails for an op without one.
std::map<Op, Case> cases() {
  auto away = [](double s) { return std::fabs(s) > 1e-3; };
  std::map<Op, Case> c;
  c[Op::add] = {kU + " + " + kV};
  c[Op::sub] = {kU + " - " + kV};
  c[Op::mul] = {kU + " * " + kV};
  c[Op::div] = {kU + " / (1 + " + kV + ")"};
  c[Op::neg] = {"-" + kU};
  c[Op::pow] = {"pow(1.5 + " + kU + ", 0.5 + " + kV + ") + (2 + x)^a + (1.2 + y)^2.5"};
  c[Op::sin] = {"sin(3*" + kU + ")"};
  c[Op::cos] = {"cos(3*" + kU + ")"};
  c[Op::tan] = {"tan(2*" + kU + ")"};
  c[Op::asin] = {"asin(" + kU + ")"};
  c[Op::acos] = {"acos(" + kU + ")"};
  c[Op::atan] = {"atan(4*" + kU + ")"};
  c[Op::atan2] = {"atan2(" + kU + ", " + kV + ")",
                  [=](double u, double v) { return std::hypot(u, v) > 1e-2; }};
  c[Op::exp] = {"exp(2*" + kU + ")"};
  c[Op::log] = {"log(1 + " + kU + ")"};
  c[Op::sqrt] = {"sqrt(1 + " + kU + ")"};
  c[Op::abs] = {"abs(" + kU + ")", [=](double u, double) { return away(u); }};
  c[Op::min] = {"min(" + kU + ", " + kV + ")", [=](double u, double v) { return away(u - v); }};
  c[Op::max] = {"max(" + kU + ", " + kV + ")", [=](double u, double v) { return away(u - v); }};
  c[Op::floor] = {"floor(4*" + kU + ") + " + kV,
                  [=](double u, double) { return away(4 * u - std::round(4 * u)); }};
  c[Op::sign] = {"sign(" + kU + ")*" + kV, [=](double u, double) { return away(u); }};
  return c;
}

double u_at(const double* p) {
  return 0.3 * p[0] + 0.2 * p[1] * p[2] + 0.1 * kParamValues[0];
}
double v_at(const double* p) {
  return 0.25 * p[1] - 0.2 * p[0] * p[2] + 0.5 * kParamValues[1] * kParamValues[1];
}

TEST(SymbolicDerivatives, EveryOperationHasADerivativeCase) {
  const auto c = cases();
#define ISOTRACE_OP_CHECK(name, spelling, arity, cost)                 \
  if (arity > 0) {                                                     \
    EXPECT_TRUE(c.count(Op::name)) << "no derivative test for " #name; \
  }
  ISOTRACE_EXPR_OPS(ISOTRACE_OP_CHECK)
#undef ISOTRACE_OP_CHECK
}

TEST(SymbolicDerivatives, EveryOperationMatchesCentralDifferences) {
  constexpr double h = 1e-5;
  for (const auto& [op, c] : cases()) {
    const SurfaceCode sc = compile_surface(c.text, kParams);
    int checked = 0;
    double worst = 0.0;
    for (const test::Point& pt : test::random_points(400, 11 + static_cast<unsigned>(op), -1, 1)) {
      if (!c.smooth_at(u_at(pt.in), v_at(pt.in))) continue;
      // Also skip points whose difference stencil would cross a kink.
      bool stencil_smooth = true;
      for (int axis = 0; axis < 3 && stencil_smooth; ++axis) {
        for (double s : {-h, h}) {
          test::Point q = pt;
          q.in[axis] += s;
          stencil_smooth = stencil_smooth && c.smooth_at(u_at(q.in), v_at(q.in));
        }
      }
      if (!stencil_smooth) continue;
      double grad[3];
      Evaluator<double>(sc.grad).run(pt.in, kParamValues, grad);
      double dfdt[2];
      Evaluator<double>(sc.f_dfdt).run(pt.in, kParamValues, dfdt);
      double along = 0.0;
      for (int axis = 0; axis < 3; ++axis) {
        test::Point lo = pt, hi = pt;
        lo.in[axis] -= h;
        hi.in[axis] += h;
        const double numeric = (test::run_double(sc.f, hi.in, kParamValues) -
                                test::run_double(sc.f, lo.in, kParamValues)) /
                               (2 * h);
        const double error = std::fabs(grad[axis] - numeric) / (1.0 + std::fabs(numeric));
        worst = std::max(worst, error);
        ASSERT_LT(error, 1e-6) << c.text << " d/d"
                               << "xyz"[axis] << " at (" << pt.in[0] << ", " << pt.in[1] << ", "
                               << pt.in[2] << "): symbolic " << grad[axis] << ", numeric "
                               << numeric << "\n  derivative: "
                               << (axis == 0   ? sc.df_dx
                                   : axis == 1 ? sc.df_dy
                                               : sc.df_dz);
        along += grad[axis] * pt.in[3 + axis];
      }
      // df/dt is grad f . d, computed in the same program as f.
      EXPECT_NEAR(dfdt[1], along, 1e-12 * (1.0 + std::fabs(along))) << c.text;
      EXPECT_EQ(dfdt[0], test::run_double(sc.f, pt.in, kParamValues)) << c.text;
      ++checked;
    }
    EXPECT_GE(checked, 100) << c.text << ": too few points checked";
    char summary[64];
    std::snprintf(summary, sizeof summary, "%d points, worst %.2e", checked, worst);
    RecordProperty(std::string(op_info(op).name), summary);
  }
}

TEST(SymbolicDerivatives, TorusGradientMatchesTheHandDerivedOne) {
  // f = (q + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2), q = x^2 + y^2 + z^2:
  // df/dx = 4x (q + R^2 - r^2) - 8 R^2 x, df/dy = 4y (q + R^2 - r^2).
  const SurfaceCode sc = compile_surface("(x^2+y^2+z^2+R^2-r^2)^2 - 4*R^2*(x^2+z^2)", {"R", "r"});
  const double params[] = {1.0, 0.4};
  for (const test::Point& pt : test::random_points(100, 5)) {
    const double x = pt.in[0], y = pt.in[1], z = pt.in[2];
    const double k = x * x + y * y + z * z + 1.0 - 0.16;
    double g[3];
    Evaluator<double>(sc.grad).run(pt.in, params, g);
    EXPECT_NEAR(g[0], 4 * x * k - 8 * x, 1e-12);
    EXPECT_NEAR(g[1], 4 * y * k, 1e-12);
    EXPECT_NEAR(g[2], 4 * z * k - 8 * z, 1e-12);
  }
}

TEST(SymbolicDerivatives, ConstantDirectionsGiveZeroAndNoWork) {
  const SurfaceCode sc = compile_surface("x^2 + sin(y)", {});
  EXPECT_EQ(sc.df_dz, "0");
  EXPECT_EQ(sc.df_dx, "2*x");
  EXPECT_EQ(sc.df_dy, "cos(y)");
  // df/dt = 2x dx + cos(y) dy: no term for z.
  EXPECT_EQ(sc.df_dt.find("dz"), std::string::npos) << sc.df_dt;
}

}  // namespace
}  // namespace isotrace::expr
