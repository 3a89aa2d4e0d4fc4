// Hard cases where two roots lie closer together than the step: a thin sheet, a double root,
// grazing rays, a tiny object, nested shells. The sign test sees only f at the ends of a step,
// so it cannot see an even number of roots inside one; the Taylor test also reads df/dt there.
// Each test measures every method on the cpu path against the certified reference.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/hard/hard_case.h"

namespace isotrace::test {
namespace {

constexpr int kWidth = 120, kHeight = 68;

double share(size_t part, size_t whole) {
  return whole ? double(part) / double(whole) : 0.0;
}

// The sphere |p| = radius on pixel k's ray: the distance between its two roots (0 when the ray
// misses it), in double.
double chord(const HardCase& c, size_t k, double radius) {
  const core::Ray<double> ray = c.ray(k);
  const double b = core::dot(ray.origin, ray.dir);
  const double disc = b * b - (core::dot(ray.origin, ray.origin) - radius * radius);
  return disc > 0 ? 2 * std::sqrt(disc) : 0.0;
}

// A 0.02-thick sheet seen at 30 degrees: a ray spends about 0.04 of t inside it.
TEST(HardCase, SignTestMissesThinSheetThatTaylorTestFinds) {
  const HardCase c("scenes/hard/thin-sheet.toml", kWidth, kHeight);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 5) << "the sheet covers a good part of the picture";
  for (const Method& m : {sign_bisection(), sign_ridders()}) {
    const Measured r = c.measure(m);  // the scene's step, 0.3
    EXPECT_GT(share(r.accuracy.missed_roots, roots), 0.6) << "most of the sheet is stepped over";
    EXPECT_EQ(r.accuracy.false_hits + r.accuracy.early_hits + r.accuracy.wrong_roots, 0u);
  }
  for (const Method& m : {taylor_bisection(), taylor_ridders()}) {
    const Measured r = c.measure(m);
    EXPECT_LE(r.accuracy.missed_roots, roots / 500) << "the kink's slope change is seen";
    EXPECT_EQ(r.accuracy.false_hits + r.accuracy.early_hits + r.accuracy.wrong_roots, 0u);
    EXPECT_LE(r.accuracy.dt.p99, c.scene().march.tolerance);
  }
  // The sign test's failure is the step, not its arithmetic: under the sheet's thickness (0.02)
  // every ray has a step end inside the sheet.
  EXPECT_LE(c.measure(sign_bisection(0.01)).accuracy.missed_roots, roots / 500);
  // The price: the Taylor test splits wherever the slopes disagree.
  EXPECT_GT(c.measure(taylor_bisection()).evals_per_pixel,
            1.5 * c.measure(sign_bisection()).evals_per_pixel);
}

// f = (|p|^2 - 1)^2 - 1e-6 is negative only in a shell 1e-3 thick.
TEST(HardCase, TaylorTestFindsDoubleRootThatSignTestMissesAtEveryStep) {
  const HardCase c("scenes/hard/double-root.toml", kWidth, kHeight);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 10);
  EXPECT_EQ(c.uncertain(), 0u) << "the two faces are far enough apart to certify";
  // The sign test needs a step end inside the shell: even at a step ten times the shell's
  // thickness it misses most rays.
  for (double step : {0.3, 0.01}) {
    const Measured r = c.measure(sign_ridders(step));
    EXPECT_GT(share(r.accuracy.missed_roots, roots), step > 0.1 ? 0.99 : 0.5) << step;
  }
  // The Taylor test sees f fall towards zero and splits: it finds a share of the shell at the
  // scene's step, and all of it once the step is fine enough for its split depth.
  const Measured coarse = c.measure(taylor_ridders());
  EXPECT_GT(share(coarse.found(), roots), 0.3);
  EXPECT_LT(coarse.accuracy.missed_roots, roots / 2);
  // Where it still steps over the front face it can catch the back of the shell: a later root.
  EXPECT_GT(coarse.accuracy.wrong_roots, 0u);
  const Measured fine = c.measure(taylor_ridders(0.03));
  EXPECT_LE(fine.accuracy.missed_roots + fine.accuracy.wrong_roots, roots / 500);
  EXPECT_EQ(fine.accuracy.false_hits + fine.accuracy.early_hits, 0u);
}

