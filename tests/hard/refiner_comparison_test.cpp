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
  for (const char* file : {"scenes/poster/torus.toml", "scenes/poster/blobby.toml",
                           "scenes/hard/grazing-torus.toml", "scenes/hard/kummer.toml",
                           "scenes/hard/pole.toml"}) {
    const HardCase c(file, 120, 68);
    const double tol = c.scene().march.tolerance;
    const Measured bisection = c.measure(taylor_bisection());
    for (const std::string& name : refiner_names()) {
      const Refiner refine = *parse_refiner(name);
      const Measured m = c.measure({IntervalTest::taylor, refine, 0, 0});
      std::printf("| %s | %s | %.2f | %zu | %.2g | %.2g |\n", c.scene().name.c_str(),
                  name.c_str(), m.evals_per_pixel, m.found(), m.accuracy.dt.median,
                  m.accuracy.dt.p99);
      EXPECT_EQ(m.found(), bisection.found()) << file << " " << name;
      EXPECT_EQ(m.accuracy.wrong_roots + m.accuracy.false_hits, 0u) << file << " " << name;
      EXPECT_LE(m.accuracy.dt.p99, tol) << file << " " << name;
      // The refiners that converge faster than linearly spend fewer evaluations than bisection
      // on every scene here; their median |dt| is far below the tolerance.
      if (refine != Refiner::bisection) {
        EXPECT_LT(m.evals_per_pixel, bisection.evals_per_pixel) << file << " " << name;
        EXPECT_LT(m.accuracy.dt.median, bisection.accuracy.dt.median) << file << " " << name;
      }
    }
  }
}

}  // namespace
}  // namespace isotrace::test
