// The heavy scenes of Singh and Narayanan's claims (scenes/heavy/: an algebraic surface of
// order 50, Blinn's blobby with 75 spheres, eight sine ripples): each loads, `check` finds
// nothing to warn about, Descartes' test is refused cleanly (every f is beyond its degree 12),
// and the cpu path at a small size meets the certified reference within the poster's limits:
// at most one pixel in a thousand wrong, the median |dt| within the march tolerance, no invalid
// root shaded. (The GLSL paths are held to the cpu path on every scene under scenes/, these
// included, by tests/glsl/render_llvmpipe_test.cpp.)
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "common/diagnose/findings.h"
#include "common/scene/scene_loader.h"
#include "cpu_against_reference.h"

namespace isotrace {
namespace {

Plan heavy_plan(const std::string& name, int w, int h) {
  Scene scene = load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/heavy/" + name + ".toml");
  scene.image = {w, h};
  return make_plan(scene);
}

class HeavyScene : public ::testing::TestWithParam<const char*> {};

TEST_P(HeavyScene, ChecksCleanAndRefusesDescartesByItsDegree) {
  const Plan plan = heavy_plan(GetParam(), 64, 36);
  for (const Warning& w : plan_warnings(plan)) ADD_FAILURE() << GetParam() << ": " << w.message;
  const auto refusal = test_refusal_error(IntervalTest::descartes, plan);
  ASSERT_TRUE(refusal.has_value());
  EXPECT_NE(refusal->message().find("degree at most 12"), std::string::npos) << refusal->message();
}

TEST_P(HeavyScene, CpuPathMeetsTheReferenceWithinThePostersLimits) {
  const Plan plan = heavy_plan(GetParam(), 64, 36);
  const AccuracyReport r = test_support::cpu_against_reference(plan);
  std::printf(
      "%s 64x36: %zu correct, %zu missed, %zu false, %zu early, %zu wrong, %zu uncertain; "
      "|dt| median %.3g p99 %.3g\n",
      GetParam(), r.correct_hits, r.missed_roots, r.false_hits, r.early_hits, r.wrong_roots,
      r.uncertain, r.dt.median, r.dt.p99);
  EXPECT_GT(r.correct_hits, r.compared / 10) << "the surface fills the picture";
  EXPECT_EQ(r.invalid_shaded, 0u);
  EXPECT_LE(r.missed_roots + r.false_hits + r.wrong_roots + r.early_hits, r.compared / 1000);
  EXPECT_LE(r.dt.median, plan.march.tolerance);
}

INSTANTIATE_TEST_SUITE_P(Scenes, HeavyScene,
                         ::testing::Values("chmutov-50", "blobby-75", "ripples-8"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace isotrace
