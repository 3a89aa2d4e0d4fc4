// The certified first-root search on rays with known answers.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/expr/surface_code.h"
#include "common/reference/root_search.h"

namespace isotrace::reference {
namespace {

using Vec = std::array<double, 3>;

// One surface and one ray, the search run from t0 to t1.
struct RayCase {
  expr::SurfaceCode code;
  std::vector<double> params;
  RayFunction fn;
  RayCase(const std::string& f, Vec o, Vec d, std::vector<std::string> names = {},
          std::vector<double> values = {})
      : code(expr::compile_surface(f, names)), params(std::move(values)), fn(code, params.data()) {
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    fn.set_ray(o, {d[0] / len, d[1] / len, d[2] / len});
  }
  RootSearchResult search(double t0, double t1, double tol = 1e-10, std::uint32_t budget = 100000) {
    fn.reset_evaluations();
    return first_root(fn, t0, t1, {tol, budget});
  }
};

double mid(const RootSearchResult& r) {
  return 0.5 * (r.t_lo + r.t_hi);
}

TEST(RootSearch, FindsTheNearRootOfASphereWithin1e9OfTheClosedForm) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  int roots = 0;
  for (int n = 0; n < 2000; ++n) {
    // From a point at distance 3 towards a random point of the ball of radius 1.3.
    Vec o{g(rng), g(rng), g(rng)}, p{g(rng), g(rng), g(rng)};
    const double lo = std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
    const double lp = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& v : o) v *= 3.0 / lo;
    for (double& v : p) v *= 1.3 * std::cbrt(std::uniform_real_distribution<double>()(rng)) / lp;
    RayCase c("x^2 + y^2 + z^2 - 1", o, {p[0] - o[0], p[1] - o[1], p[2] - o[2]});
    // |o + t d|^2 = 1 with unit d: t = -b - sqrt(b^2 - (|o|^2 - 1)), in long double.
    const Vec d = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
    const long double ld = std::sqrt((long double)(d[0] * d[0]) + d[1] * d[1] + d[2] * d[2]);
    long double b = 0, oo = 0;
    for (int k = 0; k < 3; ++k) {
      b += (long double)o[k] * (d[k] / ld);
      oo += (long double)o[k] * o[k];
    }
    const long double disc = b * b - (oo - 1);
    const RootSearchResult r = c.search(0.0, 6.0);
    if (disc > 1e-6) {
      ASSERT_EQ(r.status, RootStatus::root) << "ray " << n;
      EXPECT_NEAR(mid(r), double(-b - std::sqrt(disc)), 1e-9) << "ray " << n;
      EXPECT_LE(r.t_hi - r.t_lo, 6e-10);
      ++roots;
    } else if (disc < -1e-6) {
      EXPECT_EQ(r.status, RootStatus::none) << "ray " << n;
    } else {
      EXPECT_NE(r.status, RootStatus::none) << "a near-tangent ray must not be certified empty";
    }
  }
  EXPECT_GT(roots, 1000);
}

// f along the ray in long double, for an independent first sign change.
long double torus_f(long double x, long double y, long double z) {
  const long double R = 1.0L, r = 0.4L;
  const long double q = x * x + y * y + z * z + R * R - r * r;
  return q * q - 4 * R * R * (x * x + z * z);
}

TEST(RootSearch, TorusRootIsNeverAfterASignChangeAndMatchesItWhereOneIsClear) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0, uncertain = 0;
  for (int n = 0; n < 400; ++n) {
    const Vec o{3.0 * u(rng), 2.0 + u(rng), 4.0};
    const Vec p{1.4 * u(rng), 0.5 * u(rng), 1.4 * u(rng)};
    const Vec d{p[0] - o[0], p[1] - o[1], p[2] - o[2]};
    RayCase c("(x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4*R^2*(x^2 + z^2)", o, d, {"R", "r"}, {1.0, 0.4});
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    auto f = [&](long double t) {
      return torus_f(o[0] + t * (d[0] / len), o[1] + t * (d[1] / len), o[2] + t * (d[2] / len));
    };
    // First sign change on a fine grid, then bisection in long double.
    long double ts = -1, prev = f(0.0L);
    for (int k = 1; k <= 80000 && ts < 0; ++k) {
      const long double t = 8.0L * k / 80000, v = f(t);
      if ((v < 0) != (prev < 0)) {
        long double a = 8.0L * (k - 1) / 80000, b = t;
        for (int it = 0; it < 80; ++it) {
          const long double m = (a + b) / 2;
          ((f(m) < 0) == (f(a) < 0) ? a : b) = m;
        }
        ts = (a + b) / 2;
      }
      prev = v;
    }
    const RootSearchResult r = c.search(0.0, 8.0);
    if (r.status == RootStatus::uncertain) {
      ++uncertain;
      continue;
    }
    if (ts < 0) continue;  // no clear sign change: the reference may still find a double root
    ASSERT_EQ(r.status, RootStatus::root) << "ray " << n << " sign change at " << double(ts);
    // A certified root is the first root: a sign change can never precede it.
    EXPECT_LE(mid(r), double(ts) + 1e-9);
    // Where the reference's root is the same sign change (no tangency in front), they agree.
    if (std::fabs(mid(r) - double(ts)) < 1e-3) {
      EXPECT_NEAR(mid(r), double(ts), 1e-9);
      ++compared;
    }
  }
  EXPECT_GT(compared, 150);
  EXPECT_LT(uncertain, 4);
}

