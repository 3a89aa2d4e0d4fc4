// The large-coordinate hard cases (docs/design.md "Local frames") on both GLSL variants, on
// Mesa's llvmpipe through EGL, against the certified reference: the generated program reads
// each surface's frame from the scene data (frame_origin, view_origin, view_t) and marches from
// the ray's entry as the cpu path does, so an object at 1e4 or 1e6 keeps the accuracy of the same
// torus at the origin, and a camera 1e5 away only the float storage of t. `--frame global` shows
// the float rounding the local frame removes.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "common/reference/reference_render.h"
#include "compare/harness/accuracy.h"
#include "glsl_test_support.h"
#include "shader_path/glsl_path.h"

namespace isotrace {
namespace {

using glsl::Variant;

struct Measured {
  AccuracyReport local, global;
};

AccuracyReport measure(Scene scene, SurfaceFrame frame, Variant variant) {
  scene.march.frame = frame;
  const Plan plan = make_plan(scene);
  reference::ReferenceOptions ro;
  ro.threads = 2;
  const ReferenceImage ref = render_reference(plan, ro);
  GlslPath path(GlslPathOptions{variant, gl::Backend::egl, false, 8});
  const Frame f = path.render(plan, {}).frame;
  EXPECT_EQ(f.metadata.at("march.frame"), name_of(frame));
  return measure_accuracy(f, ref, accuracy_options_for(plan), reference_probe(plan, ro));
}

Scene far_scene(const std::string& name) {
  Scene s = load_scene((glsl_test::source_root() / ("scenes/hard/" + name + ".toml")).string());
  s.image = {120, 68};
  return s;
}

class FarScenesOnLlvmpipe : public ::testing::TestWithParam<Variant> {};

TEST_P(FarScenesOnLlvmpipe, FarObjectsInTheirFramesHaveTheOriginsAccuracyAndTheScenesFrameDoesNot) {
  if (auto why = glsl_unavailable_reason(gl::Backend::egl)) GTEST_SKIP() << *why;
  for (const char* name : {"far-object", "far-object-1e6"}) {
    SCOPED_TRACE(name);
    const Scene scene = far_scene(name);
    const double tolerance = scene.march.tolerance;
    const AccuracyReport local = measure(scene, SurfaceFrame::local, GetParam());
    const AccuracyReport global = measure(scene, SurfaceFrame::global, GetParam());
    std::printf(
        "  %s %s: local |dt| p99 %.3g, %zu wrong+early, %zu missed+false; global |dt| "
        "median %.3g, %zu wrong+early\n",
        name, std::string(glsl::name_of(GetParam())).c_str(), local.dt.p99,
        local.wrong_roots + local.early_hits, local.missed_roots + local.false_hits,
        global.dt.median, global.wrong_roots + global.early_hits);
    ASSERT_GT(local.reference_roots, local.pixels / 5);
    EXPECT_LE(local.dt.p99, tolerance);
    EXPECT_EQ(local.wrong_roots + local.early_hits, 0u);
    EXPECT_LE(local.missed_roots + local.false_hits, 2u);
    EXPECT_GT(global.dt.median, 5 * tolerance);
  }
}

TEST_P(FarScenesOnLlvmpipe, AFarCameraInTheSurfacesFrameKeepsOnlyTheFloatStorageOfT) {
  if (auto why = glsl_unavailable_reason(gl::Backend::egl)) GTEST_SKIP() << *why;
  const Scene scene = far_scene("far-camera");
  const AccuracyReport local = measure(scene, SurfaceFrame::local, GetParam());
  const double ulp_1e5 = std::ldexp(1.0, -7);
  ASSERT_GT(local.reference_roots, local.pixels / 5);
  EXPECT_LE(local.dt.max, scene.march.tolerance + ulp_1e5);
  EXPECT_EQ(local.wrong_roots + local.early_hits, 0u);
  EXPECT_LE(local.missed_roots + local.false_hits, 2u);
}

INSTANTIATE_TEST_SUITE_P(Variants, FarScenesOnLlvmpipe,
                         ::testing::Values(Variant::fragment, Variant::compute),
                         [](const ::testing::TestParamInfo<Variant>& info) {
                           return info.param == Variant::fragment ? std::string("fragment")
                                                                  : std::string("compute");
                         });

}  // namespace
}  // namespace isotrace
