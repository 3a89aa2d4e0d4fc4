// What the generated GLSL holds: every scene's shader is valid GLSL in both variants, with both
// tests and under both specialisation policies; a sign-test shader has no derivative code; a
// scene without shadows has no shadow ray; under `runtime` the scene and the parameters are a
// uniform block (moving them changes no text) and under `constants` they are literals; and a
// broken surface is reported against the scene, not as a raw log.
#include <gtest/gtest.h>

#include "common/codegen/emit.h"
#include "common/error.h"
#include "glsl_test_support.h"
#include "shader_path/glsl_emitter.h"
#include "shader_path/glsl_validate.h"

namespace isotrace::glsl {
namespace {

using glsl_test::contains;

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const EmitOptions kRuntime{{}, codegen::Specialization::runtime, false};
const EmitOptions kConstants{{}, codegen::Specialization::constants, false};

TEST(GlslEmitter, EveryShaderOfEverySceneIsValidGlslInBothVariantsWithBothTestsAndPolicies) {
  const auto files = glsl_test::scene_files();
  ASSERT_GE(files.size(), 3u) << "no scenes under " << glsl_test::source_root() / "scenes";
  int checked = 0;
  for (const auto& file : files) {
    Plan plan = make_plan(load_scene(file.string()));
    for (IntervalTest test : {IntervalTest::sign, IntervalTest::taylor}) {
      plan.march.test = test;
      for (Variant variant : {Variant::fragment, Variant::compute}) {
        for (const EmitOptions& policy : {kRuntime, kConstants}) {
          const codegen::ProgramText source = emit_shader(plan, variant, policy);
          const Validation v = validate(source.text(), stage_of(variant));
          EXPECT_TRUE(v.ok) << file << " " << name_of(variant) << " test " << int(test) << " "
                            << codegen::name_of(policy.specialize) << ":\n"
                            << v.log;
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, int(files.size()) * 8);
  EXPECT_TRUE(validate(emit_fullscreen_vertex_shader().text(), Stage::vertex).ok);
}

TEST(GlslEmitter, APlanWithoutLightsOrImplicitSurfacesStillGivesValidGlsl) {
  Plan dark = glsl_test::plan_of("scenes/examples/rounded-cube-shadows.toml");
  dark.lights.clear();  // shadows asked for, but nothing to cast them
  const Plan spheres = glsl_test::plan_of("scenes/poster/three-spheres.toml");
  ASSERT_FALSE(spheres.has_implicit());
  for (const Plan* plan : {static_cast<const Plan*>(&dark), &spheres}) {
    for (Variant variant : {Variant::fragment, Variant::compute}) {
      for (const EmitOptions& policy : {kRuntime, kConstants}) {
        const codegen::ProgramText source = emit_shader(*plan, variant, policy);
        const Validation v = validate(source.text(), stage_of(variant));
        EXPECT_TRUE(v.ok) << plan->scene_name << " " << name_of(variant) << ":\n" << v.log;
      }
    }
  }
  // No light: the compiled-in scene says so (its light array still needs one element).
  EXPECT_TRUE(
      contains(emit_shader(dark, Variant::compute, kConstants).text(), "0,  // light_count"));
  EXPECT_FALSE(contains(emit_shader(dark, Variant::compute).text(), "Ray shadow"));
  EXPECT_FALSE(contains(emit_shader(spheres, Variant::compute).text(), "float f_0("));
}

TEST(GlslEmitter, SignTestShaderContainsNoDerivativeCode) {
  Plan plan = glsl_test::plan_of("scenes/poster/torus.toml");
  plan.march.test = IntervalTest::taylor;
  const std::string taylor = emit_shader(plan, Variant::compute).text();
  plan.march.test = IntervalTest::sign;
  const std::string sign = emit_shader(plan, Variant::compute).text();
  // The Taylor shader is the control: it has what the sign shader must not.
  EXPECT_TRUE(contains(taylor, "f_dfdt_0("));
  EXPECT_TRUE(contains(taylor, "df_dt"));
  for (const char* derivative : {"f_dfdt", "df_dt", "df/dt", "vec3 d, out float"})
    EXPECT_FALSE(contains(sign, derivative)) << derivative;
  EXPECT_TRUE(contains(sign, "grad_f_0("));  // normals still need the gradient
}

TEST(GlslEmitter, SceneWithoutShadowsHasNoShadowRay) {
  const Plan plain = glsl_test::plan_of("scenes/poster/torus.toml");
  ASSERT_FALSE(plain.needs_shadows());
  const Plan shadowed = glsl_test::plan_of("scenes/examples/rounded-cube-shadows.toml");
  ASSERT_TRUE(shadowed.needs_shadows());
  for (Variant variant : {Variant::fragment, Variant::compute}) {
    const std::string without = emit_shader(plain, variant).text();
    const std::string with = emit_shader(shadowed, variant).text();
    // trace_ray: its definition and the primary ray's call; a shadow ray is a third.
    EXPECT_EQ(count(without, "trace_ray("), 2u);
    EXPECT_EQ(count(with, "trace_ray("), 3u);
    EXPECT_FALSE(contains(without, "Ray shadow"));
    EXPECT_TRUE(contains(with, "Ray shadow = Ray(o, to * (1.0 / reach), real3(0.0), 0.0);"));
    EXPECT_FALSE(contains(without, "@splice"));
  }
}

TEST(GlslEmitter,
     UnderRuntimeParametersCameraAndLightsAreAUniformBlockSoMovingThemRecompilesNothing) {
  const Plan base = glsl_test::plan_of("scenes/poster/torus.toml");
  const std::string text = emit_shader(base, Variant::fragment, kRuntime).text();
  EXPECT_TRUE(contains(text,
                       "layout(std140, binding = 0) uniform IsoData {\n"
                       "  ParamData params;\n  SceneData sc;\n};"));
  EXPECT_TRUE(contains(text, "  float p_R;\n  float p_r;\n"));
  EXPECT_TRUE(contains(text, "params.p_R * params.p_R;"));
  EXPECT_TRUE(contains(text, "  CameraData camera;\n"));
  // The core's capacity (one layout), last (scene_data.h says why).
  EXPECT_TRUE(contains(text, "  LightData lights[8];  // last: scene_data.h says why\n};\n"));
  Plan moved = base;
  moved.params[0].value += 0.25;
  moved.camera.eye = {1.0, 3.0, 5.0};
  moved.image = {320, 180};
  moved.lights[0].position = {-1.0, 2.0, 3.0};
  moved.lights[0].color = {0.5, 0.5, 0.5};
  moved.march.step = 0.2;
  moved.march.tolerance = 1e-4;
  EXPECT_EQ(emit_shader(moved, Variant::fragment, kRuntime).text(), text);
  // The same moves under `constants` change the text: every one of them is a literal.
  const std::string constants = emit_shader(base, Variant::fragment, kConstants).text();
  EXPECT_NE(emit_shader(moved, Variant::fragment, kConstants).text(), constants);
  EXPECT_TRUE(contains(constants, "const ParamData params = ParamData(1.0, 0.4);"));
  EXPECT_FALSE(contains(constants, "uniform"));
}

TEST(GlslEmitter, MarchConstantsAreThePlansValues) {
  Plan plan = glsl_test::plan_of("scenes/poster/torus.toml");
  plan.march.step = 0.125;
  plan.march.tolerance = 3e-6;
  plan.march.max_refine = 7;
  plan.march.max_steps = 999;
  plan.march.max_split = 4;
  plan.march.validity_shrink = 0.5;
  const std::string text = emit_shader(plan, Variant::compute, kConstants).text();
  const auto& d = codegen::glsl_dialect();
  // MarchData(step, tolerance, validity_shrink, shadow_bias, max_refine, max_steps, max_split).
  EXPECT_TRUE(contains(text, "MarchData(" + codegen::format_literal(0.125, d) + ", " +
                                 codegen::format_literal(3e-6, d) + ", 0.5, " +
                                 codegen::format_literal(float(100.0 * 3e-6), d) +
                                 ", 7, 999, 4),  // march"))
      << text;
  // The split stack is sized for the plan's depth, under either policy: 4 entries, not the
  // core's bound.
  for (const EmitOptions& policy : {kRuntime, kConstants}) {
    const std::string t = emit_shader(plan, Variant::compute, policy).text();
    EXPECT_TRUE(contains(t, "const int kSplitStackDepth = 4;"));
    // The refiner is chosen at generation time: only one is in the text.
    EXPECT_TRUE(contains(t, "refine_ridders.glsl"));
    EXPECT_FALSE(contains(t, "refine_bisection.glsl"));
  }
  EXPECT_FALSE(contains(emit_shader(plan, Variant::compute, kRuntime).text(), "MarchData("));
}

TEST(GlslEmitter, TheComputeLayoutIsTheAskedWorkGroupAndTheFragmentShaderHasNone) {
  const Plan plan = glsl_test::plan_of("scenes/poster/torus.toml");
  EXPECT_TRUE(contains(emit_shader(plan, Variant::compute).text(),
                       "layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;"));
  const EmitOptions wide_group{{32, 4}, codegen::kDefaultSpecialization, false};
  const std::string wide = emit_checked_shader(plan, Variant::compute, wide_group).text();
  EXPECT_TRUE(contains(wide, "layout(local_size_x = 32, local_size_y = 4, local_size_z = 1) in;"));
  EXPECT_FALSE(contains(emit_shader(plan, Variant::fragment, wide_group).text(), "local_size_x"));
  ASSERT_TRUE(parse_compute_group("16x8").has_value());
  EXPECT_EQ(parse_compute_group("16x8")->x, 16);
  EXPECT_EQ(parse_compute_group("16x8")->y, 8);
  for (const char* bad : {"", "8", "8x", "x8", "0x8", "8x-1", "64x64", "8x8x1", "8*8", "8x8 ",
                          "100000x100000", "1024x2"})
    EXPECT_FALSE(parse_compute_group(bad).has_value()) << bad;
}

TEST(GlslEmitter, HeaderNamesTheSceneTheExpressionAsWrittenAndWhatIsCompiledIn) {
  const Plan plan = glsl_test::plan_of("scenes/poster/torus.toml");
  for (const EmitOptions& policy : {kRuntime, kConstants}) {
    const std::string text = emit_shader(plan, Variant::fragment, policy).text();
    const bool constants = policy.specialize == codegen::Specialization::constants;
    EXPECT_EQ(text.rfind("#version 450 core\n", 0), 0u);
    EXPECT_TRUE(contains(text, "scene \"torus\""));
    EXPECT_TRUE(contains(text, "f = " + plan.surfaces[0].surface.f));
    EXPECT_TRUE(contains(
        text, "// Specialisation: " + std::string(codegen::name_of(policy.specialize)) + "."));
    const size_t run_time_list = text.find("// Read at run time");
    EXPECT_EQ(run_time_list == std::string::npos, constants);
    int compiled_in = 0;
    for (const auto& [key, value] : plan.options()) {
      if (key == "scene" || key == "scene.path") continue;  // the first line names them
      // What decides the code is compiled in under either policy; the values only under
      // `constants`.
      const bool code = key == "march.test" || key == "march.refine" || key == "march.max_split" ||
                        key == "shading.shadows" || key.rfind("surface[", 0) == 0;
      // Compiled in: the value is in the text. Read at run time: only the name is, so that the
      // text does not change with the value.
      const bool in = code || constants;
      EXPECT_EQ(contains(text, "//   " + key + " = " + value + "\n"), in) << key;
      if (!in) {
        EXPECT_TRUE(contains(text.substr(run_time_list), " " + key)) << key;
      }
      compiled_in += in;
    }
    EXPECT_GE(compiled_in, constants ? 18 : 5);
  }
}

// A Plan whose surface code makes invalid GLSL: value v(n) reads v(n+1), defined after it.
Plan plan_with_broken_surface(int& undefined_value) {
  Plan plan = glsl_test::plan_of("scenes/poster/torus.toml");
  expr::Program& f = plan.surfaces[0].code.f;
  const int n = int(f.code.size());
  const int result = f.outputs[0];
  f.code.push_back(expr::Instr{expr::Op::mul, n + 1, result, 0.0, -1});
  f.code.push_back(expr::Instr{expr::Op::add, result, result, 0.0, -1});
  f.outputs[0] = n;
  undefined_value = n + 1;
  return plan;
}

TEST(GlslEmitter, InvalidGeneratedCodeIsReportedAgainstTheSurfaceWithTheOffendingLine) {
  int undefined_value = 0;
  const Plan plan = plan_with_broken_surface(undefined_value);
  const Surface& surface = plan.surfaces[0].surface;
  const std::string name = std::string("v").append(std::to_string(undefined_value));
  for (Variant variant : {Variant::fragment, Variant::compute}) {
    try {
      emit_checked_shader(plan, variant);
      ADD_FAILURE() << "glslang accepted GLSL that reads " << name << " before defining it";
    } catch (const Error& e) {
      const std::string text = e.format();
      EXPECT_EQ(e.key(), surface.name + ".f") << text;
      EXPECT_EQ(e.where().file, surface.f_where.file) << text;
      EXPECT_GT(e.where().line, 0) << text;
      EXPECT_TRUE(contains(text, "surface 'torus'")) << text;
      EXPECT_TRUE(contains(text, surface.f)) << text;  // the expression as written
      EXPECT_TRUE(contains(text, "generated line ")) << text;
      EXPECT_TRUE(
          contains(text, "`  float v" + std::to_string(undefined_value - 1) + " = " + name + " * "))
          << text;  // the offending line itself, quoted
      EXPECT_TRUE(contains(text, "undeclared identifier")) << text;
      EXPECT_FALSE(contains(text, "ERROR: 0:")) << text;      // not the raw log
      EXPECT_EQ(text.find('\n'), std::string::npos) << text;  // one line
    }
  }
}

TEST(GlslEmitter, SurfaceWhoseCodeCannotBeGeneratedIsReportedAgainstTheScene) {
  Plan plan = glsl_test::plan_of("scenes/poster/torus.toml");
  // A parameter the plan does not have: the emitter refuses before glslang is asked.
  for (expr::Instr& in : plan.surfaces[0].code.f.code)
    if (in.op == expr::Op::param) in.index = 7;
  try {
    emit_shader(plan, Variant::fragment);
    ADD_FAILURE() << "a surface reading parameter #7 of 2 was emitted";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "torus.f");
    EXPECT_TRUE(contains(e.message(), "surface 'torus'")) << e.format();
    EXPECT_TRUE(contains(e.message(), "no GLSL can be generated")) << e.format();
    EXPECT_TRUE(contains(e.message(), "parameter #7")) << e.format();
  }
}

TEST(GlslEmitter, ErrorOutsideAnySurfaceNamesTheTemplateItCameFrom) {
  const Plan plan = glsl_test::plan_of("scenes/poster/torus.toml");
  const codegen::ProgramText source = emit_shader(plan, Variant::compute);
  int line = 0;
  for (const codegen::SourceSection& s : source.sections())
    if (s.origin == "glsl/march.glsl") line = s.first_line + 3;
  ASSERT_GT(line, 0);
  const Error e = shader_error(plan, source, Variant::compute, {{line, "made-up failure"}}, "test");
  EXPECT_TRUE(contains(e.message(), "(in glsl/march.glsl)")) << e.format();
  EXPECT_TRUE(contains(e.message(), std::string("`").append(source.line(line)).append("`")))
      << e.format();
  EXPECT_EQ(e.key(), "glsl");
}

}  // namespace
}  // namespace isotrace::glsl
