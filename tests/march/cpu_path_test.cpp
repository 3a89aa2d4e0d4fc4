// The cpu path behind the Path interface: timing per measured frame, metadata, the four
// configurations of the poster, and --highlight-invalid through the plan.
#include <gtest/gtest.h>

#include <cstdio>

#include "common/cpu/cpu_path.h"
#include "march_support.h"

namespace isotrace {
namespace {

TEST(CpuPath, TimesEveryMeasuredFrameAndNamesItsOptions) {
  const Plan plan = make_plan(test::poster_scene("torus", 64, 36));
  CpuPath path;
  const RenderResult r = path.render(plan, {.warmup = 1, .frames = 3});
  EXPECT_EQ(r.times.gpu_ms.size(), 3u);
  EXPECT_EQ(r.times.wall_ms.size(), 3u);
  for (double ms : r.times.wall_ms) EXPECT_GT(ms, 0.0);
  EXPECT_EQ(r.frame.width, 64);
  EXPECT_EQ(r.frame.metadata.at("path"), "cpu");
  EXPECT_EQ(r.frame.metadata.at("march.test"), "taylor");
  EXPECT_EQ(r.frame.metadata.at("march.refine"), "ridders");
  EXPECT_EQ(r.frame.metadata.at("march.step"), "0.3");
  EXPECT_FALSE(path.device().empty());
}

// Same samples, same brackets: wherever the sign test finds a root the Taylor test finds it
// too (or an earlier one), and the refiners agree to the tolerance. The Taylor test alone
// finds the grazes at the silhouette.
TEST(CpuPath, AllFourConfigurationsRunAndSignHitsAreTaylorHits) {
  const Scene scene = test::poster_scene("torus", 64, 36);
  auto render = [&](IntervalTest test, Refiner refine) {
    return CpuPath().render(make_plan(test::with_methods(scene, test, refine)), {}).frame;
  };
  for (Refiner refine : {Refiner::bisection, Refiner::ridders}) {
    const Frame sign = render(IntervalTest::sign, refine);
    const Frame taylor = render(IntervalTest::taylor, refine);
    long sign_only = 0, taylor_only = 0, later = 0;
    for (size_t k = 0; k < sign.pixel_count(); ++k) {
      if (sign.hit(k) && !taylor.hit(k)) ++sign_only;
      if (taylor.hit(k) && !sign.hit(k)) ++taylor_only;
      if (sign.hit(k) && taylor.hit(k) && taylor.z[k] > sign.z[k] + 1e-4f) ++later;
    }
    EXPECT_EQ(sign_only, 0);
    EXPECT_EQ(later, 0);
    EXPECT_GT(taylor_only, 0) << "the torus silhouette has grazes only Taylor sees";
    std::printf("torus 64x36 %s: %ld hits only the Taylor test finds\n",
                refine == Refiner::ridders ? "ridders" : "bisection", taylor_only);
  }
  const Frame a = render(IntervalTest::taylor, Refiner::bisection);
  const Frame b = render(IntervalTest::taylor, Refiner::ridders);
  for (size_t k = 0; k < a.pixel_count(); ++k) {
    ASSERT_EQ(a.hit(k), b.hit(k));
    if (a.hit(k)) {
      EXPECT_NEAR(a.z[k], b.z[k], 2e-5);
    }
  }
}

TEST(CpuPath, HighlightInvalidFromThePlanPaintsMagenta) {
  Scene scene = test::box_scene("floor(x) - 0.5", {-3.0, -1.0, -1.0}, {3.0, 1.0, 1.0},
                                {6.0, 2.0, 2.5}, 48, 27);
  scene.shading.highlight_invalid = true;
  const Frame f = CpuPath().render(make_plan(scene), {}).frame;
  long magenta = 0, invalid = 0;
  for (size_t k = 0; k < f.pixel_count(); ++k) {
    invalid += f.invalid[k] > 0;
    magenta += f.rgba[4 * k] == 1.0f && f.rgba[4 * k + 1] == 0.0f && f.rgba[4 * k + 2] == 1.0f;
  }
  EXPECT_GT(invalid, 0);
  EXPECT_EQ(magenta, invalid);
  EXPECT_EQ(f.metadata.at("highlight_invalid"), "true");
}

}  // namespace
}  // namespace isotrace
