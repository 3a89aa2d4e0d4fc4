// The refiners on functions with known roots, in double, called directly as the core calls them.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/march/refiners.h"

namespace isotrace::core {
namespace {

struct Counted {
  std::function<double(double)> f;
  int* evals;
  double operator()(double x) const {
    ++*evals;
    return f(x);
  }
};

struct Outcome {
  Refined<double> refined;
  int evals;
};

template <Refiner F>
Outcome refine(const std::function<double(double)>& f, double lo, double hi, double tol,
               int max_iter = 200) {
  int evals = 0;
  const Counted fn{f, &evals};
  const Bracket<double> br{lo, hi, f(lo), f(hi)};
  const Refined<double> r = RefinerRule<F>::refine(fn, br, tol, max_iter);
  return {r, evals};
}

struct KnownRoot {
  const char* name;
  std::function<double(double)> f;
  double lo, hi, root;
};

const KnownRoot kKnownRoots[] = {
    {"x^3 - 2x - 5", [](double x) { return x * x * x - 2 * x - 5; }, 2.0, 3.0, 2.0945514815423265},
    {"cos x - x", [](double x) { return std::cos(x) - x; }, 0.0, 1.0, 0.7390851332151607},
    {"exp(10x) - 2", [](double x) { return std::exp(10 * x) - 2; }, 0.0, 1.0, std::log(2.0) / 10.0},
    {"exp(30x) - 2 on [-1, 1]", [](double x) { return std::exp(30 * x) - 2; }, -1.0, 1.0,
     std::log(2.0) / 30.0},
};

TEST(Refiners, RiddersConvergesToE12InFewerEvaluationsThanBisection) {
  const double tol = 1e-12;
  for (const KnownRoot& k : kKnownRoots) {
    SCOPED_TRACE(k.name);
    const Outcome ridders = refine<Refiner::ridders>(k.f, k.lo, k.hi, tol);
    const Outcome bisection = refine<Refiner::bisection>(k.f, k.lo, k.hi, tol);
    EXPECT_NEAR(ridders.refined.t, k.root, tol);
    EXPECT_NEAR(bisection.refined.t, k.root, tol);
    // The bracket itself closed, not only the estimate: the validity check reads its ends.
    EXPECT_LE(ridders.refined.bracket.hi - ridders.refined.bracket.lo, tol);
    EXPECT_LE(ridders.refined.bracket.lo, k.root + tol);
    EXPECT_GE(ridders.refined.bracket.hi, k.root - tol);
    EXPECT_LT(ridders.evals, bisection.evals);
    // Ridders' order sqrt(2) per evaluation: well under half of bisection's 40.
    EXPECT_LE(ridders.evals, 16);
    std::printf("%-26s ridders %2d evaluations, bisection %2d\n", k.name, ridders.evals,
                bisection.evals);
  }
}

TEST(Refiners, BisectionTakesCeilLog2OfWidthOverToleranceHalvings) {
  const auto cubic = kKnownRoots[0].f;
  const double widths[] = {1.0, 0.3, 0.0625, 1e-3};
  const double tols[] = {1e-5, 1e-8, 3e-7, 1e-12};
  for (double w : widths) {
    for (double tol : tols) {
      const double lo = 2.0945514815423265 - 0.37 * w;
      const Outcome r = refine<Refiner::bisection>(cubic, lo, lo + w, tol);
      const int expected = int(std::ceil(std::log2(w / tol)));
      EXPECT_EQ(r.refined.iterations, expected) << "width " << w << " tol " << tol;
      EXPECT_EQ(r.evals, expected) << "one evaluation per halving";
      EXPECT_LE(r.refined.bracket.hi - r.refined.bracket.lo, tol);
      EXPECT_GT(r.refined.bracket.hi - r.refined.bracket.lo, 0.5 * tol) << "no halving too many";
    }
  }
}

TEST(Refiners, BothStopAtTheIterationCap) {
  const auto cubic = kKnownRoots[0].f;
  EXPECT_EQ(refine<Refiner::bisection>(cubic, 2.0, 3.0, 1e-12, 7).refined.iterations, 7);
  EXPECT_LE(refine<Refiner::ridders>(cubic, 2.0, 3.0, 1e-300, 3).evals, 3 * 3);
}

TEST(Refiners, BracketKeepsTheSignChangeAndShrinksOntoAPole) {
  // 1/x across 0: both refiners close on the pole and |f| at the ends grows (what the validity
  // check reads), while the bracket still changes sign.
  const auto pole = [](double x) { return 1.0 / x; };
  for (const Outcome& r : {refine<Refiner::bisection>(pole, -0.3, 0.7, 1e-6),
                           refine<Refiner::ridders>(pole, -0.3, 0.7, 1e-6)}) {
    EXPECT_LE(r.refined.bracket.hi - r.refined.bracket.lo, 1e-6);
    EXPECT_NEAR(r.refined.t, 0.0, 1e-6);
    EXPECT_TRUE(sign_change(r.refined.bracket.f_lo, r.refined.bracket.f_hi));
    EXPECT_GT(std::fmax(std::fabs(r.refined.bracket.f_lo), std::fabs(r.refined.bracket.f_hi)), 1e5);
  }
}

}  // namespace
}  // namespace isotrace::core
