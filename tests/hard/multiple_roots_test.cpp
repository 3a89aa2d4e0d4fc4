// The hard cases where roots are multiple, crowded or badly computed: a
// tangent contact (a double root without a sign change), a cluster of eight simple roots 1e-3
// apart, catastrophic cancellation in an expanded polynomial, and a triple root, whose gradient
// vanishes at the hit. What every interval test and refiner does on each, on the cpu path
// against the certified reference (or, where the reference cannot certify, the closed form).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/hard/hard_case.h"

namespace isotrace::test {
namespace {

constexpr int kWidth = 120, kHeight = 68;

// The nearer root of the unit sphere on pixel k's ray, in double (+inf where it misses).
double unit_sphere_t(const HardCase& c, size_t k) {
  const core::Ray<double> ray = c.ray(k);
  const double b = core::dot(ray.origin, ray.dir);
  const double disc = b * b - (core::dot(ray.origin, ray.origin) - 1.0);
  return disc > 0 ? -b - std::sqrt(disc) : std::numeric_limits<double>::infinity();
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
}

// f = (|p|^2 - 1)^2: zero on the unit sphere, positive elsewhere.
TEST(MultipleRoots, OnlyTheNeverMissingTestsFindATangentContactAndTheReferenceCannotCertifyIt) {
  const HardCase c("scenes/hard/tangent-contact.toml", kWidth, kHeight);
  size_t on_sphere = 0;
  for (size_t k = 0; k < c.pixels(); ++k) on_sphere += std::isfinite(unit_sphere_t(c, k));
  ASSERT_GT(on_sphere, c.pixels() / 10);
  EXPECT_EQ(c.reference_roots(), 0u) << "no sign change: nothing to certify";
  EXPECT_GE(c.uncertain(), on_sphere - on_sphere / 50) << "but a root it cannot exclude";
  for (const std::string& name : interval_test_names()) {
    const IntervalTest test = *parse_interval_test(name);
    if (!test_applies(test, c.plan())) continue;
    const Measured m = c.measure({test, Refiner::ridders, 0, 0});
    size_t hits = 0, off_sphere = 0, back = 0;
    std::vector<double> dt;
    for (size_t k = 0; k < c.pixels(); ++k) {
      if (!m.frame.hit(k)) continue;
      ++hits;
      const double t = unit_sphere_t(c, k);
      if (!std::isfinite(t)) {
        ++off_sphere;
        continue;
      }
      const double err = std::abs(double(m.frame.z[k]) - t);
      if (err > 1e-3)
        ++back;  // the leaf search at the front gave up; the back was found
      else
        dt.push_back(err);
    }
    std::printf(
        "  tangent-contact %s: %zu hits of %zu rays on the sphere, %zu off it, %zu on "
        "its back; |dt| p50 %.3g p99 %.3g on the front\n",
        name.c_str(), hits, on_sphere, off_sphere, back, percentile(dt, 0.5), percentile(dt, 0.99));
    EXPECT_EQ(off_sphere, 0u) << name;
    if (traits_of(test).never_misses) {
      // Seen: 1528 of 1576 (interval, affine, descartes alike), 159 of them on the back where
      // the golden-section search of the front leaf stopped above validity_shrink (f's
      // rounding, 1e-7, against a square's fall); the front hits within 2e-6.
      EXPECT_GE(hits, on_sphere - on_sphere / 20) << name;
      EXPECT_LE(back, hits / 8) << name;
      EXPECT_LE(percentile(dt, 0.99), 1e-4) << name;
    } else {
      EXPECT_EQ(hits, 0u) << name << ": no sign change, no bracket";
    }
  }
}

// f = x (x - 0.001) ... (x - 0.007): eight planes 1e-3 apart, the camera looking along -x.
TEST(MultipleRoots, ACloseClusterOfRootsHidesFromTheSignTestAndTheFirstRootNeedsAFineSplit) {
  const HardCase c("scenes/hard/root-cluster.toml", kWidth, kHeight);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 5);
  EXPECT_EQ(c.uncertain(), 0u);
  auto wrong_or_missed = [](const Measured& m) {
    return m.accuracy.missed_roots + m.accuracy.wrong_roots;
  };
  // Eight roots in one step: f has the same sign at both of its ends.
  EXPECT_GT(c.measure({IntervalTest::sign, Refiner::ridders, 0, 0}).accuracy.missed_roots,
            roots * 98 / 100);
  for (IntervalTest test : {IntervalTest::taylor, IntervalTest::amp}) {
    // The slopes see the cluster where the sign does not, but a leaf of the split (0.3 / 2^6)
    // still holds several roots: seen, taylor 1246 missed and 563 wrong of 3393; amp 69 and 830.
    EXPECT_GT(wrong_or_missed(c.measure({test, Refiner::ridders, 0, 0})), roots / 5);
    // Ten levels of split (leaves of 3e-4) reach every cluster, not always its first root.
    const Measured fine = c.measure({test, Refiner::ridders, 0, 0, 10});
    EXPECT_EQ(fine.accuracy.missed_roots, 0u) << name_of(test);
    EXPECT_GT(fine.accuracy.wrong_roots, roots / 10) << name_of(test);
  }
  for (IntervalTest test :
       {IntervalTest::interval, IntervalTest::affine, IntervalTest::descartes}) {
    // Never missed, but at six levels the first leaf that changes sign may hold three roots,
    // and its bracket's refinement may end on the third (seen: 473 of 3393, at most one leaf,
    // 0.0047, behind); at ten levels every leaf holds at most one root.
    const Measured coarse = c.measure({test, Refiner::ridders, 0, 0});
    EXPECT_EQ(coarse.accuracy.missed_roots, 0u) << name_of(test);
    EXPECT_GT(coarse.accuracy.wrong_roots, roots / 20) << name_of(test);
    for (Refiner refine : all_refiners()) {
      const Measured fine = c.measure({test, refine, 0, 0, 10});
      // (brent once judged 6 of these roots invalid: on a leaf a few ulps wide its closing
      // step of tol / 2 rounded to b and it stopped with c's |f| untouched; it bisects now.)
      EXPECT_EQ(wrong_or_missed(fine), 0u) << name_of(test) << "+" << name_of(refine);
      EXPECT_LE(fine.accuracy.dt.p99, c.scene().march.tolerance);
    }
  }
  // Segment tracing's steps shrink towards the first root: it never steps past one.
  const Measured lipschitz = c.measure({IntervalTest::lipschitz, Refiner::ridders, 0, 0});
  EXPECT_EQ(wrong_or_missed(lipschitz), 0u);
}

// The expanded (x - 1)^10 - 1e-3 against the same polynomial factored.
TEST(MultipleRoots, ExpandedPolynomialCancellationCostsFloatDigitsThatNoRefinerRecovers) {
  const HardCase expanded("scenes/hard/cancellation.toml", kWidth, kHeight);
  Scene scene = expanded.scene();
  scene.surfaces[0].f = "(x - 1)^10 - 0.001";
  const HardCase factored(scene, kWidth, kHeight);
  const double tol = expanded.scene().march.tolerance;
  ASSERT_EQ(expanded.reference_roots(), factored.reference_roots());
  for (Refiner refine : all_refiners()) {
    const Measured e = expanded.measure({IntervalTest::taylor, refine, 0, 0});
    const Measured f = factored.measure({IntervalTest::taylor, refine, 0, 0});
    EXPECT_EQ(e.accuracy.missed_roots + e.accuracy.wrong_roots, 0u) << name_of(refine);
    // The roots float finds are those of the rounding noise around the true f: seen, |dt| p99
    // 7e-5 to 9e-5 for every refiner, where the factored form is within the tolerance.
    EXPECT_GT(e.accuracy.dt.p99, 4 * tol) << name_of(refine);
    EXPECT_GT(e.accuracy.dt.median, tol) << name_of(refine);
    EXPECT_LE(f.accuracy.dt.p99, tol) << name_of(refine);
    EXPECT_EQ(f.accuracy.missed_roots + f.accuracy.wrong_roots, 0u) << name_of(refine);
  }
}

// f = (|p|^2 - 1)^3: grad f = 6 (|p|^2 - 1)^2 p vanishes on the surface.
TEST(MultipleRoots, AtATripleRootTheNormalKeepsItsDirectionUnlessTheGradientRoundsToZero) {
  const HardCase c("scenes/hard/flat-gradient.toml", kWidth, kHeight);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 10);
  for (Refiner refine : all_refiners()) {
    const Measured m = c.measure({IntervalTest::taylor, refine, 0, 0});
    EXPECT_EQ(m.accuracy.missed_roots + m.accuracy.wrong_roots + m.accuracy.false_hits +
                  m.accuracy.early_hits,
              0u)
        << name_of(refine);
    double worst = 0;
    size_t zero = 0;
    for (size_t k = 0; k < c.pixels(); ++k) {
      if (!m.frame.hit(k)) continue;
      const core::Ray<double> ray = c.ray(k);
      const core::Vec3d p = ray.origin + double(m.frame.z[k]) * ray.dir;
      const core::Vec3d n{m.frame.nx[k], m.frame.ny[k], m.frame.nz[k]};
      if (core::dot(n, n) == 0) {
        ++zero;
        continue;
      }
      const double cosine = core::dot(n, p) / std::sqrt(core::dot(n, n) * core::dot(p, p));
      worst = std::max(worst, std::acos(std::min(1.0, cosine)));
    }
    std::printf("  flat-gradient %s: worst normal %.3g rad, %zu zero normals of %zu hits\n",
                std::string(name_of(refine)).c_str(), worst, zero, m.found());
    // The factored gradient keeps its direction to float's rounding however small it is...
    EXPECT_LE(worst, 1e-6) << name_of(refine);
    // ...until |p|^2 - 1 rounds to exactly 0 at the hit: the normal is then zero, and the pixel
    // is shaded with the ambient term only. Seen at 120x68: bisection 47 of 1506 hits, brent
    // 18, illinois 3, newton 1, ridders 0 (the refiners that end on an estimate rather than a
    // midpoint land on the rounded zero less often). Not fixed: a normal taken off the surface
    // would be the fix (docs/methods.md "Hard cases").
    EXPECT_LE(zero, m.found() / 20) << name_of(refine);
  }
  // Newton converges only linearly at a triple root and brent and illinois lose their order
  // too, so under max_refine = 32 they end wider than the tolerance; bisection does not care.
  EXPECT_LE(c.measure({IntervalTest::taylor, Refiner::bisection, 0, 0}).accuracy.dt.p99,
            c.scene().march.tolerance);
  EXPECT_GT(c.measure({IntervalTest::taylor, Refiner::illinois, 0, 0}).accuracy.dt.p99,
            c.scene().march.tolerance);
}

}  // namespace
}  // namespace isotrace::test
