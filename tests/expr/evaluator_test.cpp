// The evaluators, the op counts and the SSA listing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/expr/print.h"
#include "common/expr/surface_code.h"
#include "expr_test_support.h"

namespace isotrace::expr {
namespace {

const char* kTorus = "(x^2+y^2+z^2+R^2-r^2)^2 - 4*R^2*(x^2+z^2)";

TEST(ExprEvaluator, FloatComputesInFloatPrecision) {
  // 1 + 1e-8 is 1 in float and not in double: the float evaluator must not widen.
  const SurfaceCode sc = compile_surface("x + 1e-8", {});
  const float in_f[kInputCount] = {1, 0, 0, 0, 0, 0};
  const double in_d[kInputCount] = {1, 0, 0, 0, 0, 0};
  float out_f;
  double out_d;
  Evaluator<float>(sc.f).run(in_f, nullptr, &out_f);
  Evaluator<double>(sc.f).run(in_d, nullptr, &out_d);
  EXPECT_EQ(out_f, 1.0f);
  EXPECT_EQ(out_d, 1.0 + 1e-8);
}

TEST(ExprEvaluator, FloatAgreesWithDoubleToFloatPrecision) {
  const std::vector<std::string> params = {"R", "r"};
  const double pd[] = {1.0, 0.4};
  const float pf[] = {1.0f, 0.4f};
  for (const char* text :
       {kTorus, "x^2 + y^2 + z^2 + sin(4x) - cos(4y) + sin(4z) - 1",
        "exp(-x^2) * atan2(y, z) + sqrt(1 + x^2) / (2 + cos(R*z)) - log(1 + y^2)",
        "pow(1 + x^2, 1.5) - tan(0.3*y) + asin(0.5*sin(z)) + acos(0.2*x)",
        "max(abs(x) - R, abs(y) - r) + min(x, z)^3"}) {
    const SurfaceCode sc = compile_surface(text, params);
    double worst = 0.0;
    for (const Program* p : {&sc.f, &sc.f_dfdt, &sc.grad}) {
      Evaluator<float> ef(*p);
      Evaluator<double> ed(*p);
      std::vector<float> of(p->outputs.size());
      std::vector<double> od(p->outputs.size());
      for (const test::Point& pt : test::random_points(500, 17)) {
        // Inputs rounded to float first, so both see the same point.
        float in_f[kInputCount];
        double in_d[kInputCount];
        for (int i = 0; i < kInputCount; ++i) {
          in_f[i] = static_cast<float>(pt.in[i]);
          in_d[i] = in_f[i];
        }
        ef.run(in_f, pf, of.data());
        ed.run(in_d, pd, od.data());
        const double scale = 1.0 + test::magnitude(*p, in_d, pd);
        for (std::size_t k = 0; k < of.size(); ++k) {
          const double error = std::fabs(of[k] - od[k]) / scale;
          worst = std::max(worst, error);
          ASSERT_LT(error, 1e-5) << text << " output " << p->output_names[k];
        }
      }
    }
    // Far above double's rounding, so the float path really rounded to float.
    EXPECT_GT(worst, 1e-9) << text;
    char worst_text[32];
    std::snprintf(worst_text, sizeof worst_text, "%.2e", worst);
    RecordProperty(text, worst_text);
  }
}

TEST(ExprOpCounts, TorusCountsEveryMultiplyAndAddOnce) {
  // x*x y*y z*z R*R r*r (5), three adds and a subtract for the inner sum (4), its square (1),
  // x^2 + z^2 reusing x*x and z*z (1), R^2 * that (1), 4 * that (1), the outer subtract (1).
  const SurfaceCode sc = compile_surface(kTorus, {"R", "r"});
  const OpCounts c = sc.f.op_counts();
  EXPECT_EQ(c.add_mul, 14);
  EXPECT_EQ(c.div + c.sqrt + c.transcendental + c.other, 0);
  // f_dfdt computes f and df/dt together: cheaper than f plus the gradient plus the dot
  // product (3 multiplies, 2 adds) done apart, because the squares and the inner sum are shared.
  EXPECT_LT(sc.f_dfdt.op_counts().total(), c.total() + sc.grad.op_counts().total() + 5);
}

TEST(ExprOpCounts, CountsByKindAndSharedWorkOnce) {
  OpCounts c = compile_surface("sqrt(x^2 + y^2) - 1", {}).f.op_counts();
  EXPECT_EQ(c.add_mul, 4);
  EXPECT_EQ(c.sqrt, 1);
  c = compile_surface("sin(x) + sin(x) + exp(y)/z + abs(z) + floor(x)", {}).f.op_counts();
  EXPECT_EQ(c.transcendental, 2);  // sin once, exp once
  EXPECT_EQ(c.div, 1);
  EXPECT_EQ(c.other, 2);
  EXPECT_EQ(c.add_mul, 4);  // 2*sin, three adds
  EXPECT_EQ(c.total(), 9);
}

TEST(ExprProgram, ReadsDirectionOnlyForDfDt) {
  const SurfaceCode sc = compile_surface(kTorus, {"R", "r"});
  EXPECT_FALSE(sc.f.reads_direction());
  EXPECT_FALSE(sc.grad.reads_direction());
  EXPECT_TRUE(sc.f_dfdt.reads_direction());
  EXPECT_EQ(sc.f_dfdt.output_names, (std::vector<std::string>{"f", "df_dt"}));
  EXPECT_EQ(sc.grad.output_names, (std::vector<std::string>{"gx", "gy", "gz"}));
}

TEST(ExprProgram, OperandsAlwaysComeBeforeTheirUse) {
  const SurfaceCode sc = compile_surface(kTorus, {"R", "r"});
  for (const Program* p : {&sc.f, &sc.f_dfdt, &sc.grad}) {
    for (std::size_t i = 0; i < p->code.size(); ++i) {
      const Instr& in = p->code[i];
      const int arity = op_info(in.op).arity;
      EXPECT_EQ(in.a >= 0, arity >= 1);
      EXPECT_EQ(in.b >= 0, arity == 2);
      EXPECT_LT(in.a, static_cast<int>(i));
      EXPECT_LT(in.b, static_cast<int>(i));
    }
  }
}

TEST(ExprProgram, ListingNamesEveryValueAndOutput) {
  const SurfaceCode sc = compile_surface("R*x^2 + 1.5", {"R"});
  EXPECT_EQ(print_program(sc.f, {"R"}),
            "v0 = param R\n"
            "v1 = input x\n"
            "v2 = const 1.5\n"  // leaves first (schedule_for_registers)
            "v3 = mul v1 v1\n"
            "v4 = mul v0 v3\n"
            "v5 = add v2 v4\n"
            "f = v5\n");
  EXPECT_EQ(print_op_counts(sc.f.op_counts()),
            "add_mul 3, div 0, sqrt 0, transcendental 0, other 0 (total 3)");
}

}  // namespace
}  // namespace isotrace::expr