TEST(RootSearch, TanMinusTwoHasRootsAtAtan2PlusKPiAndNoneAtItsPoles) {
  const double pi = 3.14159265358979323846;
  // Start just past each root (so a pole comes first), and just past each pole.
  for (double x0 : {1.2, -1.9, -5.0, 1.6, -1.5, 4.3}) {
    for (Vec d : {Vec{1, 0, 0}, Vec{0.6, 0.8, 0.0}}) {
      RayCase c("tan(x) - 2", {x0, 0.0, 0.0}, d);
      const RootSearchResult r = c.search(0.0, 7.0);
      ASSERT_EQ(r.status, RootStatus::root) << "x0 " << x0;
      const double k = std::ceil((x0 - std::atan(2.0)) / pi);
      const double x_root = std::atan(2.0) + k * pi;
      const double dx = d[0] / std::sqrt(d[0] * d[0] + d[1] * d[1]);
      EXPECT_NEAR(mid(r), (x_root - x0) / dx, 1e-9) << "x0 " << x0 << " dx " << dx;
    }
  }
}

TEST(RootSearch, FloorMinusHalfHasNoRootAnywhere) {
  RayCase c("floor(x) - 0.5", {-5.0, 0.0, 0.0}, {1.0, 0.1, 0.0});
  const RootSearchResult r = c.search(0.0, 10.0);
  EXPECT_EQ(r.status, RootStatus::none);
  EXPECT_LT(c.fn.evaluations(), 2000u);  // each jump is excluded at once by its two values
}

