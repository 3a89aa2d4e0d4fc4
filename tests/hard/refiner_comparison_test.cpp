// Every refiner against bisection and Ridders on the poster's implicit scenes and on hard cases:
// evaluations per pixel to the scene's tolerance, and the |dt| they reach against the certified
// reference, under the Taylor test at the scene's step (the march is the same for all, so the
// evaluations differ only in refinement). The table it prints is docs/methods.md's.
#include <gtest/gtest.h>

#include "tests/hard/hard_case.h"

namespace isotrace::test {
namespace {

TEST(RefinerComparison, EveryRefinerFindsBisectionsRootsToTheToleranceAndTheFastOnesForLess) {
  std::printf("| scene | refiner | evals/pixel | found | \\|dt\\| median | p99 |\n");
  for (const char* file :
       {"scenes/poster/torus.toml", "scenes/poster/blobby.toml", "scenes/hard/grazing-torus.toml",
        "scenes/hard/kummer.toml", "scenes/hard/pole.toml"}) {
    const HardCase c(file, 120, 68);
    const double tol = c.scene().march.tolerance;
    const Measured bisection = c.measure(taylor_bisection());
    for (const std::string& name : refiner_names()) {
      const Refiner refine = *parse_refiner(name);
      const Measured m = c.measure({IntervalTest::taylor, refine, 0, 0});
      std::printf("| %s | %s | %.2f | %zu | %.2g | %.2g |\n", c.scene().name.c_str(), name.c_str(),
                  m.evals_per_pixel, m.found(), m.accuracy.dt.median, m.accuracy.dt.p99);
      EXPECT_EQ(m.found(), bisection.found()) << file << " " << name;
      EXPECT_EQ(m.accuracy.wrong_roots + m.accuracy.false_hits, 0u) << file << " " << name;
      EXPECT_LE(m.accuracy.dt.p99, tol) << file << " " << name;
      // The refiners that converge faster than linearly reach a median |dt| far below
      // bisection's, and on smooth roots for fewer evaluations. Not on the pole scene, where
      // most brackets close on a pole: bisection's 8 halvings to the check's width are as
      // cheap as anything on 1/x, and the fits and chords do worse there (seen, evaluations per
      // pixel: bisection 9.5, brent 9.5, ridders 10.2, illinois 11.6, newton 11.8; since the
      // march starts at the bounds' entry: bisection 9.60, brent 9.50). None gains more than a
      // few per cent there.
      if (refine != Refiner::bisection) {
        EXPECT_LT(m.accuracy.dt.median, bisection.accuracy.dt.median) << file << " " << name;
        if (c.scene().name != "pole")
          EXPECT_LT(m.evals_per_pixel, bisection.evals_per_pixel) << file << " " << name;
        else
          EXPECT_GE(m.evals_per_pixel, 0.97 * bisection.evals_per_pixel) << name;
      }
    }
  }
}

}  // namespace
}  // namespace isotrace::test
