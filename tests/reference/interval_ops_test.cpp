// Every interval op encloses the real function: at many random sub-intervals the function,
// sampled densely (ends included), stays inside, and where it is not defined (NaN, or +-inf
// from a pole) the result says "maybe undefined". Where the op is continuous the result is
// also checked not to be much wider than the samples, so that "the entire line" cannot pass.
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/interval/directed.h"
#include "common/interval/interval_ops.h"
#include "common/interval/rounding.h"

namespace isotrace::interval {
namespace {

using Unary = std::function<double(double)>;
using UnaryI = std::function<IntervalValue(const IntervalValue&)>;
using Binary = std::function<double(double, double)>;
using BinaryI = std::function<IntervalValue(const IntervalValue&, const IntervalValue&)>;

constexpr int kIntervals = 3000;
constexpr int kSamples = 200;

// A random interval centred in [-range, range] with a log-uniform width from 1e-12 to
// `max_width`: narrow ones test rounding, wide ones test extrema and poles.
Interval random_interval(std::mt19937_64& rng, double range, double max_width) {
  std::uniform_real_distribution<double> c(-range, range), lw(-12.0, std::log10(max_width));
  const double mid = c(rng), w = std::pow(10.0, lw(rng));
  return {mid - 0.5 * w, mid + 0.5 * w};
}

std::vector<double> samples(Interval x, int n) {
  std::vector<double> s{x.lo, x.hi};
  // Clamped: lo + width * k / n can round past hi, and a point outside x need not be enclosed.
  for (int k = 1; k < n; ++k) s.push_back(std::min(x.hi, x.lo + (x.hi - x.lo) * k / n));
  return s;
}

// Whether one sample value is enclosed: a defined value must lie in a piece, and an undefined
// one (NaN, or +-inf from a pole) needs the "maybe undefined" flag.
bool encloses(const IntervalValue& r, double v) {
  if (std::isnan(v) || std::isinf(v)) return r.maybe_undefined();
  return r.may_contain(v);
}

void report_miss(const IntervalValue& r, double v, const std::string& what) {
  const Interval h = r.hull();
  ADD_FAILURE() << what << " = " << v << " not enclosed (hull [" << h.lo << ", " << h.hi << "], "
                << r.count() << " pieces, maybe undefined " << r.maybe_undefined() << ")";
}

struct UnaryCase {
  std::string name;
  Unary f;
  UnaryI fi;
  double range, max_width;
  bool continuous;  // check tightness too
};

void check_unary(const UnaryCase& c, unsigned seed) {
  std::mt19937_64 rng(seed);
  int failures = 0;
  for (int n = 0; n < kIntervals && failures < 5; ++n) {
    const Interval x = random_interval(rng, c.range, c.max_width);
    const IntervalValue r = c.fi(IntervalValue(x));
    double smin = INFINITY, smax = -INFINITY;
    bool all_defined = true;
    for (double v : samples(x, kSamples)) {
      const double fv = c.f(v);
      if (!encloses(r, fv) && failures++ < 5)
        report_miss(r, fv, c.name + "(" + std::to_string(v) + ")");
      if (std::isfinite(fv)) {
        smin = std::min(smin, fv);
        smax = std::max(smax, fv);
      } else {
        all_defined = false;
      }
    }
    if (c.continuous && all_defined && !r.maybe_undefined()) {
      // Sampling at 200 points misses at most a sliver of the true range near an extremum.
      const Interval h = r.hull();
      const double slack = 0.01 * (smax - smin) + 1e-12 * (1.0 + std::fabs(smin) + std::fabs(smax));
      EXPECT_GE(h.lo, smin - slack) << c.name << " too wide on [" << x.lo << ", " << x.hi << "]";
      EXPECT_LE(h.hi, smax + slack) << c.name << " too wide on [" << x.lo << ", " << x.hi << "]";
    }
  }
  EXPECT_EQ(failures, 0) << c.name;
}

TEST(IntervalOps, EveryUnaryOpEnclosesTheFunctionOnRandomIntervals) {
  const std::vector<UnaryCase> cases = {
      {"neg", [](double x) { return -x; }, neg, 10, 10, true},
      {"sin", [](double x) { return std::sin(x); }, sin, 50, 20, true},
      {"sin_far", [](double x) { return std::sin(x); }, sin, 1e4, 5, true},
      {"cos", [](double x) { return std::cos(x); }, cos, 50, 20, true},
      {"cos_far", [](double x) { return std::cos(x); }, cos, 1e4, 5, true},
      {"tan", [](double x) { return std::tan(x); }, tan, 10, 4, false},
      {"asin", [](double x) { return std::asin(x); }, asin, 1.5, 1.5, true},
      {"acos", [](double x) { return std::acos(x); }, acos, 1.5, 1.5, true},
      {"atan", [](double x) { return std::atan(x); }, atan, 20, 20, true},
      {"exp", [](double x) { return std::exp(x); }, exp, 20, 10, true},
      // log(0) is -inf under IEEE; for the reference it is a pole, i.e. undefined.
      {"log", [](double x) { return std::log(x); }, log, 3, 5, true},
      {"sqrt", [](double x) { return std::sqrt(x); }, sqrt, 3, 5, true},
      {"abs", [](double x) { return std::fabs(x); }, abs, 5, 5, true},
      {"floor", [](double x) { return std::floor(x); }, floor, 5, 3, false},
      {"sign", [](double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }, sign, 1, 2, false},
      {"square", [](double x) { return x * x; }, square, 3, 5, true},
  };
  unsigned seed = 1;
  for (const auto& c : cases) check_unary(c, seed++);
}

struct BinaryCase {
  std::string name;
  Binary f;
  BinaryI fi;
  double range_a, width_a, range_b, width_b;
  bool continuous;
};

void check_binary(const BinaryCase& c, unsigned seed) {
  std::mt19937_64 rng(seed);
  int failures = 0;
  for (int n = 0; n < kIntervals / 4 && failures < 5; ++n) {
    const Interval a = random_interval(rng, c.range_a, c.width_a);
    const Interval b = random_interval(rng, c.range_b, c.width_b);
    const IntervalValue r = c.fi(IntervalValue(a), IntervalValue(b));
    double smin = INFINITY, smax = -INFINITY;
    bool all_defined = true;
    for (double x : samples(a, 40))
      for (double y : samples(b, 40)) {
        const double fv = c.f(x, y);
        if (!encloses(r, fv) && failures++ < 5)
          report_miss(r, fv, c.name + "(" + std::to_string(x) + ", " + std::to_string(y) + ")");
        if (std::isfinite(fv)) {
          smin = std::min(smin, fv);
          smax = std::max(smax, fv);
        } else {
          all_defined = false;
        }
      }
    if (c.continuous && all_defined && !r.maybe_undefined() && !r.maybe_discontinuous()) {
      const Interval h = r.hull();
      const double slack = 0.05 * (smax - smin) + 1e-12 * (1.0 + std::fabs(smin) + std::fabs(smax));
      EXPECT_GE(h.lo, smin - slack) << c.name;
      EXPECT_LE(h.hi, smax + slack) << c.name;
    }
  }
  EXPECT_EQ(failures, 0) << c.name;
}

TEST(IntervalOps, EveryBinaryOpEnclosesTheFunctionOnRandomBoxes) {
  const std::vector<BinaryCase> cases = {
      {"add", [](double x, double y) { return x + y; }, add, 10, 10, 10, 10, true},
      {"sub", [](double x, double y) { return x - y; }, sub, 10, 10, 10, 10, true},
      {"mul", [](double x, double y) { return x * y; }, mul, 10, 10, 10, 10, true},
      {"div", [](double x, double y) { return x / y; }, div, 5, 5, 2, 3, false},
      {"pow_real", [](double x, double y) { return std::pow(x, y); }, pow, 2, 4, 2, 3, true},
      {"atan2", [](double y, double x) { return std::atan2(y, x); }, atan2, 2, 3, 2, 3, false},
      {"min", [](double x, double y) { return std::fmin(x, y); }, min, 5, 5, 5, 5, true},
      {"max", [](double x, double y) { return std::fmax(x, y); }, max, 5, 5, 5, 5, true},
  };
  unsigned seed = 100;
  for (const auto& c : cases) check_binary(c, seed++);
}

TEST(IntervalOps, PowEnclosesIntegerAndRealExponentsAcrossZero) {
  // Point exponents: the integer power is defined for a negative base, a real one is not.
  for (double n : {-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0, 5.0, 0.5, 1.5, -0.5, -2.5}) {
    const UnaryCase c{"pow(x, " + std::to_string(n) + ")",
                      [n](double x) { return std::pow(x, n); },
                      [n](const IntervalValue& x) { return pow(x, IntervalValue::point(n)); },
                      3,
                      5,
                      n != std::floor(n) || n > 0};
    check_unary(c, 7);
  }
}

TEST(IntervalOps, WideSinAndCosReachTheirExtremaExactly) {
  const IntervalValue s = sin(IntervalValue({0.0, 7.0}));
  EXPECT_EQ(s.hull().lo, -1.0);
  EXPECT_EQ(s.hull().hi, 1.0);
  const IntervalValue near_max = sin(IntervalValue({1.5, 1.6}));  // pi/2 inside
  EXPECT_EQ(near_max.hull().hi, 1.0);
  EXPECT_LT(near_max.hull().lo, std::sin(1.5));
  EXPECT_GT(near_max.hull().lo, std::sin(1.5) - 1e-14);
  const IntervalValue c = cos(IntervalValue({3.0, 3.3}));  // pi inside: minimum -1
  EXPECT_EQ(c.hull().lo, -1.0);
  EXPECT_NEAR(c.hull().hi, std::max(std::cos(3.0), std::cos(3.3)), 1e-14);
  EXPECT_TRUE(c.continuous_and_defined());
}

TEST(IntervalOps, TanOverOnePoleKeepsTheGapBetweenItsTwoBranches) {
  // tan on [1.5, 1.7] runs up to +inf before pi/2 and up from -inf after it: 2 is in the gap.
  const IntervalValue t = tan(IntervalValue({1.5, 1.7}));
  EXPECT_EQ(t.count(), 2);
  EXPECT_FALSE(t.may_contain(2.0));
  EXPECT_FALSE(t.may_contain(0.0));
  EXPECT_TRUE(t.may_contain(100.0));
  EXPECT_TRUE(t.may_contain(-100.0));
  EXPECT_TRUE(t.maybe_undefined());
  EXPECT_TRUE(t.maybe_discontinuous());
  // Over two poles every value is taken.
  const IntervalValue wide = tan(IntervalValue({1.0, 5.0}));
  EXPECT_TRUE(wide.may_contain(2.0));
  // Away from poles tan is monotone and tight.
  const IntervalValue calm = tan(IntervalValue({0.1, 0.2}));
  EXPECT_TRUE(calm.continuous_and_defined());
  EXPECT_NEAR(calm.hull().lo, std::tan(0.1), 1e-15);
  EXPECT_NEAR(calm.hull().hi, std::tan(0.2), 1e-15);
}

TEST(IntervalOps, DivisionByAnIntervalContainingZeroGivesTwoPiecesAndNoZero) {
  const IntervalValue q = div(IntervalValue::point(1.0), IntervalValue({-1.0, 2.0}));
  EXPECT_EQ(q.count(), 2);
  EXPECT_FALSE(q.may_contain(0.0));
  EXPECT_FALSE(q.may_contain(0.4));
  EXPECT_TRUE(q.may_contain(0.5));
  EXPECT_TRUE(q.may_contain(-1.0));
  EXPECT_TRUE(q.maybe_undefined());
  EXPECT_TRUE(q.maybe_discontinuous());
  // 0 / [-1, 1]: anything near 0 / 0; x / 0: nothing at all.
  EXPECT_TRUE(div(IntervalValue({-1.0, 1.0}), IntervalValue({-1.0, 1.0})).may_contain(1e300));
  EXPECT_TRUE(div(IntervalValue::point(1.0), IntervalValue::point(0.0)).certainly_undefined());
}

TEST(IntervalOps, FloorOverOneJumpIsTwoValuesWithNothingBetween) {
  const IntervalValue f = sub(floor(IntervalValue({0.9, 1.1})), IntervalValue::point(0.5));
  EXPECT_FALSE(f.may_contain(0.0));
  EXPECT_TRUE(f.may_contain(-0.5));
  EXPECT_TRUE(f.may_contain(0.5));
  EXPECT_TRUE(f.maybe_discontinuous());
  EXPECT_FALSE(f.maybe_undefined());
}

TEST(IntervalOps, SqrtAndLogFlagTheirDomainEdges) {
  const IntervalValue s = sqrt(IntervalValue({-1.0, 4.0}));
  EXPECT_TRUE(s.maybe_undefined());
  EXPECT_EQ(s.hull().lo, 0.0);
  EXPECT_GE(s.hull().hi, 2.0);
  EXPECT_LT(s.hull().hi, 2.0 + 1e-15);
  EXPECT_TRUE(sqrt(IntervalValue({-2.0, -1.0})).certainly_undefined());
  EXPECT_TRUE(sqrt(IntervalValue({0.0, 1.0})).continuous_and_defined());
  const IntervalValue l = log(IntervalValue({0.0, 1.0}));
  EXPECT_TRUE(l.maybe_undefined());  // log(0) is a pole
  EXPECT_EQ(l.hull().lo, -INFINITY);
  EXPECT_TRUE(log(IntervalValue({-1.0, 0.0})).certainly_undefined());
  // fmin(NaN, y) = y: min(sqrt(x), 1) is defined everywhere.
  const IntervalValue m = min(sqrt(IntervalValue({-1.0, 4.0})), IntervalValue::point(1.0));
  EXPECT_FALSE(m.maybe_undefined());
  EXPECT_TRUE(m.may_contain(1.0));
}

TEST(IntervalOps, ArithmeticBoundsEncloseTheExactResult) {
  // fma gives the exact error of a product: the interval must lie on both sides of p + e.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int n = 0; n < 100000; ++n) {
    const double a = u(rng), b = u(rng);
    const double p = a * b, e = std::fma(a, b, -p);
    const Interval r = mul(IntervalValue::point(a), IntervalValue::point(b)).hull();
    EXPECT_TRUE(r.lo <= p && p <= r.hi);
    if (e > 0) {
      EXPECT_GT(r.hi, p);
    }
    if (e < 0) {
      EXPECT_LT(r.lo, p);
    }
    // Two-sum: the exact error of a sum.
    const double s = a + b, bb = s - a, err = (a - (s - bb)) + (b - bb);
    const Interval rs = add(IntervalValue::point(a), IntervalValue::point(b)).hull();
    if (err > 0) {
      EXPECT_GT(rs.hi, s);
    }
    if (err < 0) {
      EXPECT_LT(rs.lo, s);
    }
  }
}

// The exact error of each directed operation, from fma (exact in any conforming libm): the
// rounded-down result is never above the exact one, the rounded-up never below, they are at
// most one ulp apart, and equal exactly when the operation is exact.
TEST(IntervalOps, DirectedRoundingStepsOnlyWhereTheExactResultLies) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-10.0, 10.0), e(-25.0, 25.0);
  auto check = [](double down, double up, double nearest, int exact_side, const char* what) {
    // exact_side: sign of (exact - nearest).
    EXPECT_LE(down, up) << what;
    EXPECT_TRUE(down == nearest || down == next_down(nearest)) << what;
    EXPECT_TRUE(up == nearest || up == next_up(nearest)) << what;
    EXPECT_EQ(down < nearest, exact_side < 0) << what;
    EXPECT_EQ(up > nearest, exact_side > 0) << what;
  };
  auto sgn = [](double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); };
  for (int n = 0; n < 100000; ++n) {
    // Mixed magnitudes, and sometimes small integers, whose results are often exact.
    double a = u(rng) * std::pow(2.0, e(rng)), b = u(rng) * std::pow(2.0, e(rng));
    if (n % 4 == 0) a = std::round(u(rng)), b = std::round(u(rng));
    const double s = a + b;
    // The exact sum in 113-bit __float128 (exponents differ by < 60 bits here).
    const __float128 exact_sum = (__float128)a + (__float128)b;
    check(add_down(a, b), add_up(a, b), s,
          exact_sum > (__float128)s ? 1 : (exact_sum < (__float128)s ? -1 : 0), "add");
    const double p = a * b;
    check(mul_down(a, b), mul_up(a, b), p, sgn(std::fma(a, b, -p)), "mul");
    if (b != 0.0) {
      const double q = a / b;
      // a / b - q = (a - q b) / b
      check(div_down(a, b), div_up(a, b), q, sgn(-std::fma(q, b, -a)) * sgn(b), "div");
    }
    const double x = std::fabs(a), r = std::sqrt(x);
    check(sqrt_down(x), sqrt_up(x), r, sgn(-std::fma(r, r, -x)), "sqrt");
  }
  EXPECT_EQ(add_down(0.0, 0.0), 0.0);
  EXPECT_EQ(sqrt_down(4.0), 2.0);
  EXPECT_EQ(div_up(1.0, 4.0), 0.25);
}

TEST(IntervalOps, NextUpAndDownStepOneUlp) {
  EXPECT_EQ(next_up(1.0), std::nextafter(1.0, 2.0));
  EXPECT_EQ(next_down(1.0), std::nextafter(1.0, 0.0));
  EXPECT_EQ(next_up(-1.0), std::nextafter(-1.0, 0.0));
  EXPECT_EQ(next_up(0.0), std::nextafter(0.0, 1.0));
  EXPECT_EQ(next_up(-0.0), std::nextafter(0.0, 1.0));
  EXPECT_EQ(next_down(0.0), -std::nextafter(0.0, 1.0));
  EXPECT_EQ(next_up(INFINITY), INFINITY);
  EXPECT_EQ(next_down(INFINITY), std::numeric_limits<double>::max());
  EXPECT_EQ(next_down(-INFINITY), -INFINITY);
}

}  // namespace
}  // namespace isotrace::interval
