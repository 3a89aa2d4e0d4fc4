// The plan the viewer edits: parameters and the camera reach the paths as uniforms (the
// generated code does not change), a bad expression leaves the last good plan in place.
#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "compare/viewer/view_model.h"
#include "shader_path/glsl_emitter.h"

#ifdef ISOTRACE_HAVE_CUDA
#include "cuda_path/kernel_source.h"
#endif

namespace isotrace::viewer {
namespace {

ViewModel torus() {
  return ViewModel(load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/poster/torus.toml"));
}

std::string fragment_source(const Plan& plan) {
  return glsl::emit_shader(plan, glsl::Variant::fragment).text();
}

TEST(ViewModel, MovingAParameterOrTheCameraLeavesTheGeneratedCodeUnchanged) {
  ViewModel model = torus();
  ASSERT_FALSE(model.plan().params.empty());
  const std::string glsl_before = fragment_source(model.plan());
#ifdef ISOTRACE_HAVE_CUDA
  const std::string cuda_before = cuda::generate_kernel_source(model.plan()).text;
#endif
  model.set_param(0, model.plan().params[0].value * 0.5);
  Camera camera = model.plan().camera;
  camera.eye[0] += 1.0;
  model.set_camera(camera);
  model.set_image(123, 45);
  EXPECT_EQ(fragment_source(model.plan()), glsl_before);
#ifdef ISOTRACE_HAVE_CUDA
  EXPECT_EQ(cuda::generate_kernel_source(model.plan()).text, cuda_before);
#endif
  EXPECT_DOUBLE_EQ(model.plan().params[0].value, model.initial_params()[0].value * 0.5);
}

TEST(ViewModel, AnEditedExpressionGivesNewCodeAndKeepsCameraAndParameters) {
  ViewModel model = torus();
  model.set_param(0, 1.25);
  Camera camera = model.plan().camera;
  camera.eye[1] = 3.5;
  model.set_camera(camera);
  const std::vector<size_t> editable = model.implicit_surfaces();
  ASSERT_EQ(editable.size(), 1u);
  const Plan edited = model.with_expression(editable[0], "x^2 + y^2 + z^2 - R^2");
  EXPECT_NE(fragment_source(edited), fragment_source(model.plan()));
  EXPECT_EQ(edited.surfaces[editable[0]].surface.f, "x^2 + y^2 + z^2 - R^2");
  EXPECT_DOUBLE_EQ(edited.params[0].value, 1.25);
  EXPECT_DOUBLE_EQ(edited.camera.eye[1], 3.5);
  // Not current until accepted (once both paths have built it).
  EXPECT_NE(model.plan().surfaces[editable[0]].surface.f, "x^2 + y^2 + z^2 - R^2");
  model.accept(edited);
  EXPECT_EQ(model.plan().surfaces[editable[0]].surface.f, "x^2 + y^2 + z^2 - R^2");
}

TEST(ViewModel, ABadExpressionIsAnErrorWithACaretAndTheLastGoodPlanStays) {
  ViewModel model = torus();
  const size_t k = model.implicit_surfaces().at(0);
  const std::string good = model.plan().surfaces[k].surface.f;
  try {
    model.with_expression(k, "x^2 + * y");
    FAIL() << "a broken expression compiled";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find('^'), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("x^2 + * y"), std::string::npos) << e.message();
    EXPECT_NE(e.key().find(".f"), std::string::npos) << e.key();
  }
  EXPECT_THROW(model.with_expression(k, "x^2 + q"), Error);  // q is not a parameter
  EXPECT_EQ(model.plan().surfaces[k].surface.f, good);
}

TEST(ViewModel, MarchOptionsMustStayPositive) {
  ViewModel model = torus();
  MarchOptions m = model.plan().march;
  m.step = 0.0;
  EXPECT_THROW(model.with_march(m), Error);
  m.step = 0.1;
  m.test = IntervalTest::sign;
  const Plan p = model.with_march(m);
  EXPECT_DOUBLE_EQ(p.march.step, 0.1);
  EXPECT_FALSE(p.needs_df_dt());
}

TEST(ViewModel, ASlidersRangeCentresOnTheLoadedValueAndReachZero) {
  const SliderRange r = slider_range(0.4);
  EXPECT_FLOAT_EQ(r.lo, -0.6f);
  EXPECT_FLOAT_EQ(r.hi, 1.4f);
  const SliderRange big = slider_range(-3.0);
  EXPECT_FLOAT_EQ(big.lo, -6.0f);
  EXPECT_FLOAT_EQ(big.hi, 0.0f);
}

}  // namespace
}  // namespace isotrace::viewer
