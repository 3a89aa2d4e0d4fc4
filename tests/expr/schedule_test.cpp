// The order of generated programs (common/expr/schedule.cpp): few values live at once, the
// same values bit for bit.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "common/expr/surface_code.h"

namespace isotrace::expr {
namespace {

// A sum of k Gaussians along x, as blobby-75 is of 75: f = sum exp(-4((x - i)^2 + y^2)) - 0.5.
std::string gaussians(int k) {
  std::string f;
  for (int i = 0; i < k; ++i) f += "exp(-4*((x - " + std::to_string(i) + ")^2 + y^2 + z^2)) + ";
  return f + "(-0.5)";
}

// The sum of k exponentials of x, in the order the graph's ids gave before scheduling: every
// exponential first, then the additions (k values live before the first addition).
Program exponentials_then_sum(int k) {
  Program p;
  p.code.push_back({Op::input, -1, -1, 0.0, int(Input::x)});
  for (int i = 0; i < k; ++i) {
    p.code.push_back({Op::constant, -1, -1, double(i + 1)});
    const int c = int(p.code.size()) - 1;
    p.code.push_back({Op::mul, c, 0});
    p.code.push_back({Op::exp, int(p.code.size()) - 1});
  }
  int sum = 3;  // the first exponential
  for (int i = 1; i < k; ++i) {
    p.code.push_back({Op::add, sum, 3 + 3 * i});
    sum = int(p.code.size()) - 1;
  }
  p.outputs = {sum};
  p.output_names = {"f"};
  return p;
}

template <class R>
R run(const Program& p, R x) {
  const R in[kInputCount] = {x, R(0.25), R(-0.5), R(0.6), R(0), R(0.8)};
  R out[3] = {};
  Evaluator<R>(p).run(in, nullptr, out);
  return out[0];
}

TEST(ExprSchedule, AnExponentialIsSummedBeforeTheNextIsComputed) {
  const Program before = exponentials_then_sum(40);
  EXPECT_EQ(max_live_values(before), 40);
  const Program after = schedule_for_registers(before);
  EXPECT_EQ(after.code.size(), before.code.size());
  EXPECT_LE(max_live_values(after), 3) << "an exponential, its argument, the running sum";
  // Operands before their use, and the same numbers, bit for bit, in both precisions.
  for (std::size_t i = 0; i < after.code.size(); ++i) {
    EXPECT_LT(after.code[i].a, int(i));
    EXPECT_LT(after.code[i].b, int(i));
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int s = 0; s < 50; ++s) {
    const double x = u(rng);
    EXPECT_EQ(run<float>(after, float(x)), run<float>(before, float(x))) << x;
    EXPECT_EQ(run<double>(after, x), run<double>(before, x)) << x;
  }
}

// f_dfdt and the gradient reuse each term's exponential: compiled in the graph's order they held
// all k of them across the rest of f (blobby-75: 255 registers). In the scheduled order what is
// live does not grow with the number of terms.
TEST(ExprSchedule, TheDerivativesOfASumOfTermsKeepFewValuesLiveWhateverItsLength) {
  for (int k : {10, 40}) {
    const SurfaceCode sc = compile_surface(gaussians(k), {});
    EXPECT_LE(max_live_values(sc.f), 4) << k << " terms";
    EXPECT_LE(max_live_values(sc.f_dfdt), 12) << k << " terms";
    EXPECT_LE(max_live_values(sc.grad), 12) << k << " terms";
  }
}

TEST(ExprSchedule, ValuesReadByNothingAndOutputsAreCountedAsTheyLive) {
  Program p;
  p.code = {{Op::input, -1, -1, 0.0, int(Input::x)}, {Op::exp, 0}, {Op::sin, 0}, {Op::cos, 0}};
  p.outputs = {3};
  // exp and sin are read by nothing: each is dead once made; cos is the output.
  EXPECT_EQ(max_live_values(p), 1);
  p.outputs = {1, 3};
  EXPECT_EQ(max_live_values(p), 2);
}

}  // namespace
}  // namespace isotrace::expr