// Rays within 0.05 of a unit sphere's silhouette: the two roots are 2 sqrt(2h) apart.
TEST(HardCase, SignTestMissesGrazingRaysWhoseRootsAreCloserThanTheStep) {
  const HardCase c("scenes/hard/grazing-sphere.toml", kWidth, kHeight);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 4);
  EXPECT_LE(c.uncertain(), c.pixels() / 1000) << "tangent rays: counted, and few";
  const double step = c.scene().march.step;
  for (const Method& m : {sign_bisection(), sign_ridders()}) {
    const Measured r = c.measure(m);
    EXPECT_GT(share(r.accuracy.missed_roots, roots), 0.02);
    // Every miss is a ray whose two roots lie within one step of each other.
    size_t missed_with_long_chord = 0;
    for (size_t k = 0; k < c.pixels(); ++k)
      if (c.reference_at(k).status == RootStatus::root && !r.frame.hit(k))
        missed_with_long_chord += chord(c, k, 1.0) >= step;
    EXPECT_EQ(missed_with_long_chord, 0u);
  }
  for (const Method& m : {taylor_bisection(), taylor_ridders()}) {
    const Measured r = c.measure(m);
    EXPECT_LE(r.accuracy.missed_roots, roots / 1000);
    EXPECT_EQ(r.accuracy.false_hits + r.accuracy.wrong_roots + r.accuracy.early_hits, 0u);
  }
  // A smaller step shortens the chords the sign test cannot see.
  const size_t at_03 = c.measure(sign_bisection(0.3)).accuracy.missed_roots;
  const size_t at_01 = c.measure(sign_bisection(0.1)).accuracy.missed_roots;
  EXPECT_LT(at_01, at_03);
  EXPECT_LE(c.measure(sign_bisection(0.03)).accuracy.missed_roots, roots / 1000);
}

// A sphere of radius 0.002 at t = 3, marched from the bounds' entry at t = 2.5.
TEST(HardCase, SignTestSeesTinySphereOnlyWhenAStepEndLandsInsideIt) {
  const HardCase c("scenes/hard/tiny-object.toml", kWidth, kHeight);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 20);
  // 0.5 / step is a whole number for 0.1 and 0.25: a step end falls on the centre.
  for (double step : {0.1, 0.25})
    EXPECT_LE(c.measure(sign_bisection(step)).accuracy.missed_roots, roots / 100) << step;
  // For 0.3 and 0.03 the nearest step ends are 0.1 and 0.01 away from it: nothing is seen, even
  // at the finer step.
  for (double step : {0.3, 0.03}) EXPECT_EQ(c.measure(sign_bisection(step)).found(), 0u) << step;
  // The Taylor test sees f's slope turn inside the step: part of the sphere at 0.3 (its split
  // depth ends at 0.3 / 64, wider than the sphere), nearly all of it at 0.03.
  const Measured coarse = c.measure(taylor_ridders(0.3));
  EXPECT_GT(share(coarse.found(), roots), 0.25);
  EXPECT_GT(share(c.measure(taylor_ridders(0.03)).found(), roots), 0.95);
  EXPECT_EQ(coarse.accuracy.false_hits + coarse.accuracy.wrong_roots, 0u);
}

// Shells of radius 1 and 0.95 in one expression: the outer pair of roots is 0.05 apart or less.
TEST(HardCase, SignTestTakesTheInnerShellForTheOuterOneWhereTaylorTestFindsTheFirstRoot) {
  const HardCase c("scenes/hard/nested.toml", kWidth, kHeight);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 10);
  const Measured sign = c.measure(sign_bisection());
  EXPECT_GT(share(sign.accuracy.missed_roots, roots), 0.2);
  EXPECT_GT(share(sign.accuracy.wrong_roots, roots), 0.05);
  // Its wrong roots are on the inner shell: a step straddled the outer shell's two roots.
  size_t on_inner = 0;
  for (size_t k = 0; k < c.pixels(); ++k) {
    if (c.reference_at(k).status != RootStatus::root || !sign.frame.hit(k)) continue;
    const core::Ray<double> ray = c.ray(k);
    const double z = sign.frame.z[k];
    if (std::fabs(z - c.reference_at(k).t) <= 1e-3) continue;  // a correct hit
    on_inner += std::fabs(core::length(ray.origin + z * ray.dir) - 0.95) < 1e-3;
  }
  EXPECT_EQ(on_inner, sign.accuracy.wrong_roots);
  for (const Method& m : {taylor_bisection(), taylor_ridders()}) {
    const Measured r = c.measure(m);
    EXPECT_EQ(r.accuracy.missed_roots + r.accuracy.wrong_roots, 0u);
  }
  // Below the gap between the shells the sign test finds the outer one too.
  const Measured fine = c.measure(sign_bisection(0.03));
  EXPECT_EQ(fine.accuracy.missed_roots + fine.accuracy.wrong_roots, 0u);
}

}  // namespace
}  // namespace isotrace::test
