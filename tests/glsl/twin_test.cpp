// The guard against drift between the marching core (common/march/*.h, compiled for the cpu and
// cuda paths) and its GLSL twin (common/march/glsl/*.glsl). GLSL has no templates, references or
// `if constexpr`, so the twin is written by hand; these tests make a change to one side that
// the other does not follow fail here:
//   - every function of the core has its named twin in the GLSL templates (or a GLSL builtin
//     that does the same), and every function of the templates is some core function's twin;
//   - every interval test and refiner of the method tables has its rule in C++ and its template;
//   - on llvmpipe the twin agrees with the core within limits on every scene under scenes/, for
//     every interval test and refiner and under both specialisation policies; the bit-exact
//     statement (the same evaluations on every pixel) is tests/codegen/glsl_twin_on_host_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "common/codegen/templates.h"
#include "common/march/method_names.h"
#include "common/march/method_traits.h"
#include "glsl_agreement.h"
#include "glsl_test_support.h"
#include "shader_path/glsl_path.h"
#include "tests/support/twinned_methods.h"

namespace isotrace {
namespace {

// Core function -> its GLSL twin. A twin spelled "builtin:" is GLSL's own function, which the
// core's helper stands in for because C++ without headers has none.
const std::map<std::string, std::string>& twin_table() {
  static const std::map<std::string, std::string> t = {
      // core_math.h
      {"core_sqrt", "builtin:sqrt"},
      {"core_abs", "builtin:abs"},
      {"core_pow", "builtin:pow"},
      {"core_min", "builtin:min"},
      {"core_max", "builtin:max"},
      {"core_clamp", "builtin:clamp"},
      {"infinity", "infinity"},
      {"is_nan", "is_nan"},
      {"negative", "negative"},
      {"sign_change", "sign_change"},
      // vec.h: GLSL's vectors have the operators; dot is written out (the builtin may sum in
      // another order), and normalize keeps a zero vector zero.
      {"operator+", "builtin:+"},
      {"operator-", "builtin:-"},
      {"operator*", "builtin:*"},
      {"operator+=", "builtin:+="},
      {"dot", "dot3"},
      {"cross", "builtin:cross"},
      {"length", "builtin:sqrt(dot3(a, a))"},
      {"normalize", "normalize_safe"},
      {"along", "along"},
      // camera.h, geometry.h
      {"primary_ray", "primary_ray"},
      {"empty", "span_empty"},
      {"sphere_roots", "sphere_roots"},
      {"intersect_sphere", "intersect_sphere"},
      {"intersect_plane", "intersect_plane"},
      {"clip_sphere", "clip_sphere"},
      {"clip_slab", "clip_slab"},
      {"clip_box", "clip_box"},
      {"clip_to_bounds", "clip_to_bounds"},
      {"clip_sphere_from", "clip_sphere_from"},
      {"clip_box_from", "clip_box_from"},
      {"clip_to_frame_bounds", "clip_to_frame_bounds"},
      // interval_tests.h, refiners.h: one template per method (see the method test below).
      {"fires", "test_fires"},
      {"begin", "test_begin"},
      {"step", "test_step"},
      {"check", "test_check"},
      {"widen", "test_widen"},
      {"distance_step", "distance_step"},
      {"taylor_fires", "taylor_fires"},
      {"narrow", "narrow"},
      {"count_sample", "count_sample"},
      {"count_evaluations", "count_evaluations"},
      // ray_poly.h, twinned by glsl/ray_poly.glsl
      {"descartes_slack", "descartes_slack"},
      {"descartes_may_have_root", "descartes_may_have_root"},
      {"refine", "refine"},
      // march_core.h
      {"operator()", "ray_f"},
      {"with_slope", "ray_f_dfdt"},
      {"sample_at", "sample_at"},
      {"find_bracket", "find_bracket"},
      {"refine_root", "refine_root"},
      {"entry_ray", "entry_ray"},
      {"march_surface", "march_surface"},
      {"trace_ray", "trace_ray"},
      {"surface_normal", "surface_normal"},
      {"shade_hit", "shade_hit"},
      {"render_ray", "render_ray"},
      {"render_pixel", "render_pixel"},
      // SceneShape: the GLSL program's own constants, printed with its data (print_program.cpp)
      {"surface_count", "none: the printed constant kSurfaceCount"},
      {"light_count", "none: the printed constant kLightCount"},
      {"kind", "none: the printed function surface_kind"},
      // secondary.h, supersample.h: twinned by glsl/secondary.glsl and glsl/supersample.glsl
      {"schlick", "schlick"},
      {"reflect_dir", "reflect_dir"},
      {"refract_dir", "refract_dir"},
      {"render_ray_bounced", "render_ray_bounced"},
      {"sample_ray", "sample_ray"},
      {"render_pixel_rays", "render_pixel_rays"},
      // shade.h
      {"face_forward", "face_forward"},
      {"blinn_phong", "blinn_phong"},
      {"invalid_highlight", "invalid_highlight"},
      // core_math.h, for range.h: GLSL has these built in.
      {"core_floor", "builtin:floor"},
      {"core_ceil", "builtin:ceil"},
      {"core_exp", "builtin:exp"},
      {"core_log", "builtin:log"},
      {"core_sin", "builtin:sin"},
      {"core_cos", "builtin:cos"},
      {"core_tan", "builtin:tan"},
      {"core_asin", "builtin:asin"},
      {"core_acos", "builtin:acos"},
      {"core_atan", "builtin:atan"},
      {"core_atan2", "builtin:atan"},
      {"core_sincos", "none: the cuda programs' sincos; GLSL calls sin and cos"},
      {"float_bits", "builtin:floatBitsToInt"},
      {"bits_float", "builtin:intBitsToFloat"},
      {"double_bits", "none: double precision, host only"},
      {"bits_double", "none: double precision, host only"},
      // march_core.h: the leaf search of never-missing tests.
      {"search_leaf", "search_leaf"},
      {"search_domain_edge", "search_domain_edge"},
      // range.h, twinned by glsl/range.glsl
      {"r_point", "r_point"},
      {"r_contains_zero", "r_contains_zero"},
      {"next_up", "next_up"},
      {"next_down", "next_down"},
      {"step_down", "step_down"},
      {"step_up", "step_up"},
      {"add_down", "add_down"},
      {"add_up", "add_up"},
      {"mul_down", "mul_down"},
      {"mul_up", "mul_up"},
      {"div_down", "div_down"},
      {"div_up", "div_up"},
      {"sqrt_down", "sqrt_down"},
      {"sqrt_up", "sqrt_up"},
      {"min4", "min4"},
      {"max4", "max4"},
      {"r_nan", "r_nan"},
      {"r_entire", "r_entire"},
      {"r_add", "r_add"},
      {"r_sub", "r_sub"},
      {"r_neg", "r_neg"},
      {"mul_bound_down", "mul_bound_down"},
      {"mul_bound_up", "mul_bound_up"},
      {"r_mul", "r_mul"},
      {"r_div", "r_div"},
      {"r_sqrt", "r_sqrt"},
      {"r_abs", "r_abs"},
      {"r_min", "r_min"},
      {"r_max", "r_max"},
      {"r_floor", "r_floor"},
      {"sign_of", "sign_of"},
      {"r_sign", "r_sign"},
      {"libm_error", "libm_error"},
      {"widen_libm", "widen_libm"},
      {"r_exp", "r_exp"},
      {"r_log", "r_log"},
      {"r_pow", "r_pow"},
      {"r_sin", "r_sin"},
      {"r_cos", "r_cos"},
      {"r_tan", "r_tan"},
      {"r_asin", "r_asin"},
      {"r_acos", "r_acos"},
      {"r_atan", "r_atan"},
      {"r_atan2", "r_atan2"},
      {"r_segment", "r_segment"},
      // affine.h, twinned by glsl/affine.glsl
      {"rounding_unit", "rounding_unit"},
      {"round_error", "round_error"},
      {"a_point", "a_point"},
      {"a_segment", "a_segment"},
      {"a_range", "a_range"},
      {"a_from_range", "a_from_range"},
      {"a_contains_zero", "a_contains_zero"},
      {"a_add", "a_add"},
      {"a_neg", "a_neg"},
      {"a_sub", "a_sub"},
      {"a_mul", "a_mul"},
      {"a_div", "a_div"},
      {"a_sqrt", "a_sqrt"},
      {"a_abs", "a_abs"},
      {"a_floor", "a_floor"},
      {"a_sign", "a_sign"},
      {"a_exp", "a_exp"},
      {"a_log", "a_log"},
      {"a_sin", "a_sin"},
      {"a_cos", "a_cos"},
      {"a_tan", "a_tan"},
      {"a_asin", "a_asin"},
      {"a_acos", "a_acos"},
      {"a_atan", "a_atan"},
      {"a_atan2", "a_atan2"},
      {"a_pow", "a_pow"},
      {"a_min", "a_min"},
      {"a_max", "a_max"},
  };
  return t;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Functions the core defines: "ISOTRACE_HD [static] [inline] TYPE NAME(" on one line (or
// ISOTRACE_LIBM_FN, core_math.h's elementary functions), and those core_math.h stamps out with
// its ISOTRACE_CORE_FN1 and ISOTRACE_LIBM_FN1 macros (whose own bodies say "name(").
std::set<std::string> core_functions() {
  std::set<std::string> out;
  static const std::regex def(
      R"((?:ISOTRACE_HD|ISOTRACE_LIBM_FN) (?:static )?(?:inline )?(?:long long|[\w:<>&]+) (operator\S+?|\w+)\()");
  static const std::regex stamped(R"(\nISOTRACE_(?:CORE|LIBM)_FN1\((\w+),)");
  for (const auto& entry :
       std::filesystem::directory_iterator(glsl_test::source_root() / "common/march")) {
    if (entry.path().extension() != ".h") continue;
    const std::string text = read_file(entry.path());
    for (std::sregex_iterator it(text.begin(), text.end(), def), end; it != end; ++it)
      if ((*it)[1] != "name") out.insert((*it)[1]);
    for (std::sregex_iterator it(text.begin(), text.end(), stamped), end; it != end; ++it)
      out.insert((*it)[1]);
  }
  return out;
}

// Functions a template defines: "TYPE NAME(" at the start of a line.
std::set<std::string> template_functions(std::string_view text) {
  std::set<std::string> out;
  static const std::regex def(R"((?:^|\n)(\w+) (\w+)\()");
  const std::string s(text);
  for (std::sregex_iterator it(s.begin(), s.end(), def), end; it != end; ++it)
    if ((*it)[1] != "return") out.insert((*it)[2]);
  return out;
}

TEST(CoreTwins, EveryCoreFunctionHasItsGlslTwinAndEveryGlslFunctionIsATwin) {
  std::set<std::string> glsl;
  for (const EmbeddedText& t : codegen::all_templates())
    if (std::string_view(t.name).rfind("glsl/", 0) == 0)
      for (const std::string& f : template_functions(t.view())) glsl.insert(f);
  const std::set<std::string> core = core_functions();
  ASSERT_GE(core.size(), 30u) << "the core's functions were not found";
  for (const std::string& f : core)
    EXPECT_TRUE(twin_table().count(f))
        << "core function " << f << " has no GLSL twin in the table: write one, add it";
  std::set<std::string> twins = {"main"};  // the entry points
  for (const auto& [cpp, twin] : twin_table()) {
    EXPECT_TRUE(core.count(cpp)) << "the table names " << cpp << ", which the core no longer has";
    if (twin.rfind("builtin:", 0) == 0 || twin.rfind("none:", 0) == 0) continue;
    twins.insert(twin);
    EXPECT_TRUE(glsl.count(twin)) << "the GLSL twin " << twin << " of " << cpp << " is missing";
  }
  for (const std::string& f : glsl)
    EXPECT_TRUE(twins.count(f)) << "GLSL function " << f << " is no core function's twin";
}

TEST(CoreTwins, EveryMethodOfTheTablesHasItsRuleInTheCoreAndItsGlslTemplate) {
  const std::string tests = read_file(glsl_test::source_root() / "common/march/interval_tests.h");
  const std::string refiners = read_file(glsl_test::source_root() / "common/march/refiners.h");
  for (const std::string& name : interval_test_names()) {
    EXPECT_NE(tests.find("struct IntervalTestRule<IntervalTest::" + name + ">"), std::string::npos)
        << name;
    // A test at the fixed step takes test_begin, test_step and test_check from fixed_step.glsl;
    // one with steps of its own defines them. Its samples come from sample_f.glsl or
    // sample_f_dfdt.glsl, as it reads the slope or not.
    const std::set<std::string> f =
        template_functions(codegen::template_text("glsl/test_" + name + ".glsl"));
    const TestTraits traits = traits_of(*parse_interval_test(name));
    EXPECT_TRUE(f.count("test_fires")) << name;
    for (const char* march_fn : {"test_begin", "test_step", "test_check", "test_widen"})
      EXPECT_EQ(f.count(march_fn) == 1, !traits.fixed_step) << name << " " << march_fn;
    EXPECT_FALSE(f.count("sample_at")) << name << ": samples come from sample_f*.glsl";
  }
  for (const std::string& name : refiner_names()) {
    EXPECT_NE(refiners.find("struct RefinerRule<Refiner::" + name + ">"), std::string::npos)
        << name;
    EXPECT_TRUE(
        template_functions(codegen::template_text("glsl/refine_" + name + ".glsl")).count("refine"))
        << name;
  }
}

// On llvmpipe (the driver CI has), for every scene, interval test, refiner and policy: the
// twin as the driver compiles it agrees with the cpu path within the limits the poster scenes
// are held to, small frames allowing a pixel or two. Exact agreement is the host-compiled
// twin's to show (tests/codegen/glsl_twin_on_host_test.cpp): GLSL lets a driver round division
// and sqrt to 2.5 ulp, which moves grazing rays and Ridders' steps.
bool hits_nothing(const Frame& f) {
  for (size_t k = 0; k < f.pixel_count(); ++k)
    if (f.hit(k)) return false;
  return true;
}

// The (interval test, refiner) pairs the sweep runs on one scene at 64x36. The heavy scenes
// (test_support::is_heavy_scene) and a scene with secondary rays run their own test and refiner
// only. Secondary rays: with Mesa's shader cache cold, their programs under every method took
// the sweep from 12 s to 625 s on CI's kind of machine (the three scenes with mirrors and
// glass), and the twin compiled for the host holds them to every method, to the bit
// (tests/codegen/glsl_twin_on_host_test.cpp).
std::vector<std::pair<IntervalTest, Refiner>> twin_sweep_pairs(const Plan& compiled,
                                                               const std::filesystem::path& file) {
  std::vector<std::pair<IntervalTest, Refiner>> pairs;
  const bool heavy = test_support::is_heavy_scene(file);
  const bool own_methods_only = compiled.needs_secondary();
  for (const std::string& test_name : interval_test_names()) {
    const IntervalTest test = *parse_interval_test(test_name);
    if (!test_applies(test, compiled)) continue;  // refused
    for (const std::string& refine_name : refiner_names()) {
      const Refiner refine = *parse_refiner(refine_name);
      const bool own = test == compiled.march.test && refine == compiled.march.refine;
      if ((heavy || own_methods_only) && !own) continue;
      if (test_support::twinned_pair(test, refine)) pairs.emplace_back(test, refine);
    }
  }
  return pairs;
}

Plan twin_sweep_plan(const std::filesystem::path& file) {
  Scene scene = load_scene(file.string());
  scene.image = {64, 36};
  return make_plan(scene);
}

// The sweep as a whole stays a sweep: a change that quietly emptied it (a method table, the
// twinned pairs, the scene list) fails here, without a GL context.
TEST(CoreTwins, TheLlvmpipeSweepCoversEverySceneAndAtLeastEightyMethodPairs) {
  std::size_t pairs = 0;
  for (const auto& file : glsl_test::scene_files()) {
    const std::size_t n = twin_sweep_pairs(twin_sweep_plan(file), file).size();
    EXPECT_GE(n, 1u) << file;
    pairs += n;
  }
  EXPECT_GE(pairs * 2, 80u);  // both specialisation policies
}

// One test per scene, so that CTest spreads the sweep over the cores (the whole sweep, in one
// process, was the suite's longest test by minutes).
class TwinOnLlvmpipe : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(TwinOnLlvmpipe, TheTwinAgreesWithTheCoreUnderEveryMethodAndPolicy) {
  const std::filesystem::path& file = GetParam();
  struct Run {
    codegen::Specialization policy;
    std::unique_ptr<GlslPath> path;
  };
  std::vector<Run> runs;
  try {
    for (codegen::Specialization s :
         {codegen::Specialization::runtime, codegen::Specialization::constants})
      runs.push_back({s, std::make_unique<GlslPath>(GlslPathOptions{
                             glsl::Variant::compute, gl::Backend::egl, false, 8, {}, s})});
  } catch (const Error& e) {
    GTEST_SKIP() << "no GL 4.5 context through EGL here: " << e.message();
  }
  glsl_test::Limits limits = glsl_test::llvmpipe_limits();
  limits.hit_mismatch_share = 1e-3;  // 2 of 2304 pixels
  limits.evaluations_rel = 0.05;     // grazing rays (hard/grazing-sphere) amplify an ulp

  Scene scene = load_scene(file.string());
  scene.image = {64, 36};
  int compared = 0;
  for (const auto& [test, refine] : twin_sweep_pairs(make_plan(scene), file)) {
    scene.march.test = test;
    scene.march.refine = refine;
    const Plan plan = make_plan(scene);
    const Frame cpu = glsl_test::cpu_frame(plan);
    if (hits_nothing(cpu)) continue;  // a hard case that hides at this size: nothing to compare
    for (const Run& run : runs) {
      glsl_test::Limits these = limits;
      // The far objects (far-object at 1e4, far-object-1e6) need no exception: in their
      // own frames (docs/design.md "Local frames") their arithmetic is the torus's at the
      // origin, under either policy (seen: PSNR over 130 dB, evaluations 0.2 % apart). In
      // the scene's frame they needed PSNR 30 dB and 15 % here.
      // The Roman surface's double lines, where grad f vanishes: a test that never misses
      // accepts tangent roots on them (search_leaf), and the normal there is the rounding's.
      // Since the march starts at the ray's entry (docs/design.md "Local frames") one of
      // its 308 pixels is such a root, the same t on both, shaded from another normal
      // (seen: PSNR 53 dB, RGB max 0.12, the hit masks and evaluations equal).
      if (file.stem() == "roman" && traits_of(test).never_misses) these.psnr_db = 45.0;
      // Grazing rays (hard/grazing-sphere) with Ridders' method, whose quotients llvmpipe
      // divides as a * (1 / b): an ulp there costs or saves an iteration near the double
      // root; since the march starts at the entry and refines in two stages, up to 11 % of
      // evaluations apart (seen: taylor + ridders 11.2 %), every root and depth the same.
      if (file.stem() == "grazing-sphere") these.evaluations_rel = 0.13;
      // Ridders' method in two stages (the validity check's bracket at w0 / 256, then the
      // tolerance): each stage ends on a width test that an ulp of llvmpipe's a * (1 / b)
      // moves by one iteration, two evaluations (seen: sphere-implicit 7.9 %, 10.9 % with
      // amp under `constants`, grazing-mirror 9.4 %, grazing-sphere 11.2 %; hits, depth and
      // colour equal, and the host-compiled twin spends the core's evaluations on every
      // pixel).
      if (refine == Refiner::ridders) these.evaluations_rel = std::max(these.evaluations_rel, 0.12);
      // The degenerate gradients under `constants`: hard/flat-gradient's triple root, where
      // grad f vanishes on the surface itself (|grad f| about 1e-9 at a hit, 0 where |p|^2 - 1
      // rounds to 0), and hard/tangent-contact's double root. The folded arithmetic rounds
      // that gradient otherwise, so the normal and the shading of a few pixels follow the
      // rounding (seen: PSNR 36.1 and 60.3 dB; hit
      // masks, evaluations and depth equal, max |dZ| 1.9e-6).
      if ((file.stem() == "flat-gradient" || file.stem() == "tangent-contact") &&
          run.policy == codegen::Specialization::constants)
        these.psnr_db = std::min(these.psnr_db, 30.0);
      // The tiny object (a sphere of radius 0.002 three units away, through a 0.2 degree
      // lens) under `constants`: the same folding moves its silhouette rays by an ulp of
      // t, and the interval test, which hits every one of its 180 pixels (taylor: 52),
      // shades a few of those grazing hits with another normal (seen: PSNR 35 dB, the hit
      // masks equal, max |dZ| 2e-6).
      if (file.stem() == "tiny-object" && run.policy == codegen::Specialization::constants)
        these.psnr_db = 30.0;
      // Ripples of sin(60 x) sin(60 z) under `constants`: llvmpipe folds the known bounds
      // into the sines and the splits of the never-missing tests end a few ulps apart
      // (seen: PSNR 58 dB, max |dZ| 6e-5, the hit masks equal).
      if (file.stem() == "steep-ripples" && run.policy == codegen::Specialization::constants)
        these.psnr_db = 50.0;
      // illinois divides for every chord, and GLSL lets the driver round a division to
      // 2.5 ulp: its closing probes and its stall test then fire on other steps (seen:
      // evaluations up to 7.3 % apart on high-frequency, rounded-cube-shadows and
      // root-cluster, depth and hits as close as the other refiners'; on steep-ripples the
      // estimates' shift within the tolerance shades a few normals otherwise: PSNR 87 dB).
      if (refine == Refiner::illinois) {
        these.evaluations_rel = std::max(these.evaluations_rel, 0.1);
        these.psnr_db = std::min(these.psnr_db, 80.0);
      }
      // Grazing rays under amp, whose step reads f: since the validity check refines every
      // bracket to w0 / 256, an ulp that moves a step moves more evaluations (seen: 7.8 %).
      if (file.stem() == "grazing-sphere" && test == IntervalTest::amp)
        these.evaluations_rel = 0.14;  // with ridders: 12.4 %
      // The far object under `constants` with newton: the folded arithmetic near t = 1e4
      // moves newton's slope-driven steps (seen: 11.9 % apart, the hit masks equal).
      if (file.stem() == "far-object" && refine == Refiner::newton &&
          run.policy == codegen::Specialization::constants)
        these.evaluations_rel = 0.15;
      // hard/cancellation: the expanded polynomial is known only to its rounding noise near
      // its roots, and each compiler's rounding meets other noise crossings (seen in the
      // fragment and compute shaders alike: median |dZ| 2.8e-5, evaluations 13 % apart).
      // hard/root-cluster: the product of eight small factors, rounded otherwise by a
      // driver, moves a few leaves' verdicts (seen: median |dZ| 6e-6, 2 invalid counts).
      if (file.stem() == "cancellation") {
        these.median_dz = 1e-4;
        these.evaluations_rel = 0.2;
        these.psnr_db = std::min(these.psnr_db, 60.0);
      }
      if (file.stem() == "root-cluster") {
        these.median_dz = 2e-5;
        these.invalid_mismatch_share = 1e-3;
        these.psnr_db = std::min(these.psnr_db, 60.0);
      }
      glsl_test::expect_agreement(cpu, run.path->render(plan, {}).frame,
                                  file.filename().string() + " " + std::string(name_of(test)) +
                                      " + " + std::string(name_of(refine)) + " (" +
                                      std::string(codegen::name_of(run.policy)) + ")",
                                  these);
      ++compared;
    }
  }
  if (compared == 0) GTEST_SKIP() << file << " hits nothing at 64x36 under any method";
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, TwinOnLlvmpipe,
    ::testing::ValuesIn(test_support::sanitizer_sample(glsl_test::scene_files())),
    [](const ::testing::TestParamInfo<std::filesystem::path>& info) {
      return test_support::scene_param_name(info.param);
    });

}  // namespace
}  // namespace isotrace
