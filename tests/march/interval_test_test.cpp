// The interval tests on a grazing ray: the sign test is blind to a dip of f below zero that
// lies inside one step; the Taylor test sees it from the slopes at the ends.
#include <gtest/gtest.h>

#include <cmath>

#include "common/cpu/cpu_tracer.h"
#include "march_support.h"

namespace isotrace {
namespace {

// The unit sphere as an implicit surface, and a ray parallel to z passing at distance `miss`
// from its centre. The bounds radius is chosen so that marching starts 1.5 steps before the
// closest approach: the dip of f (depth 1 - miss^2, length 2 sqrt(1 - miss^2)) then sits in the
// middle of the second interval, and f > 0 at both of its ends.
struct GrazingRay {
  double miss, step = 0.3, distance = 3.0;
  bool grazing_bounds = true;  // false: a plain bounding sphere of radius 2

  Plan plan(IntervalTest test, Refiner refine) const {
    const double bounds = grazing_bounds ? std::sqrt(miss * miss + std::pow(1.5 * step, 2)) : 2.0;
    Scene scene = scene_from_expression("x^2 + y^2 + z^2 - 1", bounds);
    scene.march.step = step;
    return make_plan(test::with_methods(scene, test, refine));
  }
  // Where the ray enters the sphere.
  double first_root() const { return distance - std::sqrt(1.0 - miss * miss); }

  template <class R>
  core::Hit<R> trace(const Plan& plan, unsigned& evals) const {
    const CpuTracer<R> tracer(plan);
    const core::Ray<R> ray{{R(miss), R(0), R(-distance)},
                           {R(0), R(0), R(1)},
                           {},
                           R(0)};  // no lateral: placed by its origin
    return tracer.trace_ray(ray, core::infinity<R>(), evals);
  }
};

TEST(IntervalTests, TaylorTestFindsNearDoubleRootThatSignTestMisses) {
  const GrazingRay graze{0.999};  // f dips to -0.002 over a length of 0.089, step 0.3
  for (Refiner refine : {Refiner::bisection, Refiner::ridders}) {
    unsigned sign_evals = 0, taylor_evals = 0;
    const auto sign = graze.trace<double>(graze.plan(IntervalTest::sign, refine), sign_evals);
    const auto taylor = graze.trace<double>(graze.plan(IntervalTest::taylor, refine), taylor_evals);
    EXPECT_EQ(sign.surface, -1) << "the sign test should see f > 0 at both ends of every step";
    ASSERT_EQ(taylor.surface, 0);
    EXPECT_NEAR(taylor.t, graze.first_root(), 1e-5);
    EXPECT_EQ(taylor.invalid, 0u);
    EXPECT_GT(taylor_evals, 0u);

    // The same in float, the precision the rendering paths use.
    unsigned evals_f = 0;
    const auto taylor_f = graze.trace<float>(graze.plan(IntervalTest::taylor, refine), evals_f);
    ASSERT_EQ(taylor_f.surface, 0);
    EXPECT_NEAR(taylor_f.t, graze.first_root(), 1e-4);
  }
}

TEST(IntervalTests, BothTestsFindAPlainCrossingAtTheSameRoot) {
  const GrazingRay plain{0.5, 0.3, 3.0, false};
  unsigned e1 = 0, e2 = 0;
  const auto sign = plain.trace<double>(plain.plan(IntervalTest::sign, Refiner::ridders), e1);
  const auto taylor = plain.trace<double>(plain.plan(IntervalTest::taylor, Refiner::ridders), e2);
  ASSERT_EQ(sign.surface, 0);
  ASSERT_EQ(taylor.surface, 0);
  EXPECT_NEAR(sign.t, plain.first_root(), 1e-5);
  EXPECT_NEAR(taylor.t, plain.first_root(), 1e-5);
}

TEST(IntervalTests, TaylorSplitFindsNoRootWhereTheRayMissesCleanly) {
  // At distance 1.05 f stays above 0.1: the Taylor test may fire on the way (the slopes point
  // into the interval) but the split finds no sign change, so there is no hit and no invalid.
  const GrazingRay miss{1.05};
  unsigned evals = 0;
  const auto hit = miss.trace<double>(miss.plan(IntervalTest::taylor, Refiner::ridders), evals);
  EXPECT_EQ(hit.surface, -1);
  EXPECT_EQ(hit.invalid, 0u);
}

}  // namespace
}  // namespace isotrace