TEST(RootSearch, ReciprocalPoleIsASignChangeButNotARoot) {
  RayCase c("1/(x - 1)", {-2.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  EXPECT_EQ(c.search(0.0, 6.0).status, RootStatus::none);
  RayCase d("1/(x - 1) - 2", {-2.0, 0.0, 0.0}, {1.0, 0.0, 0.0});  // root at x = 1.5
  const RootSearchResult r = d.search(0.0, 6.0);
  ASSERT_EQ(r.status, RootStatus::root);
  EXPECT_NEAR(mid(r), 3.5, 1e-9);
}

TEST(RootSearch, DomainEdgesOfSqrtAndLogAreNotRoots) {
  RayCase a("sqrt(x) - 1", {-3.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  const RootSearchResult ra = a.search(0.0, 8.0);
  ASSERT_EQ(ra.status, RootStatus::root);
  EXPECT_NEAR(mid(ra), 4.0, 1e-9);
  RayCase b("sqrt(x) + 1", {-3.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  EXPECT_EQ(b.search(0.0, 8.0).status, RootStatus::none);
  RayCase l("log(x)", {-3.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  const RootSearchResult rl = l.search(0.0, 8.0);
  ASSERT_EQ(rl.status, RootStatus::root);
  EXPECT_NEAR(mid(rl), 4.0, 1e-9);
  // sqrt(-x^2) is defined only at x = 0, where it is 0: no interval around it is certain.
  RayCase s("sqrt(-x^2)", {-3.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  EXPECT_NE(s.search(0.0, 8.0).status, RootStatus::root);
}

TEST(RootSearch, DoubleRootIsReportedUncertainAtItsPlaceNeverMissed) {
  RayCase c("(x - 1)^2", {-2.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  const RootSearchResult r = c.search(0.0, 6.0);
  ASSERT_EQ(r.status, RootStatus::uncertain);
  EXPECT_NEAR(r.t_lo, 3.0, 1e-4);  // certainty ends at the tangency, not before
  EXPECT_LE(r.t_lo, 3.0);
  // Split by 1e-8 the two roots are 2e-4 apart and certified; lifted, no root and none claimed.
  RayCase split("(x - 1)^2 - 1e-8", {-2.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  const RootSearchResult rs = split.search(0.0, 6.0);
  ASSERT_EQ(rs.status, RootStatus::root);
  EXPECT_NEAR(mid(rs), 3.0 - 1e-4, 1e-9);
  RayCase lifted("(x - 1)^2 + 1e-8", {-2.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  EXPECT_NE(lifted.search(0.0, 6.0).status, RootStatus::root);
}

TEST(RootSearch, TangentRayOnASphereIsUncertainOrTheTangentPoint) {
  RayCase c("x^2 + y^2 + z^2 - 1", {-3.0, 1.0, 0.0}, {1.0, 0.0, 0.0});
  const RootSearchResult r = c.search(0.0, 6.0);
  ASSERT_NE(r.status, RootStatus::none);
  EXPECT_NEAR(r.status == RootStatus::root ? mid(r) : r.t_lo, 3.0, 1e-4);
  // Just inside, the two roots 2.8e-3 apart are both certified; the first is found.
  RayCase in("x^2 + y^2 + z^2 - 1", {-3.0, 1.0 - 1e-6, 0.0}, {1.0, 0.0, 0.0});
  const RootSearchResult ri = in.search(0.0, 6.0);
  ASSERT_EQ(ri.status, RootStatus::root);
  EXPECT_NEAR(mid(ri), 3.0 - std::sqrt(2e-6 - 1e-12), 1e-9);
}

TEST(RootSearch, TwoRootsAMillionthApartAreSeparatedAndTheFirstIsReported) {
  RayCase c("(x - 1)*(x - 1.000001)", {-2.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  const RootSearchResult r = c.search(0.0, 6.0);
  ASSERT_EQ(r.status, RootStatus::root);
  EXPECT_NEAR(mid(r), 3.0, 1e-10);
}

TEST(RootSearch, HighFrequencyRootIsTheFirstOfMany) {
  // sin(40 x) = 0.5 first at x = pi / 240 from x = 0.001 on; dozens of roots follow.
  RayCase c("sin(40*x) - 0.5", {0.001, 0.0, 0.0}, {1.0, 0.0, 0.0});
  const RootSearchResult r = c.search(0.0, 5.0);
  ASSERT_EQ(r.status, RootStatus::root);
  EXPECT_NEAR(mid(r), std::asin(0.5) / 40.0 - 0.001, 1e-10);
}

TEST(RootSearch, FarSphereAtTenThousandUnitsIsFoundToTheTolerance) {
  RayCase c("(x - 10000)^2 + y^2 + z^2 - 1", {0.0, 0.3, 0.0}, {1.0, 0.0, 0.0});
  const RootSearchResult r = c.search(9990.0, 10010.0, 2e-10);
  ASSERT_EQ(r.status, RootStatus::root);
  EXPECT_NEAR(mid(r), 10000.0 - std::sqrt(1.0 - 0.09), 1e-9);
}

TEST(RootSearch, SqrtOfASumOfSquaresIsDefinedOnItsAxis) {
  // The torus written with a square root: the ray crosses the axis x = z = 0, where the
  // argument of sqrt is exactly 0 (directed rounding keeps 0 + 0 at 0, not -denorm_min).
  RayCase c("(sqrt(x^2 + z^2) - 1)^2 + y^2 - 0.16", {-0.5, 0.0, 0.0}, {1.0, 0.0, 0.0});
  const RootSearchResult r = c.search(0.0, 3.0);
  ASSERT_EQ(r.status, RootStatus::root);
  EXPECT_NEAR(mid(r), 1.1, 1e-10);
}

TEST(RootSearch, SpentBudgetMakesTheRayUncertainNotEmpty) {
  RayCase c("sin(40*x)*sin(40*y) - 0.999", {-1.0, -0.9, 0.0}, {1.0, 0.93, 0.05});
  const RootSearchResult r = c.search(0.0, 3.0, 1e-10, 20);
  EXPECT_EQ(r.status, RootStatus::uncertain);
  EXPECT_LE(c.fn.evaluations(), 20u + 2u * 60u + 2u);  // at most one Newton run past the cap
}

}  // namespace
}  // namespace isotrace::reference
