// The counting program (ISOTRACE_COUNT_SAMPLES_ONLY, the floor's counting frame) of both GLSL
// variants on Mesa's llvmpipe: its steps are the cpu path's counting frame's, within the
// agreement limits of the plain frames (tests/glsl/render_llvmpipe_test.cpp: llvmpipe's float
// arithmetic is the host's), and never more than the variant's own plain frame spends; the
// frame says what its steps count. Taylor samples and refinement (torus), a sign test whose
// misses take samples only (the torus again), shadow rays (rounded-cube-shadows).
#include <gtest/gtest.h>

#include <string>

#include "common/march/method_names.h"
#include "glsl_agreement.h"
#include "glsl_test_support.h"
#include "shader_path/glsl_path.h"

namespace isotrace {
namespace {

using glsl::Variant;

Plan small_plan(const std::string& scene, IntervalTest test) {
  Scene s = load_scene((glsl_test::source_root() / ("scenes/" + scene + ".toml")).string());
  s.image = {96, 54};
  s.march.test = test;
  return make_plan(s);
}

Frame cpu_counting_frame(const Plan& plan) {
  CpuRenderOptions o;
  o.threads = 2;
  o.count_samples_only = true;
  return CpuPath(o).render(plan, {}).frame;
}

Frame glsl_frame(const Plan& plan, Variant variant, bool count_samples_only) {
  GlslPathOptions o;
  o.variant = variant;
  o.backend = gl::Backend::egl;
  o.count_samples_only = count_samples_only;
  return GlslPath(o).render(plan, {}).frame;
}

class SampleCountOnLlvmpipe : public ::testing::TestWithParam<Variant> {};

TEST_P(SampleCountOnLlvmpipe, StepsAreTheCpuPathsSamples) {
  if (auto why = glsl_unavailable_reason(gl::Backend::egl)) GTEST_SKIP() << *why;
  struct Run {
    std::string scene;
    IntervalTest test;
  };
  for (const Run& run :
       {Run{"poster/torus", IntervalTest::taylor}, Run{"poster/torus", IntervalTest::sign},
        Run{"examples/rounded-cube-shadows", IntervalTest::taylor}}) {
    const std::string scene = run.scene + " " + std::string(name_of(run.test));
    SCOPED_TRACE(scene);
    const Plan plan = small_plan(run.scene, run.test);
    const Frame cpu = cpu_counting_frame(plan);
    const Frame gl = glsl_frame(plan, GetParam(), true);
    const Frame plain = glsl_frame(plan, GetParam(), false);
    EXPECT_EQ(gl.metadata.at(kStepsKey), kStepsOfSamples);
    EXPECT_EQ(plain.metadata.count(kStepsKey), 0u);
    glsl_test::Limits limits = glsl_test::llvmpipe_limits();
    limits.steps_mismatch_share = 1e-3;  // the torus's plain frames match exactly (0 pixels)
    glsl_test::expect_agreement(cpu, gl, std::string(glsl::name_of(GetParam())) + " " + scene,
                                limits);
    size_t more = 0, fewer = 0;
    for (size_t k = 0; k < gl.pixel_count(); ++k) {
      more += gl.steps[k] > plain.steps[k];
      fewer += gl.steps[k] < plain.steps[k];
    }
    EXPECT_EQ(more, 0u) << "pixels with more samples than evaluations";
    EXPECT_GT(fewer, 0u) << "no pixel evaluated anything but samples";
  }
}

INSTANTIATE_TEST_SUITE_P(BothVariants, SampleCountOnLlvmpipe,
                         ::testing::Values(Variant::fragment, Variant::compute),
                         [](const auto& info) {
                           return info.param == Variant::fragment ? std::string("fragment")
                                                                  : std::string("compute");
                         });

}  // namespace
}  // namespace isotrace
