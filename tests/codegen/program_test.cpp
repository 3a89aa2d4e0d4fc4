// One description, two dialects: for every scene, the GLSL and the CUDA program hold the same
// surface functions, the same dispatch with the same fallback, the same core parts and the same
// data; under `runtime` neither text changes when a value does, under `constants` both do.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <regex>
#include <set>

#include "common/codegen/emit.h"
#include "common/codegen/program.h"
#include "common/codegen/program_data.h"
#include "common/device_scene.h"
#include "common/march/method_names.h"
#include "common/scene/scene_loader.h"
#include "tests/support/scene_files.h"

namespace isotrace::codegen {
namespace {

bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

std::string print(const Plan& plan, Target target, Specialization s) {
  ProgramOptions o;
  o.target = target;
  o.specialize = s;
  return print_program(describe_program(plan, o)).text();
}

// The generated functions a program defines ("f_0", "f_dfdt_0", "grad_f_0").
std::set<std::string> generated_functions(const std::string& text) {
  std::set<std::string> out;
  static const std::regex def(
      R"((?:^|\n)(?:__device__ inline )?(?:float|vec3|Vec3f) ((?:f|f_dfdt|grad_f)_[0-9]+)\()");
  for (std::sregex_iterator it(text.begin(), text.end(), def), end; it != end; ++it)
    out.insert((*it)[1]);
  return out;
}

// "0 f_0", "0 grad_f_0": each case of the dispatch, by surface index and callee.
std::set<std::string> dispatch_cases(const std::string& text) {
  std::set<std::string> out;
  static const std::regex c(R"(case ([0-9]+): return (\w+)\()");
  for (std::sregex_iterator it(text.begin(), text.end(), c), end; it != end; ++it)
    out.insert(std::string((*it)[1]) + " " + std::string((*it)[2]));
  return out;
}

// The numbers of the compiled-in scene literal (`sc = ...;`), in order, whatever the dialect
// spells around them: identifiers are skipped whole, so the 3 of "vec3" is not a number.
std::vector<double> scene_literal_numbers(const std::string& text) {
  const size_t start = text.find(" sc = ");
  const size_t end = text.find(";\n", start);
  // GLSL's array constructors name their size ("LightData[1](...)"): not a value.
  const std::string literal =
      std::regex_replace(text.substr(start, end - start), std::regex(R"(\[[0-9]+\])"), "");
  static const std::regex token(
      R"((-?[0-9]+\.?[0-9]*(?:e[-+]?[0-9]+)?)f?|([A-Za-z_][A-Za-z_0-9]*))");
  std::vector<double> out;
  for (std::sregex_iterator it(literal.begin(), literal.end(), token), e; it != e; ++it)
    if ((*it)[1].matched) out.push_back(std::strtod((*it)[1].str().c_str(), nullptr));
  return out;
}

TEST(ProgramDescription, BothDialectsPrintTheSameSurfacesDispatchAndFallbackForEveryScene) {
  int compared = 0;
  for (const auto& file : test_support::scene_files()) {
    Plan plan = make_plan(load_scene(file.string()));
    size_t implicit = 0;
    for (const PlannedSurface& s : plan.surfaces)
      implicit += s.surface.kind == Surface::Kind::implicit;
    for (IntervalTest test : {IntervalTest::sign, IntervalTest::taylor}) {
      plan.march.test = test;
      const size_t per_surface = plan.needs_df_dt() ? 3 : 2;  // f, (f with df/dt,) grad f
      for (Specialization s : {Specialization::runtime, Specialization::constants}) {
        const std::string glsl = print(plan, Target::glsl_compute, s);
        const std::string cuda = print(plan, Target::cuda_kernel, s);
        EXPECT_EQ(generated_functions(glsl), generated_functions(cuda)) << file;
        EXPECT_EQ(generated_functions(glsl).size(), per_surface * implicit) << file;
        EXPECT_EQ(dispatch_cases(glsl), dispatch_cases(cuda)) << file;
        EXPECT_EQ(dispatch_cases(glsl).size(), per_surface * implicit) << file;
        // One fallback for an index with no implicit surface: NaN for f, in both.
        EXPECT_TRUE(contains(glsl, "  return uintBitsToFloat(0x7FC00000u);\n}")) << file;
        EXPECT_TRUE(contains(cuda, "  return __int_as_float(0x7fffffff);\n}")) << file;
        // The same parts of the core: the test and the refiner chosen, shadow rays or none.
        EXPECT_TRUE(
            contains(glsl, "// ---- test_" + std::string(isotrace::name_of(test)) + ".glsl"))
            << file;
        EXPECT_TRUE(contains(
            cuda, "kTest = isotrace::IntervalTest::" + std::string(isotrace::name_of(test))))
            << file;
        EXPECT_EQ(contains(glsl, "Ray shadow = "), plan.needs_shadows()) << file;
        EXPECT_TRUE(contains(cuda, std::string("#define ISOTRACE_SHADOW_RAYS ") +
                                       (plan.needs_shadows() ? "1" : "0")))
            << file;
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 40);
}

// newton reads df/dt along the ray whatever the test: under the sign test its program has the
// surfaces' f_dfdt (for the refiner) while the march's samples still carry f alone.
TEST(ProgramDescription, ANewtonProgramCarriesTheDerivativeForTheRefinerNotForTheSamples) {
  Scene scene = load_scene((test_support::source_root() / "scenes/poster/torus.toml").string());
  scene.march.test = IntervalTest::sign;
  scene.march.refine = Refiner::newton;
  const Plan plan = make_plan(scene);
  EXPECT_TRUE(plan.needs_df_dt());
  EXPECT_FALSE(plan.samples_df_dt());
  const std::string glsl = print(plan, Target::glsl_compute, Specialization::runtime);
  const std::string cuda = print(plan, Target::cuda_kernel, Specialization::runtime);
  for (const std::string* text : {&glsl, &cuda}) {
    EXPECT_TRUE(generated_functions(*text).count("f_dfdt_0"));
    EXPECT_TRUE(contains(*text, "surface_f_dfdt("));
  }
  EXPECT_TRUE(contains(glsl, "ray_f_dfdt("));
  EXPECT_TRUE(contains(glsl, "sample_f.glsl")) << "samples of f alone";
  EXPECT_FALSE(contains(glsl, "sample_f_dfdt.glsl"));
  EXPECT_TRUE(contains(cuda, "Refiner::newton"));
  // bisection under the sign test generates no derivative at all.
  scene.march.refine = Refiner::bisection;
  EXPECT_FALSE(
      generated_functions(print(make_plan(scene), Target::glsl_compute, Specialization::runtime))
          .count("f_dfdt_0"));
}

TEST(ProgramDescription, CompiledInTheSceneIsTheSameNumbersInBothDialects) {
  int compared = 0;
  for (const auto& file : test_support::scene_files()) {
    const Plan plan = make_plan(load_scene(file.string()));
    // GLSL lists one (zero) light where a scene has none, since its arrays cannot be empty.
    if (plan.lights.empty()) continue;
    const std::vector<double> glsl =
        scene_literal_numbers(print(plan, Target::glsl_compute, Specialization::constants));
    const std::vector<double> cuda =
        scene_literal_numbers(print(plan, Target::cuda_kernel, Specialization::constants));
    EXPECT_GT(glsl.size(), 30u) << file;
    EXPECT_EQ(glsl, cuda) << file;
    ++compared;
  }
  EXPECT_GE(compared, 10);
}

TEST(ProgramDescription, UnderRuntimeNoValueChangesEitherTextUnderConstantsEveryOneDoes) {
  for (const auto& file : test_support::scene_files()) {
    const Plan base = make_plan(load_scene(file.string()));
    Plan moved = base;
    moved.camera.eye[0] += 0.5;
    moved.image = {base.image.width / 2, base.image.height / 2};
    moved.march.step *= 0.5;
    moved.march.tolerance *= 2.0;
    moved.march.max_steps += 1;
    for (Param& p : moved.params) p.value += 0.125;
    for (Target t : {Target::glsl_fragment, Target::glsl_compute, Target::cuda_kernel}) {
      EXPECT_EQ(print(moved, t, Specialization::runtime), print(base, t, Specialization::runtime))
          << file << " " << name_of(t);
      EXPECT_NE(print(moved, t, Specialization::constants),
                print(base, t, Specialization::constants))
          << file << " " << name_of(t);
    }
  }
}

size_t leaf_offset(const DataType& type, const std::string& path) {
  for (const LeafOffset& l : leaf_offsets(type, LayoutRule::std140))
    if (l.path == path) return l.offset;
  ADD_FAILURE() << "no leaf " << path;
  return 0;
}

TEST(ProgramDescription, TheRunTimeBlocksAreTheDescriptionsValuesInEachLayout) {
  const Plan plan = test_support::plan_of("scenes/poster/torus.toml");
  ProgramOptions o;
  o.specialize = Specialization::runtime;
  o.target = Target::cuda_kernel;
  const GpuProgram p = describe_program(plan, o);
  const std::vector<std::byte> scene = cuda_scene_bytes(p);
  ASSERT_EQ(scene.size(), sizeof(core::SceneData<float>));
  EXPECT_EQ(std::memcmp(scene.data(), &p.scene, scene.size()), 0);
  const std::vector<std::byte> params = cuda_param_bytes(p);
  ASSERT_EQ(params.size(), 2 * sizeof(float));
  float r[2];
  std::memcpy(r, params.data(), sizeof r);
  EXPECT_EQ(r[0], 1.0f);
  EXPECT_EQ(r[1], 0.4f);
  // std140: ParamData first (8 bytes, a record: 16), then SceneData, last (scene_data.h).
  const std::vector<std::byte> block = glsl_uniform_block(p);
  const size_t scene_std140 = size_of(*scene_data_type_of_core(), LayoutRule::std140);
  ASSERT_EQ(block.size(), 16 + scene_std140);
  std::memcpy(r, block.data(), sizeof r);
  EXPECT_EQ(r[0], 1.0f);
  EXPECT_EQ(r[1], 0.4f);
  int width = 0;
  std::memcpy(&width, block.data() + 16 + leaf_offset(*scene_data_type_of_core(), "width"),
              sizeof width);
  EXPECT_EQ(width, plan.image.width);
}

// --precision double: the cuda bytes are core::SceneData<double> made in double (not the float
// data widened), the parameters doubles whole, and both dialects print double source.
TEST(ProgramDescription, ADoubleProgramsDataIsSceneDataOfDoubleAndItsParametersWhole) {
  const Plan plan = test_support::plan_of("scenes/poster/torus.toml");
  ProgramOptions o;
  o.target = Target::cuda_kernel;
  o.precision = Precision::f64;
  const GpuProgram p = describe_program(plan, o);
  const core::SceneData<double> sd = make_scene_data<double>(plan);
  const std::vector<std::byte> scene = cuda_scene_bytes(p);
  ASSERT_EQ(scene.size(), sizeof sd);
  EXPECT_EQ(std::memcmp(scene.data(), &sd, sizeof sd), 0);
  const std::vector<std::byte> params = cuda_param_bytes(p);
  ASSERT_EQ(params.size(), 2 * sizeof(double));
  double r[2];
  std::memcpy(r, params.data(), sizeof r);
  EXPECT_EQ(r[0], 1.0);
  EXPECT_EQ(r[1], 0.4) << "0.4 whole, not 0.4f";
  const std::string cuda = print_program(p).text();
  EXPECT_NE(cuda.find("__constant__ isotrace::core::SceneData<double> sc;"), std::string::npos);
  o.target = Target::glsl_compute;
  const std::string glsl = print_program(describe_program(plan, o)).text();
  EXPECT_NE(glsl.find("#define real double\n#define real3 dvec3\n"), std::string::npos);
  EXPECT_NE(glsl.find("  double tan_half_fov_y;"), std::string::npos);
  EXPECT_NE(glsl.find("lf"), std::string::npos);
  EXPECT_EQ(format_literal(0.1, glsl_dialect(Precision::f64)), "0.1lf");
  EXPECT_EQ(format_literal(0.1, cuda_dialect(Precision::f64)), "0.1");
  EXPECT_EQ(format_literal(1.0 / 3.0, cuda_dialect(Precision::f64)),
            "0.3333333333333333");  // shortest that round-trips
  EXPECT_EQ(format_literal(1.0 / 3.0, cuda_dialect()), "0.33333334f");
}

// Every scene's GLSL uniform block, in both precisions, has the scene's data last, so that
// nothing follows its array of lights (scene_data.h says why): building the block type checks
// it (an internal error otherwise), and the printed program declares the members in that order.
TEST(UniformBlockOrder, EveryScenesBlockEndsInTheScenesDataAndDeclaresItsMembersInTheBlocksOrder) {
  size_t blocks = 0;
  for (const std::filesystem::path& file : test_support::scene_files()) {
    const Plan plan = make_plan(load_scene(file.string()));
    for (Precision precision : {Precision::f32, Precision::f64}) {
      if (precision_refusal(plan, Target::glsl_compute, precision)) continue;  // GLSL's sin
      ProgramOptions o;
      o.target = Target::glsl_compute;
      o.specialize = Specialization::runtime;
      o.precision = precision;
      const GpuProgram program = describe_program(plan, o);
      const DataTypeRef block = glsl_uniform_block_type(program);
      ASSERT_FALSE(block->fields.empty());
      EXPECT_EQ(block->fields.back().name, kSceneSymbol) << file;
      EXPECT_FALSE(vector_tail_followed(*block)) << file;
      const std::string text = print_program(program).text();
      size_t at = text.find(std::string("uniform ") + kUniformBlock);
      ASSERT_NE(at, std::string::npos) << file;
      for (const DataField& member : block->fields) {
        const size_t next = text.find(" " + member.name + ";", at);
        ASSERT_NE(next, std::string::npos) << file << ": " << member.name << " out of order";
        at = next;
      }
      ++blocks;
    }
  }
  EXPECT_GE(blocks, 40u);  // every scene under scenes/, most in both precisions
}

}  // namespace
}  // namespace isotrace::codegen
