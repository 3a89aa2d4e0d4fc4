// The refiners on functions with known roots, in double, called directly as the core calls them.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/march/method_names.h"
#include "common/march/refiners.h"

namespace isotrace::core {
namespace {

struct KnownRoot {
  const char* name;
  std::function<double(double)> f, df;
  double lo, hi, root;
};

// f for the refiners, counting as the core's RayFunction does: f one evaluation, f with its
// slope two.
struct Counted {
  const KnownRoot* k;
  int* evals;
  double operator()(double x) const {
    ++*evals;
    return k->f(x);
  }
  double with_slope(double x, double& df) const {
    *evals += 2;
    df = k->df(x);
    return k->f(x);
  }
};

struct Outcome {
  Refined<double> refined;
  int evals;
};

template <Refiner F>
Outcome refine(const KnownRoot& k, double lo, double hi, double tol, int max_iter) {
  int evals = 0;
  const Counted fn{&k, &evals};
  const Bracket<double> br{lo, hi, k.f(lo), k.f(hi)};
  const Refined<double> r = RefinerRule<F>::refine(fn, br, tol, max_iter);
  return {r, evals};
}

Outcome refine(Refiner refiner, const KnownRoot& k, double tol, int max_iter = 200) {
  switch (refiner) {
#define ISOTRACE_REFINER_CASE(name) \
  case Refiner::name:               \
    return refine<Refiner::name>(k, k.lo, k.hi, tol, max_iter);
    ISOTRACE_REFINERS(ISOTRACE_REFINER_CASE)
#undef ISOTRACE_REFINER_CASE
  }
  return {};
}

const KnownRoot kKnownRoots[] = {
    {"x^3 - 2x - 5", [](double x) { return x * x * x - 2 * x - 5; },
     [](double x) { return 3 * x * x - 2; }, 2.0, 3.0, 2.0945514815423265},
    {"cos x - x", [](double x) { return std::cos(x) - x; },
     [](double x) { return -std::sin(x) - 1; }, 0.0, 1.0, 0.7390851332151607},
    {"exp(10x) - 2", [](double x) { return std::exp(10 * x) - 2; },
     [](double x) { return 10 * std::exp(10 * x); }, 0.0, 1.0, std::log(2.0) / 10.0},
    {"exp(30x) - 2 on [-1, 1]", [](double x) { return std::exp(30 * x) - 2; },
     [](double x) { return 30 * std::exp(30 * x); }, -1.0, 1.0, std::log(2.0) / 30.0},
    // Newton from the midpoint of [-1, 3] overshoots far outside: only the bracket saves it.
    {"atan(5 (x - 0.3))", [](double x) { return std::atan(5 * (x - 0.3)); },
     [](double x) { return 5 / (1 + 25 * (x - 0.3) * (x - 0.3)); }, -1.0, 3.0, 0.3},
};

// Evaluations a refiner may spend in one of its iterations (what max_iter caps): Ridders' step
// and Newton's point (two, with its slope) with its closing probe take three, Illinois' chord
// point with its probe two, the others one.
int evals_per_iteration(Refiner r) {
  if (r == Refiner::ridders || r == Refiner::newton) return 3;
  return r == Refiner::illinois ? 2 : 1;
}

TEST(Refiners, EveryRefinerConvergesToE12AndClosesItsBracketOntoTheRoot) {
  const double tol = 1e-12;
  for (const KnownRoot& k : kKnownRoots) {
    const Outcome bisection = refine(Refiner::bisection, k, tol);
    for (const std::string& name : refiner_names()) {
      SCOPED_TRACE(std::string(k.name) + ", " + name);
      const Refiner refiner = *parse_refiner(name);
      const Outcome r = refine(refiner, k, tol);
      EXPECT_NEAR(r.refined.t, k.root, tol);
      // The bracket itself closed, not only the estimate: the validity check reads its ends.
      EXPECT_LE(r.refined.bracket.hi - r.refined.bracket.lo, tol);
      EXPECT_LE(r.refined.bracket.lo, k.root + tol);
      EXPECT_GE(r.refined.bracket.hi, k.root - tol);
      EXPECT_TRUE(r.refined.bracket.lo <= r.refined.t && r.refined.t <= r.refined.bracket.hi);
      // Each of the others converges superlinearly: under bisection's 40 evaluations.
      if (refiner != Refiner::bisection) {
        EXPECT_LT(r.evals, bisection.evals);
        EXPECT_LE(r.evals, 32);
      }
      std::printf("%-26s %-9s %2d evaluations\n", k.name, name.c_str(), r.evals);
    }
  }
}

TEST(Refiners, BrentBeatsRiddersEverywhereAndIllinoisOnlyWhereTheEndsAreAlike) {
  // Order 1.8 (Brent) and 1.44 (Illinois) per evaluation, against Ridders' 1.41 at two
  // evaluations a step plus its closing probe. Illinois' weakness is a bracket whose ends' |f|
  // differ by orders of magnitude (the exponentials: 2 against 1e4 and 1e13), where its chord
  // crawls from the small end until its safeguard bisects.
  int brent = 0, ridders = 0;
  for (const KnownRoot& k : kKnownRoots) {
    brent += refine(Refiner::brent, k, 1e-12).evals;
    ridders += refine(Refiner::ridders, k, 1e-12).evals;
  }
  EXPECT_LT(brent, ridders);
  int illinois_alike = 0, ridders_alike = 0;
  for (const KnownRoot* k : {&kKnownRoots[0], &kKnownRoots[1], &kKnownRoots[4]}) {
    illinois_alike += refine(Refiner::illinois, *k, 1e-12).evals;
    ridders_alike += refine(Refiner::ridders, *k, 1e-12).evals;
  }
  EXPECT_LT(illinois_alike, ridders_alike);
  EXPECT_GT(refine(Refiner::illinois, kKnownRoots[3], 1e-12).evals,
            refine(Refiner::ridders, kKnownRoots[3], 1e-12).evals);
}

TEST(Refiners, BisectionTakesCeilLog2OfWidthOverToleranceHalvings) {
  const KnownRoot& cubic = kKnownRoots[0];
  const double widths[] = {1.0, 0.3, 0.0625, 1e-3};
  const double tols[] = {1e-5, 1e-8, 3e-7, 1e-12};
  for (double w : widths) {
    for (double tol : tols) {
      const double lo = 2.0945514815423265 - 0.37 * w;
      const Outcome r = refine<Refiner::bisection>(cubic, lo, lo + w, tol, 200);
      const int expected = int(std::ceil(std::log2(w / tol)));
      EXPECT_EQ(r.refined.iterations, expected) << "width " << w << " tol " << tol;
      EXPECT_EQ(r.evals, expected) << "one evaluation per halving";
      EXPECT_LE(r.refined.bracket.hi - r.refined.bracket.lo, tol);
      EXPECT_GT(r.refined.bracket.hi - r.refined.bracket.lo, 0.5 * tol) << "no halving too many";
    }
  }
}

TEST(Refiners, EveryRefinerStopsAtTheIterationCap) {
  for (const std::string& name : refiner_names()) {
    const Refiner refiner = *parse_refiner(name);
    for (int cap : {1, 3, 7}) {
      const Outcome r = refine(refiner, kKnownRoots[3], 1e-300, cap);
      EXPECT_LE(r.refined.iterations, cap) << name;
      EXPECT_LE(r.evals, cap * evals_per_iteration(refiner)) << name << " cap " << cap;
    }
  }
  EXPECT_EQ(refine(Refiner::bisection, kKnownRoots[0], 1e-12, 7).refined.iterations, 7);
}

TEST(Refiners, EveryRefinerKeepsTheSignChangeAndShrinksOntoAPole) {
  // 1/x across 0: every refiner closes on the pole and |f| at the ends grows (what the validity
  // check reads), while the bracket still changes sign.
  const KnownRoot pole{
      "1/x", [](double x) { return 1.0 / x; }, [](double x) { return -1.0 / (x * x); }, -0.3, 0.7,
      0.0};
  for (const std::string& name : refiner_names()) {
    const Outcome r = refine(*parse_refiner(name), pole, 1e-6, 200);
    EXPECT_LE(r.refined.bracket.hi - r.refined.bracket.lo, 1e-6) << name;
    EXPECT_NEAR(r.refined.t, 0.0, 1e-6) << name;
    EXPECT_TRUE(sign_change(r.refined.bracket.f_lo, r.refined.bracket.f_hi)) << name;
    EXPECT_GT(std::fmax(std::fabs(r.refined.bracket.f_lo), std::fabs(r.refined.bracket.f_hi)), 1e5)
        << name;
  }
}

TEST(Refiners, NewtonWithAWrongSlopeStillConvergesByBisection) {
  // A slope of the wrong sign points every Newton step away from the root: out of the bracket
  // (a bisection step instead) or, inside it, each at most half the step before last, so the
  // bracket still closes, at no worse than half bisection's pace, and never loses the root.
  KnownRoot lying = kKnownRoots[0];
  lying.df = [](double x) { return -(3 * x * x - 2); };
  const Outcome r = refine(Refiner::newton, lying, 1e-10);
  EXPECT_NEAR(r.refined.t, lying.root, 1e-10);
  EXPECT_LE(r.refined.bracket.hi - r.refined.bracket.lo, 1e-10);
  EXPECT_LE(r.refined.iterations, 2 * int(std::ceil(std::log2(1.0 / 1e-10))));
}

TEST(Refiners, IllinoisClosesBothEndsWherePlainRegulaFalsiKeepsOne) {
  // exp(10 x) - 2 is convex on [0, 1]: plain regula falsi would keep hi = 1 for ever, leaving
  // a bracket about 0.93 wide. The halved weights pull the chord past the root.
  const Outcome r = refine(Refiner::illinois, kKnownRoots[2], 1e-12);
  EXPECT_LT(r.refined.bracket.hi, 0.08);
  EXPECT_LE(r.refined.bracket.hi - r.refined.bracket.lo, 1e-12);
}

}  // namespace
}  // namespace isotrace::core
