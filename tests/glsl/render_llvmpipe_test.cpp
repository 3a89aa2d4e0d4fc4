// Both GLSL variants on a CPU (Mesa's llvmpipe through EGL's device platform, and once through
// OSMesa) against the cpu path: the poster scenes at 320x180 agree within the agreement limits
// (glsl_agreement.h), the frames are timed, a parameter moves the surface with no recompilation,
// and the validity check marks the same invalid roots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "common/march/method_names.h"
#include "glsl_agreement.h"
#include "glsl_test_support.h"
#include "shader_path/glsl_path.h"

namespace isotrace {
namespace {

using glsl::Variant;

const Frame& cpu_poster_frame(const std::string& scene) {
  static std::map<std::string, Frame> frames;
  auto found = frames.find(scene);
  if (found == frames.end()) {
    const Plan plan = glsl_test::plan_of("scenes/poster/" + scene + ".toml", 320, 180);
    found = frames.emplace(scene, glsl_test::cpu_frame(plan)).first;
  }
  return found->second;
}

// One path (one context, one program cache) per variant and back end for the whole binary,
// released when the tests end rather than by static destruction at exit, so that every GL
// context is gone before the drivers unload.
std::map<std::pair<Variant, gl::Backend>, std::unique_ptr<GlslPath>>& shared_paths() {
  static std::map<std::pair<Variant, gl::Backend>, std::unique_ptr<GlslPath>> paths;
  return paths;
}

class ReleaseSharedPaths : public ::testing::Environment {
 public:
  void TearDown() override { shared_paths().clear(); }
};
[[maybe_unused]] ::testing::Environment* const kReleaseSharedPaths =
    ::testing::AddGlobalTestEnvironment(new ReleaseSharedPaths);

GlslPath& path_for(Variant variant, gl::Backend backend) {
  auto& p = shared_paths()[{variant, backend}];
  if (!p) p = std::make_unique<GlslPath>(GlslPathOptions{variant, backend, false, 8});
  return *p;
}

struct Case {
  std::string scene;
  Variant variant;
};
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scene << " " << glsl::name_of(c.variant);
}

class GlslOnLlvmpipe : public ::testing::TestWithParam<Case> {};

TEST_P(GlslOnLlvmpipe, AgreesWithTheCpuPathAt320x180) {
  const Plan plan = glsl_test::plan_of("scenes/poster/" + GetParam().scene + ".toml", 320, 180);
  GlslPath& path = path_for(GetParam().variant, gl::Backend::egl);
  const RenderResult r = path.render(plan, {});
  glsl_test::expect_agreement(cpu_poster_frame(GetParam().scene), r.frame,
                              path.name() + " (" + path.context().backend() + ", " + path.device() +
                                  ") vs cpu, " + GetParam().scene,
                              glsl_test::llvmpipe_limits());
  EXPECT_EQ(r.frame.metadata.at("path"), path.name());
}

INSTANTIATE_TEST_SUITE_P(
    PosterScenes, GlslOnLlvmpipe,
    ::testing::Values(Case{"three-spheres", Variant::fragment}, Case{"torus", Variant::fragment},
                      Case{"blobby", Variant::fragment}, Case{"three-spheres", Variant::compute},
                      Case{"torus", Variant::compute}, Case{"blobby", Variant::compute}),
    [](const auto& info) {
      std::string name = info.param.scene + "_" + std::string(glsl::name_of(info.param.variant));
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

// The strongest check that the templates mirror march_core.h: on llvmpipe the shader's float
// arithmetic is the host's, so the same algorithm spends the same evaluations on every pixel.
// The torus (polynomial: no transcendental whose approximation differs) matches exactly (seen:
// 0 of 57600 pixels differ, max |dZ| 0, with either refiner); the blobby's sin/cos are
// llvmpipe's own approximations, which moves a few rays onto other branches (seen: 39 pixels
// differ with bisection, 1293 with Ridders, whose steps amplify an ulp). A change to the core
// that the templates do not follow shows here first.
TEST(GlslMirrorsTheCore, SpendsTheCpuPathsEvaluationsPixelForPixel) {
  struct Run {
    const char* scene;
    Refiner refine;
    double steps_mismatch_share;
  };
  for (const Run& run :
       {Run{"torus", Refiner::ridders, 1e-3}, Run{"torus", Refiner::bisection, 1e-3},
        Run{"blobby", Refiner::bisection, 5e-3}}) {
    Scene s = load_scene(
        (glsl_test::source_root() / "scenes/poster" / (std::string(run.scene) + ".toml")).string());
    s.image = {320, 180};
    s.march.refine = run.refine;
    const Plan plan = make_plan(s);
    const Frame cpu = glsl_test::cpu_frame(plan);
    glsl_test::Limits limits = glsl_test::llvmpipe_limits();
    limits.steps_mismatch_share = run.steps_mismatch_share;
    for (Variant variant : {Variant::fragment, Variant::compute}) {
      const Frame gl = path_for(variant, gl::Backend::egl).render(plan, {}).frame;
      glsl_test::expect_agreement(cpu, gl,
                                  std::string(glsl::name_of(variant)) + " vs cpu, " + run.scene +
                                      " with " + std::string(name_of(run.refine)),
                                  limits);
    }
  }
}

// Beyond the poster: shadow rays (spliced in only for scenes that ask), box bounds, planes.
TEST(GlslOnLlvmpipe, EverySceneUnderScenesAgreesWithTheCpuPathAtThumbnailSize) {
  int rendered = 0;
  for (const auto& file : test_support::sanitizer_sample(glsl_test::scene_files())) {
    Scene s = load_scene(file.string());
    s.image = {128, 72};
    const Plan plan = make_plan(s);
    const Frame cpu = glsl_test::cpu_frame(plan);
    // hard/tangent-contact has no sign change, so its own test (taylor) hits nothing: nothing
    // to compare (tests/glsl/twin_test.cpp compares it under the tests that find it).
    if (std::none_of(cpu.z.begin(), cpu.z.end(), [](float z) { return std::isfinite(z); }))
      continue;
    for (Variant variant : {Variant::fragment, Variant::compute}) {
      const Frame gl = path_for(variant, gl::Backend::egl).render(plan, {}).frame;
      glsl_test::Limits limits = glsl_test::llvmpipe_limits();
      limits.hit_mismatch_share = 1e-3;  // small frames: one pixel is 0.01 %
      // Grazing rays (hard/grazing-sphere) amplify an ulp of llvmpipe's division and square
      // root into another split or refinement: 2.3 % apart there when the march started from
      // the eye, 6.1 % since it starts from the ray's entry into the bounds (docs/design.md
      // "Local frames"); every other scene stays under 1 %. The host-compiled twin
      // (tests/codegen/glsl_twin_on_host_test.cpp) still demands equal counts on every pixel.
      limits.evaluations_rel = 0.07;
      // hard/cancellation: float knows its expanded sum only to its rounding noise near the
      // roots, so each compiler's rounding finds other noise crossings there (seen on llvmpipe:
      // median |dZ| 2.8e-5, evaluations 13 % apart, the hit masks equal). hard/root-cluster's
      // fragment shader rounds the eight-factor product otherwise too (seen: median |dZ|
      // 6e-6, 2 of 9216 invalid counts apart; the compute shader agrees to the bit).
      if (file.stem() == "cancellation") {
        limits.median_dz = 1e-4;
        limits.evaluations_rel = 0.2;
      }
      if (file.stem() == "root-cluster") {
        limits.median_dz = 2e-5;
        limits.invalid_mismatch_share = 1e-3;
      }
      // With the two-stage refinement and the rest-of-step search on top of the entry ray,
      // the grazing sphere's chords differ more in their splits and refinements on
      // llvmpipe (seen at 96x48: grazing-sphere 11.2 %, grazing-mirror, which holds the same
      // sphere, 9.4 %, on 3127 pixels; hit masks equal, median |dZ| 0, PSNR over 144 dB), and
      // one thin-sheet pixel counts an invalid root the cpu path does not (max |dZ| 0.037 on
      // its edge). The host-compiled twin still agrees to the bit on all three.
      if (file.stem() == "grazing-sphere" || file.stem() == "grazing-mirror")
        limits.evaluations_rel = 0.13;
      if (file.stem() == "thin-sheet") limits.invalid_mismatch_share = 2e-3;
      glsl_test::expect_agreement(cpu, gl,
                                  std::string(glsl::name_of(variant)) + " vs cpu, " +
                                      file.filename().string() +
                                      (plan.needs_shadows() ? " (shadows)" : ""),
                                  limits);
      ++rendered;
    }
  }
  EXPECT_GE(rendered, test_support::kSanitizedBuild ? 3 : 8);  // a sample there
}

TEST(GlslComputeGroups, AnyWorkGroupShapeCoversTheImageAndAgreesWithTheCpuPath) {
  // 320 is no multiple of 7, 180 none of 64: the grid must still cover every pixel (a fresh
  // path's targets start black, so a missed pixel shows as neither surface nor background).
  const Plan plan = glsl_test::plan_of("scenes/poster/blobby.toml", 320, 180);
  for (glsl::ComputeGroup group : {glsl::ComputeGroup{7, 3}, {32, 4}, {1, 64}}) {
    GlslPathOptions options{Variant::compute, gl::Backend::egl, false, 8};
    options.group = group;
    GlslPath path(options);
    const RenderResult r = path.render(plan, {});
    const std::string shape = std::to_string(group.x) + "x" + std::to_string(group.y);
    EXPECT_EQ(r.frame.metadata.at("gl.work_group"), shape);
    glsl_test::expect_agreement(cpu_poster_frame("blobby"), r.frame,
                                "glsl-compute " + shape + " vs cpu, blobby",
                                glsl_test::llvmpipe_limits());
  }
}

TEST(GlslOnOsmesa, BothVariantsRenderTheTorusAsTheCpuPathDoes) {
  const Plan plan = glsl_test::plan_of("scenes/poster/torus.toml", 320, 180);
  for (Variant variant : {Variant::fragment, Variant::compute}) {
    GlslPath& path = path_for(variant, gl::Backend::osmesa);
    EXPECT_EQ(path.context().backend(), "osmesa");
    const RenderResult r = path.render(plan, {});
    glsl_test::expect_agreement(cpu_poster_frame("torus"), r.frame,
                                path.name() + " (osmesa) vs cpu, torus",
                                glsl_test::llvmpipe_limits());
  }
}

TEST(GlslTiming, EveryMeasuredFrameHasAGpuTimeAndAWallTimeWarmUpDropped) {
  const Plan plan = glsl_test::plan_of("scenes/poster/three-spheres.toml", 160, 90);
  for (Variant variant : {Variant::fragment, Variant::compute}) {
    GlslPathOptions options;
    options.variant = variant;
    options.backend = gl::Backend::egl;
    options.timer_depth = 3;  // fewer slots than frames: the ring must wrap round
    GlslPath path(options);
    const RenderResult r = path.render(plan, RenderRequest{2, 7});
    ASSERT_EQ(r.times.gpu_ms.size(), 7u);
    ASSERT_EQ(r.times.wall_ms.size(), 7u);
    for (size_t i = 0; i < 7; ++i) {
      EXPECT_GT(r.times.gpu_ms[i], 0.0) << i;
      EXPECT_LT(r.times.gpu_ms[i], 10000.0) << i;
      EXPECT_GT(r.times.wall_ms[i], 0.0) << i;
    }
  }
}

TEST(GlslParams, MovingAParameterMovesTheSurfaceWithoutRecompiling) {
  Plan plan = glsl_test::plan_of("scenes/poster/torus.toml", 96, 54);
  GlslPathOptions options;
  options.variant = Variant::compute;
  options.backend = gl::Backend::egl;
  GlslPath path(options);
  const Frame thick = path.render(plan, {}).frame;
  ASSERT_EQ(plan.params[1].name, "r");
  plan.params[1].value = 0.2;  // a thinner tube
  const Frame thin = path.render(plan, {}).frame;
  EXPECT_EQ(path.programs_built(), 1);
  size_t hits_thick = 0, hits_thin = 0;
  for (size_t k = 0; k < thick.pixel_count(); ++k) {
    hits_thick += thick.hit(k);
    hits_thin += thin.hit(k);
  }
  EXPECT_LT(double(hits_thin), 0.75 * double(hits_thick));
  glsl_test::expect_agreement(glsl_test::cpu_frame(plan), thin, "glsl-compute vs cpu, r = 0.2",
                              glsl_test::llvmpipe_limits());
}

TEST(GlslValidity, InvalidRootsOfAJumpAreFlaggedAndHighlightedAsOnTheCpuPath) {
  // floor(x) - 0.5 changes sign only at jumps: every root is invalid, none is shaded.
  Scene scene = scene_from_expression("floor(x) - 0.5", 2.0);
  scene.image = {96, 54};
  const Plan plan = make_plan(scene);
  CpuRenderOptions cpu_options;
  cpu_options.highlight_invalid = true;
  const Frame cpu = CpuPath(cpu_options).render(plan, {}).frame;
  for (Variant variant : {Variant::fragment, Variant::compute}) {
    GlslPathOptions options;
    options.variant = variant;
    options.backend = gl::Backend::egl;
    options.highlight_invalid = true;
    const Frame gl = GlslPath(options).render(plan, {}).frame;
    size_t flagged_cpu = 0, flagged_gl = 0, magenta_gl = 0, shaded_gl = 0, differ = 0;
    for (size_t k = 0; k < gl.pixel_count(); ++k) {
      flagged_cpu += cpu.invalid[k] > 0;
      flagged_gl += gl.invalid[k] > 0;
      shaded_gl += gl.hit(k);
      magenta_gl +=
          gl.rgba[4 * k] == 1.0f && gl.rgba[4 * k + 1] == 0.0f && gl.rgba[4 * k + 2] == 1.0f;
      differ += (cpu.invalid[k] > 0) != (gl.invalid[k] > 0);
    }
    EXPECT_GT(flagged_cpu, gl.pixel_count() / 20);
    EXPECT_EQ(shaded_gl, 0u) << "an invalid root was shaded as surface";
    EXPECT_LE(double(differ), 1e-3 * double(gl.pixel_count()));
    EXPECT_EQ(magenta_gl, flagged_gl);
  }
}

TEST(GlslValidity, PolesOfTanAreFlaggedAndItsRealRootsHitAsOnTheCpuPath) {
  // tan(x) - 2 has a root at atan 2 + k pi and a pole (a sign change with no root) at
  // pi/2 + k pi: the validity check must refuse the poles and keep the roots, in GLSL too.
  Scene scene = scene_from_expression("tan(x) - 2", 4.0);
  scene.image = {96, 54};
  const Plan plan = make_plan(scene);
  const Frame cpu = glsl_test::cpu_frame(plan);
  size_t flagged = 0;
  for (size_t k = 0; k < cpu.pixel_count(); ++k) flagged += cpu.invalid[k] > 0;
  EXPECT_GT(flagged, cpu.pixel_count() / 20) << "the scene should show poles";
  for (Variant variant : {Variant::fragment, Variant::compute}) {
    GlslPathOptions options;
    options.variant = variant;
    options.backend = gl::Backend::egl;
    const Frame gl = GlslPath(options).render(plan, {}).frame;
    glsl_test::expect_agreement(cpu, gl,
                                std::string(glsl::name_of(variant)) + " vs cpu, tan(x) - 2",
                                glsl_test::llvmpipe_limits());
  }
}

TEST(GlslAvailability, EglAndOsmesaBothOfferGl45CoreHere) {
  for (gl::Backend backend : {gl::Backend::egl, gl::Backend::osmesa}) {
    const auto why = glsl_unavailable_reason(backend);
    EXPECT_FALSE(why.has_value()) << gl::name_of(backend) << ": " << why.value_or("");
  }
}

// --device on a machine whose only EGL device is Mesa's: device 0 is that one, and a device
// that does not exist is refused by number, with the count, rather than replaced by OSMesa.
TEST(GlslDevice, DeviceZeroIsMesasAndAMissingDeviceIsRefusedByNumber) {
  EXPECT_FALSE(glsl_unavailable_reason(gl::Backend::automatic, 0).has_value());
  const auto why = glsl_unavailable_reason(gl::Backend::automatic, 7);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("no EGL device 7 (there are "), std::string::npos) << *why;
  EXPECT_EQ(why->find("osmesa"), std::string::npos) << "OSMesa is no stand-in for a GPU: " << *why;
}

}  // namespace
}  // namespace isotrace
