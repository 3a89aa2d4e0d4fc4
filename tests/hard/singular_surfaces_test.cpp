// The classical singular surfaces of scenes/hard/: nodes, double lines, pinch points, necks
// near a critical level. Near a singularity f and grad f both vanish, so roots come in close
// pairs (two sheets meeting, or a cone's two nappes) and f is flat: what each method does there,
// against the certified reference on the cpu path.
#include <gtest/gtest.h>

#include "tests/hard/hard_case.h"

namespace isotrace::test {
namespace {

constexpr int kWidth = 120, kHeight = 68;

double share(size_t part, size_t whole) {
  return whole ? double(part) / double(whole) : 0.0;
}

struct Expectation {
  double sign_missed_at_least;   // share of the roots the sign test misses at the scene's step
  double taylor_missed_at_most;  // share the Taylor test may miss there
  double taylor_dt_max;          // bound on the Taylor test's |dt| max (scene units)
};

// What every singular surface shares: the reference certifies (nearly) every pixel, the sign
// test misses the close pairs of roots near the singularities and sometimes lands on a later
// root, the Taylor test finds (nearly) all first roots, nothing is invented, and a finer step
// closes most of the sign test's gap. Returns the Taylor test's measurement at the scene's step.
Measured expect_singular_surface(const HardCase& c, const Expectation& e) {
  const size_t roots = c.reference_roots();
  EXPECT_GT(roots, c.pixels() / 10);
  // Uncertain pixels (tangent rays through a node, a whisker) are counted, and are few: the
  // singular set has measure zero and the pixel rays miss it.
  EXPECT_LE(c.uncertain(), c.pixels() / 1000);
  size_t sign_errors = 0;  // missed and wrong, at the scene's step
  for (const Method& m : {sign_bisection(), sign_ridders()}) {
    const Measured r = c.measure(m);
    sign_errors = r.accuracy.missed_roots + r.accuracy.wrong_roots;
    // What it missed were close pairs of roots (two sheets, a node's two nappes, a neck).
    EXPECT_EQ(c.misses_without_a_close_second_root(r, c.scene().march.step), 0u);
    EXPECT_GE(share(r.accuracy.missed_roots, roots), e.sign_missed_at_least);
    EXPECT_GT(r.accuracy.wrong_roots, 0u) << "a step over a close pair lands on a later root";
    EXPECT_EQ(r.accuracy.false_hits + r.accuracy.early_hits + r.accuracy.invalid_shaded, 0u);
  }
  Measured taylor;
  for (const Method& m : {taylor_bisection(), taylor_ridders()}) {
    taylor = c.measure(m);
    EXPECT_LE(share(taylor.accuracy.missed_roots + taylor.accuracy.wrong_roots, roots),
              e.taylor_missed_at_most);
    EXPECT_EQ(taylor.accuracy.false_hits + taylor.accuracy.early_hits, 0u);
    EXPECT_EQ(taylor.accuracy.invalid_shaded, 0u);
    // Flat f near the singularities costs digits: the p99 stays within the tolerance, the
    // worst pixels do not.
    EXPECT_LE(taylor.accuracy.dt.p99, c.scene().march.tolerance);
    EXPECT_LE(taylor.accuracy.dt.max, e.taylor_dt_max);
  }
  // A tenth of the step leaves the sign test a fifth of its errors or fewer: what it missed
  // were pairs of roots closer than the step.
  const Measured fine = c.measure(sign_bisection(c.scene().march.step / 10));
  EXPECT_LE(fine.accuracy.missed_roots + fine.accuracy.wrong_roots, sign_errors / 5);
  return taylor;
}

TEST(HardCase, TaylorTestFindsEveryKummerRootTheSignTestMissesInItsClosePairs) {
  const HardCase c("scenes/hard/kummer.toml", kWidth, kHeight);
  const Measured taylor = expect_singular_surface(c, {0.03, 0.0, 2e-5});
  EXPECT_EQ(taylor.accuracy.missed_roots, 0u);
}

TEST(HardCase, TaylorTestFindsEveryBarthSexticRootTheSignTestMissesInItsClosePairs) {
  const HardCase c("scenes/hard/barth-sextic.toml", kWidth, kHeight);
  // Degree 6 in float near the nodes: the worst |dt| is a few tolerances.
  const Measured taylor = expect_singular_surface(c, {0.15, 0.0, 5e-5});
  EXPECT_GT(taylor.accuracy.dt.max, c.scene().march.tolerance)
      << "the float evaluation, not the refiner, sets the worst error";
}

TEST(HardCase, TaylorTestFindsEveryHeartSurfaceRootTheSignTestMisses) {
  const HardCase c("scenes/hard/heart.toml", kWidth, kHeight);
  // The heart is the one singular surface here where the pair of roots the sign test steps
  // over is the ray's last (nothing behind it to land on: no wrong roots), so it is measured
  // on its own rather than through expect_singular_surface.
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 10);
  EXPECT_LE(c.uncertain(), c.pixels() / 1000);
  const Measured sign = c.measure(sign_bisection());
  EXPECT_GE(share(sign.accuracy.missed_roots, roots), 0.01);
  EXPECT_EQ(sign.accuracy.wrong_roots + sign.accuracy.false_hits + sign.accuracy.early_hits, 0u);
  EXPECT_EQ(c.misses_without_a_close_second_root(sign, c.scene().march.step), 0u);
  for (const Method& m : {taylor_bisection(), taylor_ridders()}) {
    const Measured r = c.measure(m);
    EXPECT_EQ(r.accuracy.missed_roots + r.accuracy.wrong_roots + r.accuracy.false_hits, 0u);
    EXPECT_LE(r.accuracy.dt.p99, c.scene().march.tolerance);
    EXPECT_LE(r.accuracy.dt.max, 2e-5);
  }
  EXPECT_LE(c.measure(sign_bisection(0.03)).accuracy.missed_roots, roots / 1000);
}

TEST(HardCase, SignTestMissesAThirdOfTheRomanSurfaceWhereTheTaylorTestMissesUnderOnePercent) {
  const HardCase c("scenes/hard/roman.toml", kWidth, kHeight);
  // Two sheets cross along the double lines and meet the whiskers at the pinch points: close
  // pairs of roots that even the Taylor test now and then steps over.
  const Measured taylor = expect_singular_surface(c, {0.3, 0.01, 2e-5});
  EXPECT_GT(taylor.accuracy.missed_roots, 0u) << "even the Taylor test misses a few crossings";
}

TEST(HardCase, TaylorTestFindsEveryTanglecubeRootTheSignTestMissesInItsClosePairs) {
  const HardCase c("scenes/hard/tanglecube.toml", kWidth, kHeight);
  const Measured taylor = expect_singular_surface(c, {0.01, 0.0, 5e-5});
  EXPECT_EQ(taylor.accuracy.missed_roots, 0u);
}

}  // namespace
}  // namespace isotrace::test
