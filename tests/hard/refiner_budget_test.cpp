// The poster's visual claim, measured: on the blobby, Ridders' depth error is below bisection's
// for the same number of function evaluations. Both refiners follow the same march (the
// Taylor test at the scene's step), so their evaluations differ only in refinement.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/hard/hard_case.h"

namespace isotrace::test {
namespace {

TEST(HardCase, RiddersDepthErrorOnTheBlobbyIsBelowBisectionsAtAnEqualEvaluationBudget) {
  const HardCase c("scenes/poster/blobby.toml", 160, 90);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 10);
  const double tolerance = c.scene().march.tolerance;

  // At equal tolerance Ridders is both cheaper and more accurate: its estimate converges
  // superlinearly and it closes the bracket onto it.
  const Measured ridders = c.measure(taylor_ridders());
  const Measured bisection = c.measure(taylor_bisection());
  ASSERT_EQ(ridders.found(), roots);
  ASSERT_EQ(bisection.found(), roots);
  EXPECT_LT(ridders.evals_per_pixel, bisection.evals_per_pixel);
  EXPECT_LT(ridders.accuracy.dt.median, bisection.accuracy.dt.median / 3);

  // At an equal budget: bisection's tolerance loosened, a halving at a time, until it spends
  // no more evaluations per pixel than Ridders does at the scene's tolerance.
  Method loose = taylor_bisection();
  Measured matched = bisection;
  for (int halvings = 0; halvings < 20 && matched.evals_per_pixel > ridders.evals_per_pixel;
       ++halvings) {
    loose.tolerance = tolerance * std::ldexp(1.0, halvings + 1);
    matched = c.measure(loose);
  }
  std::printf(
      "equal budget: ridders tol %g %.3f evals/pixel |dt| median %.3g p99 %.3g; "
      "bisection tol %g %.3f evals/pixel |dt| median %.3g p99 %.3g\n",
      tolerance, ridders.evals_per_pixel, ridders.accuracy.dt.median, ridders.accuracy.dt.p99,
      loose.tolerance, matched.evals_per_pixel, matched.accuracy.dt.median,
      matched.accuracy.dt.p99);
  ASSERT_LE(matched.evals_per_pixel, ridders.evals_per_pixel);
  // One halving costs one evaluation per hit pixel: the budgets match to within that.
  EXPECT_GE(matched.evals_per_pixel, ridders.evals_per_pixel - double(roots) / double(c.pixels()));
  // The validity check reads the bracket at w0 / 256 whatever the tolerance (march_core.h,
  // refine_root), so a tolerance 500 times looser finds the same roots. (When it read the
  // bracket at the tolerance, bisection could narrow one as little as 16-fold there and the
  // check rejected a genuine root now and then: one pixel flagged invalid and missed.)
  ASSERT_EQ(matched.found(), roots) << "the same pixels on both sides";
  EXPECT_LT(ridders.accuracy.dt.median, matched.accuracy.dt.median / 100);
  EXPECT_LT(ridders.accuracy.dt.p99, matched.accuracy.dt.p99 / 10);
  EXPECT_LT(ridders.accuracy.dt.max, matched.accuracy.dt.max);
}

}  // namespace
}  // namespace isotrace::test
