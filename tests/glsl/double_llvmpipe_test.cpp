// --precision double on both GLSL variants, on Mesa's llvmpipe through EGL (GL 4.5 core, so
// GL_ARB_gpu_shader_fp64): the twin templates printed in double agree with the cpu path in
// double on the poster scenes that GLSL can have in double; double reaches the tolerance on the
// far object in the scene's own frame, where float is many tolerances off; and what GLSL lacks
// in double (transcendental functions, the interval tests built on float bit steps) is refused
// with the exact message, never evaluated in float.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/cpu/cpu_path.h"
#include "common/reference/reference_render.h"
#include "compare/harness/accuracy.h"
#include "glsl_agreement.h"
#include "glsl_test_support.h"
#include "shader_path/glsl_path.h"

namespace isotrace {
namespace {

using glsl::Variant;

GlslPathOptions double_options(Variant variant, codegen::Precision p = codegen::Precision::f64) {
  GlslPathOptions o;
  o.variant = variant;
  o.backend = gl::Backend::egl;
  o.precision = p;
  return o;
}

Frame cpu_double_frame(const Plan& plan) {
  CpuRenderOptions options;
  options.threads = 2;
  options.double_precision = true;
  return CpuPath(options).render(plan, {}).frame;
}

Scene scene_at(const std::string& file, int width, int height) {
  Scene s = load_scene((glsl_test::source_root() / file).string());
  s.image = {width, height};
  return s;
}

class DoubleOnLlvmpipe : public ::testing::TestWithParam<Variant> {};

// Hit masks equal and depth equal in the float channel it is stored in (seen on llvmpipe, LLVM
// 15, 96x54: 0 mismatched pixels, median and max |dZ| 0 on both scenes, the same evaluations
// pixel for pixel; colour PSNR 147 dB torus, 139 dB three-spheres, RGB max 9e-7 and 4e-6, the
// highlight's power taken in float): held to llvmpipe's float limits, which are looser.
TEST_P(DoubleOnLlvmpipe, PosterScenesAgreeWithTheCpuPathInDouble) {
  if (auto why = glsl_unavailable_reason(gl::Backend::egl)) GTEST_SKIP() << *why;
  GlslPath path(double_options(GetParam()));
  for (const char* name : {"torus", "three-spheres"}) {
    const Plan plan = make_plan(scene_at(std::string("scenes/poster/") + name + ".toml", 96, 54));
    const Frame cpu = cpu_double_frame(plan);
    const Frame gl = path.render(plan, {}).frame;
    EXPECT_EQ(gl.metadata.at("precision"), "double");
    EXPECT_EQ(cpu.metadata.at("precision"), "double");
    // llvmpipe follows std140 in double: the host's bytes go up unmoved (block_relocation.h).
    EXPECT_EQ(gl.metadata.at("gl.uniform_block"), "std140");
    glsl_test::expect_agreement(
        cpu, gl, std::string(glsl::name_of(GetParam())) + " double vs cpu double, " + name,
        glsl_test::llvmpipe_limits());
  }
}

// Beyond the poster: every scene under scenes/ that GLSL has in double (no transcendental
// function; its own test sign or taylor: the others are refused) agrees with the cpu path in
// double at thumbnail size, shadows, planes, box bounds, hard cases and secondary rays
// included. The rest are counted as refused, each for the reason codegen gives. Seen at 48x27
// (both variants alike): 29 scenes agree, 8 refused; no hit mismatch and |dZ| 0 on every one;
// evaluation counts within 0.9 % except the grazing cases, hard/grazing-sphere 1.81 % and
// hard/grazing-mirror 1.56 %, whose grazing rays amplify an ulp of llvmpipe's double division
// or square root in Ridders' steps (in float the twin test allows them 9 and 13 %): so 3 % here.
TEST_P(DoubleOnLlvmpipe, EverySceneGlslHasInDoubleAgreesWithTheCpuPathInDouble) {
  if (auto why = glsl_unavailable_reason(gl::Backend::egl)) GTEST_SKIP() << *why;
  GlslPath path(double_options(GetParam()));
  const codegen::Target target = glsl::target_of(GetParam());
  int agreed = 0, refused = 0;
  for (const auto& file : test_support::sanitizer_sample(glsl_test::scene_files())) {
    Scene s = load_scene(file.string());
    s.image = {48, 27};
    const Plan plan = make_plan(s);
    if (codegen::precision_refusal(plan, target, codegen::Precision::f64)) {
      ++refused;
      continue;
    }
    const Frame cpu = cpu_double_frame(plan);
    if (std::none_of(cpu.z.begin(), cpu.z.end(), [](float z) { return std::isfinite(z); }))
      continue;  // nothing hit (hard/tangent-contact under its own test): nothing to compare
    glsl_test::Limits limits = glsl_test::llvmpipe_limits();
    limits.evaluations_rel = 0.03;
    glsl_test::expect_agreement(cpu, path.render(plan, {}).frame,
                                std::string(glsl::name_of(GetParam())) + " double vs cpu double, " +
                                    file.filename().string(),
                                limits);
    ++agreed;
  }
  std::printf("  %d scenes agree in double, %d refused on GLSL in double\n", agreed, refused);
  EXPECT_GE(agreed, test_support::kSanitizedBuild ? 3 : 10);  // a sample there
}

// tests/hard/precision_test.cpp's far object (a torus at x = 1e4) in the scene's frame: float
// rounds x to 2^-10 before any method sees it, double to 2^-40. GLSL in double reaches the
// tolerance with no wrong root, as the cpu path in double does; GLSL in float is many
// tolerances off (seen on llvmpipe at 96x54, the scene's taylor + ridders, both variants alike:
// double |dt| median 7.4e-8, p99 2.3e-7, no wrong, early, missed or false root; float median
// 8.1e-5, p99 8.6e-4, 50 wrong or early roots).
TEST_P(DoubleOnLlvmpipe, DoubleReachesTheToleranceOnTheFarObjectInTheScenesFrameAndFloatDoesNot) {
  if (auto why = glsl_unavailable_reason(gl::Backend::egl)) GTEST_SKIP() << *why;
  Scene scene = scene_at("scenes/hard/far-object.toml", 96, 54);
  scene.march.frame = SurfaceFrame::global;
  const Plan plan = make_plan(scene);
  reference::ReferenceOptions ro;
  ro.threads = 2;
  const ReferenceImage ref = render_reference(plan, ro);
  const auto accuracy = [&](codegen::Precision p) {
    GlslPath path(double_options(GetParam(), p));
    const Frame f = path.render(plan, {}).frame;
    EXPECT_EQ(f.metadata.at("march.frame"), "global");
    return measure_accuracy(f, ref, accuracy_options_for(plan), reference_probe(plan, ro));
  };
  const AccuracyReport d = accuracy(codegen::Precision::f64);
  const AccuracyReport f = accuracy(codegen::Precision::f32);
  const double tolerance = scene.march.tolerance;
  std::printf(
      "  far-object, global frame, %s: double |dt| median %.3g p99 %.3g, %zu wrong+early, "
      "%zu missed+false; float |dt| median %.3g p99 %.3g, %zu wrong+early\n",
      std::string(glsl::name_of(GetParam())).c_str(), d.dt.median, d.dt.p99,
      d.wrong_roots + d.early_hits, d.missed_roots + d.false_hits, f.dt.median, f.dt.p99,
      f.wrong_roots + f.early_hits);
  ASSERT_GT(d.reference_roots, d.pixels / 5);
  EXPECT_LE(d.dt.p99, tolerance);
  EXPECT_EQ(d.wrong_roots + d.early_hits + d.missed_roots + d.false_hits, 0u);
  EXPECT_GT(f.dt.median, 5 * tolerance);
  EXPECT_GT(f.dt.median, 100 * d.dt.median);
}

// scenes/hard/cancellation.toml ((x - 1)^10 - 1e-3 written out expanded: eleven terms up to
// 252 x^5 that cancel to 1e-3 at the roots): in float the sum is known to about 1e-5 there, so
// every refiner lands 7 to 9 tolerances off at p99 (docs/methods.md); in double the terms'
// rounding is 1e-13 and the march reaches the tolerance (seen on llvmpipe at 96x54, both
// variants: double |dt| median 6.7e-8, p99 2.3e-7, the cpu path's in double to the digit;
// float median 2.2e-5, p99 9.1e-5).
TEST_P(DoubleOnLlvmpipe, DoubleReachesTheToleranceOnTheCancellationCaseAndFloatDoesNot) {
  if (auto why = glsl_unavailable_reason(gl::Backend::egl)) GTEST_SKIP() << *why;
  const Plan plan = make_plan(scene_at("scenes/hard/cancellation.toml", 96, 54));
  reference::ReferenceOptions ro;
  ro.threads = 2;
  const ReferenceImage ref = render_reference(plan, ro);
  const auto accuracy = [&](codegen::Precision p) {
    GlslPath path(double_options(GetParam(), p));
    return measure_accuracy(path.render(plan, {}).frame, ref, accuracy_options_for(plan),
                            reference_probe(plan, ro));
  };
  const AccuracyReport d = accuracy(codegen::Precision::f64);
  const AccuracyReport f = accuracy(codegen::Precision::f32);
  const double tolerance = plan.march.tolerance;
  std::printf("  cancellation, %s: double |dt| median %.3g p99 %.3g; float median %.3g p99 %.3g\n",
              std::string(glsl::name_of(GetParam())).c_str(), d.dt.median, d.dt.p99, f.dt.median,
              f.dt.p99);
  ASSERT_GT(d.reference_roots, d.pixels / 5);
  EXPECT_LE(d.dt.p99, tolerance);
  EXPECT_EQ(d.wrong_roots + d.early_hits + d.missed_roots + d.false_hits, 0u);
  EXPECT_GT(f.dt.p99, 5 * tolerance);
  EXPECT_GT(f.dt.median, 100 * d.dt.median);
}

// The refusals, word for word: a scene whose f needs a transcendental function (the poster's
// blobby has sin and cos), and an interval test the twin has in float only.
TEST_P(DoubleOnLlvmpipe, WhatGlslLacksInDoubleIsRefusedByName) {
  if (auto why = glsl_unavailable_reason(gl::Backend::egl)) GTEST_SKIP() << *why;
  GlslPath path(double_options(GetParam()));
  const std::string where = GetParam() == Variant::compute
                                ? "path glsl-compute (GLSL compute shader)"
                                : "path glsl (GLSL fragment shader over a full-screen triangle)";
  try {
    path.render(make_plan(scene_at("scenes/poster/blobby.toml", 16, 9)), {});
    ADD_FAILURE() << "blobby rendered in double on GLSL";
  } catch (const Error& e) {
    EXPECT_EQ(e.message(),
              "surface 'blobby' (f = \"x^2 + y^2 + z^2 + sin(4*x) - cos(4*y) + sin(4*z) - 1\"): "
              "no GLSL can be generated: GLSL has no double-precision sin "
              "(GL_ARB_gpu_shader_fp64 has no transcendental functions); --precision double on "
              "the GLSL paths refuses it rather than evaluate it in float (the cpu and cuda "
              "paths march it in double)");
  }
  Scene torus = scene_at("scenes/poster/torus.toml", 16, 9);
  torus.march.test = IntervalTest::interval;
  try {
    path.render(make_plan(torus), {});
    ADD_FAILURE() << "the interval test rendered in double on GLSL";
  } catch (const Error& e) {
    EXPECT_EQ(e.message(),
              "test interval under --precision double on " + where +
                  ": the GLSL twin has it in float only: its interval and affine arithmetic "
                  "rounds outward by a float's ulp (floatBitsToInt in range.glsl) with float "
                  "libm bounds, and the never-missing tests' leaf search and the ray "
                  "polynomial's bounds are float's; in double the GLSL paths run the tests sign "
                  "and taylor (the cpu and cuda paths run every test)");
  }
  // The same scenes in float render as ever.
  GlslPath single(double_options(GetParam(), codegen::Precision::f32));
  EXPECT_NO_THROW(single.render(make_plan(torus), {}));
}

INSTANTIATE_TEST_SUITE_P(Variants, DoubleOnLlvmpipe,
                         ::testing::Values(Variant::fragment, Variant::compute),
                         [](const ::testing::TestParamInfo<Variant>& info) {
                           return info.param == Variant::fragment ? "fragment" : "compute";
                         });

}  // namespace
}  // namespace isotrace
