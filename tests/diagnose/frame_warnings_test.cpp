// An image that comes back empty is never returned in silence: frame_warnings names the cause
// that the probe of the cpu marcher found.
#include <gtest/gtest.h>

#include "common/cpu/cpu_render.h"
#include "common/diagnose/findings.h"
#include "tests/diagnose/scene_text.h"

namespace isotrace {
namespace {

using testing_scenes::implicit_plan;

std::vector<std::string> causes(const std::vector<Warning>& warnings) {
  std::vector<std::string> out;
  for (const Warning& w : warnings) out.push_back(w.cause);
  return out;
}

using Causes = std::vector<std::string>;

Frame render(const Plan& plan) {
  CpuRenderOptions options;
  return render_frame<float>(plan, options);
}

TEST(FrameWarnings, AnImageWithAHitHasNone) {
  const Plan plan = implicit_plan("x^2+y^2+z^2-1");
  EXPECT_TRUE(frame_warnings(plan, render(plan), "cpu").empty());
}

TEST(FrameWarnings, EverySampleNaNIsTheCause) {
  const Plan plan = implicit_plan("0/0");
  const std::vector<Warning> w = frame_warnings(plan, render(plan), "cpu");
  ASSERT_EQ(causes(w), (Causes{"empty-image", "probe-not-finite"}));
  EXPECT_NE(w[0].message.find("the cpu image (16x16) has no hit pixel"), std::string::npos);
}

TEST(FrameWarnings, AMarchStoppedByMaxStepsIsTheCause) {
  const Plan plan = implicit_plan("x^2+y^2+z^2-1", "[march]\nstep = 1e-4\n");
  const std::vector<Warning> w = frame_warnings(plan, render(plan), "cpu");
  ASSERT_EQ(causes(w), (Causes{"empty-image", "probe-max-steps"}));
  EXPECT_NE(w[1].message.find("stopped at max_steps = 4096"), std::string::npos) << w[1].message;
}

TEST(FrameWarnings, AStepOfZeroInFloatStopsEveryRayAtMaxSteps) {
  const Plan plan = implicit_plan("x^2+y^2+z^2-1", "[march]\nstep = 1e-300\nmax_steps = 64\n");
  const std::vector<Warning> w = frame_warnings(plan, render(plan), "cpu");
  ASSERT_EQ(causes(w), (Causes{"empty-image", "probe-max-steps"}));
  const ProbeCounts probe = probe_march(plan);
  EXPECT_GT(probe.rays_in_bounds, 0);
  EXPECT_EQ(probe.rays_cut_short, probe.rays_in_bounds);
}

TEST(FrameWarnings, AMarchThatCrossesTheBoundsIsNotCutShort) {
  // Just enough steps: 3.0 / 0.001 = 3000 intervals across the diameter, max_steps 3001.
  const Plan plan = implicit_plan("x^2+y^2+z^2+1", "[march]\nstep = 1e-3\nmax_steps = 3001\n");
  const ProbeCounts probe = probe_march(plan);
  EXPECT_GT(probe.rays_in_bounds, 0);
  EXPECT_EQ(probe.rays_cut_short, 0);
}

TEST(FrameWarnings, BoundsOutOfViewAreTheCause) {
  const Plan plan = implicit_plan("x^2+y^2+z^2-1", "", "center = [0.0, 40.0, 0.0], radius = 1.5");
  EXPECT_EQ(causes(frame_warnings(plan, render(plan), "cpu")),
            (Causes{"empty-image", "probe-outside-bounds"}));
}

TEST(FrameWarnings, ASurfaceWithoutARootIsStillAnEmptyImage) {
  const Plan plan = implicit_plan("x^2+y^2+z^2+1");
  const std::vector<Warning> w = frame_warnings(plan, render(plan), "cpu");
  ASSERT_EQ(causes(w), Causes{"empty-image"});
  EXPECT_NE(w[0].message.find("the probe found no march cut short"), std::string::npos);
}

}  // namespace
}  // namespace isotrace
