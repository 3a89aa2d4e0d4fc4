// The march's blind spots, each closed and held closed on a hard case: the rest of a
// step is searched after an invalid root, a NaN at a step end is searched around, and the
// validity check's verdict is the same at every tolerance. Every refiner, on the cpu path
// against the certified reference; the other paths run the same core (the GLSL twin bit for bit
// on the host: tests/codegen/glsl_twin_on_host_test.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/hard/hard_case.h"

namespace isotrace::test {
namespace {

constexpr int kWidth = 120, kHeight = 68;

// Pixels whose ray met an invalid root (the pole) before a root the reference certifies, and
// how many of them hit that root (to 1e-4).
struct AfterInvalid {
  size_t rays = 0, found = 0;
};
AfterInvalid roots_after_an_invalid_one(const HardCase& c, const Measured& m) {
  AfterInvalid out;
  for (size_t k = 0; k < c.pixels(); ++k) {
    const RayRoot& ref = c.reference_at(k);
    if (ref.status != RootStatus::root || m.frame.invalid[k] == 0) continue;
    ++out.rays;
    out.found += m.frame.hit(k) && std::abs(double(m.frame.z[k]) - ref.t) <= 1e-4;
  }
  return out;
}

// f = 1/(|p|^2 - 1) + 20: a pole on the unit sphere and the root 0.025 behind it.
TEST(BlindSpots, ARootBehindAPoleInTheSameStepIsFoundOnEveryRayThatSawThePole) {
  const HardCase c("scenes/hard/pole-near-root.toml", kWidth, kHeight);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 10);
  for (Refiner refine : all_refiners()) {
    // The tests that never miss bracket the pole on every ray that reaches it, judge it
    // invalid, and now search the rest of its step: every first root, none behind it. (Before,
    // marching went on from the step's end, past the root, to the back of the inner sphere.)
    for (IntervalTest test : {IntervalTest::interval, IntervalTest::affine}) {
      const Measured m = c.measure({test, refine, 0, 0});
      const std::string what = std::string(name_of(test)) + "+" + std::string(name_of(refine));
      EXPECT_EQ(m.accuracy.missed_roots + m.accuracy.wrong_roots, 0u) << what;
      EXPECT_EQ(m.accuracy.false_hits + m.accuracy.early_hits, 0u) << what;
      EXPECT_EQ(m.accuracy.invalid_shaded, 0u) << what;
      EXPECT_GE(m.accuracy.invalid_flagged, roots) << what << ": the pole in front of each root";
      EXPECT_LE(m.accuracy.dt.p99, c.scene().march.tolerance) << what;
    }
    // The tests at a fixed step that may miss see the pole only where they fire on its step
    // (sign: where a step ends between the pole and the root; taylor and amp: where the slope
    // at an end points into the step); wherever they do, they now find the root behind it.
    for (IntervalTest test : {IntervalTest::sign, IntervalTest::taylor, IntervalTest::amp}) {
      const Measured m = c.measure({test, refine, 0, 0});
      const std::string what = std::string(name_of(test)) + "+" + std::string(name_of(refine));
      const AfterInvalid after = roots_after_an_invalid_one(c, m);
      std::printf("  %s: %zu rays met an invalid root, %zu of them hit the first root\n",
                  what.c_str(), after.rays, after.found);
      EXPECT_GT(after.rays, roots / 10) << what;
      // The sign test cannot see the rest of a step that holds two roots: a short chord through
      // the pole's sphere whose entry, root and exit all fall in one step (seen: 156 of 196).
      if (test == IntervalTest::sign)
        EXPECT_GE(after.found, after.rays * 3 / 4) << what;
      else
        EXPECT_EQ(after.found, after.rays) << what;
      EXPECT_GT(m.accuracy.missed_roots + m.accuracy.wrong_roots, roots / 2)
          << what << ": a step over the pole and the root shows f > 0 at both ends";
      EXPECT_EQ(m.accuracy.false_hits + m.accuracy.early_hits, 0u) << what;
      EXPECT_EQ(m.accuracy.invalid_shaded, 0u) << what;
    }
  }
}

// f = sqrt(x) + sqrt(y) + sqrt(z) - 1.2, NaN outside the positive octant.
TEST(BlindSpots, ANanAtAStepEndIsSearchedAroundSoTheLayerBesideTheDomainYieldsItsRoot) {
  const HardCase c("scenes/hard/nan-domain.toml", kWidth, kHeight);
  const size_t roots = c.reference_roots();
  ASSERT_GT(roots, c.pixels() / 50);
  // Before: a step from f > 0 straight into the NaN saw no sign change, and the sign test
  // missed every ray whose f < 0 layer behind the patch was thinner than the step (at 0.3, all
  // of them: the thickest layer is about 0.25).
  for (double step : {0.3, 0.1, 0.03}) {
    for (IntervalTest test : {IntervalTest::sign, IntervalTest::taylor}) {
      for (Refiner refine : all_refiners()) {
        const Measured m = c.measure({test, refine, step, 0});
        const std::string what = std::string(name_of(test)) + "+" + std::string(name_of(refine)) +
                                 " step " + std::to_string(step);
        EXPECT_LE(m.accuracy.missed_roots, roots / 200) << what;  // seen: 1 of 352
        EXPECT_EQ(m.accuracy.wrong_roots + m.accuracy.false_hits + m.accuracy.early_hits, 0u)
            << what;
        EXPECT_EQ(m.accuracy.invalid_shaded, 0u) << what;
      }
    }
  }
}

// The verdict reads the bracket at a fixed fraction of its start width (core::
// kValidityNarrowing), never at the tolerance: at every tolerance from 1e-3 to 1e-7 each ray
// meets the same invalid roots and hits the same surface, for every refiner. (Only the depth of
// a hit changes with the tolerance.) The tests at the fixed step that do not split sign changes
// (sign, taylor) take the same steps at every tolerance, so their verdicts must agree pixel for
// pixel; the others read the tolerance in the march itself (lipschitz's and amp's steps, the
// leaf searches of the never-missing tests).
TEST(BlindSpots, TheValidityVerdictIsTheSameAtEveryToleranceForEveryRefiner) {
  for (const char* file : {"scenes/hard/pole.toml", "scenes/hard/jump.toml",
                           "scenes/hard/pole-near-root.toml", "scenes/poster/blobby.toml"}) {
    const HardCase c(file, 96, 54);
    for (IntervalTest test : {IntervalTest::sign, IntervalTest::taylor}) {
      for (Refiner refine : all_refiners()) {
        const std::string what = std::string(file) + " " + std::string(name_of(test)) + "+" +
                                 std::string(name_of(refine));
        const Measured base = c.measure({test, refine, 0, 1e-5});
        for (double tol : {1e-3, 1e-4, 1e-6, 1e-7}) {
          const Measured m = c.measure({test, refine, 0, tol});
          size_t invalid_differ = 0, hit_differ = 0;
          for (size_t k = 0; k < c.pixels(); ++k) {
            invalid_differ += m.frame.invalid[k] != base.frame.invalid[k];
            hit_differ += m.frame.hit(k) != base.frame.hit(k);
          }
          EXPECT_EQ(invalid_differ, 0u) << what << " tol " << tol;
          EXPECT_EQ(hit_differ, 0u) << what << " tol " << tol;
          EXPECT_EQ(m.accuracy.invalid_shaded, 0u) << what << " tol " << tol;
          // Hits are on real roots at every tolerance, to that tolerance (or float's
          // resolution at t near 5, 5e-7, whichever is coarser).
          EXPECT_EQ(m.accuracy.false_hits + m.accuracy.wrong_roots,
                    base.accuracy.false_hits + base.accuracy.wrong_roots)
              << what << " tol " << tol;
          EXPECT_LE(m.accuracy.dt.p99, std::max(tol, 2e-6)) << what << " tol " << tol;
        }
      }
    }
  }
}

// A smooth f has no invalid roots. A step of hard/high-frequency holds up to three roots of a
// steep f between ends where |f| is small: a genuine root's bracket at w0 / 256 could keep max
// |f| above validity_shrink of the start, and it was judged invalid (sign + ridders, one ray of
// 64x36, then shaded at the next root, 0.21 further). The second look (march_core.h,
// refine_root) narrows once more and sees |f| fall with the width. Every test at the fixed step
// and every refiner, on the high-frequency sphere and the poster's blobby and torus.
TEST(BlindSpots, OnASmoothSurfaceNoRootIsJudgedInvalid) {
  struct Case {
    const char* file;
    int width, height;
  };
  for (const auto& [file, width, height] :
       {Case{"scenes/hard/high-frequency.toml", 64, 36},
        Case{"scenes/hard/high-frequency.toml", 128, 72},
        Case{"scenes/poster/blobby.toml", 128, 72}, Case{"scenes/poster/torus.toml", 128, 72}}) {
    const HardCase c(file, width, height);
    for (IntervalTest test : {IntervalTest::sign, IntervalTest::taylor, IntervalTest::amp}) {
      for (Refiner refine : all_refiners()) {
        const std::string what = std::string(file) + " " + std::to_string(width) + "x" +
                                 std::to_string(height) + " " + std::string(name_of(test)) + "+" +
                                 std::string(name_of(refine));
        const Measured m = c.measure({test, refine, 0, 0});
        EXPECT_EQ(m.accuracy.invalid_flagged, 0u) << what;
        EXPECT_EQ(m.accuracy.false_hits, 0u) << what;
      }
    }
  }
}

}  // namespace
}  // namespace isotrace::test
