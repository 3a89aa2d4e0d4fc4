// Secondary rays and supersampling in the marching core (common/march/secondary.h,
// supersample.h), on the cpu path: the sample pattern is the one documented, the centre ray is
// primary_ray's to the bit, a pixel with neither samples nor bounces is render_pixel's result to
// the bit, the colour of every pixel of the example scenes is finite and within the range of
// the local shading, and the grazing-reflection hard case keeps its reflected rays off the
// mirror they leave.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "common/cpu/cpu_path.h"
#include "common/cpu/expr_surfaces.h"
#include "common/device_scene.h"
#include "common/march/supersample.h"
#include "march_support.h"

namespace isotrace {
namespace {

Scene scene_at(const std::string& relative, int width, int height) {
  Scene scene = load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/" + relative);
  scene.image.width = width;
  scene.image.height = height;
  return scene;
}

Frame cpu_frame(const Plan& plan) {
  CpuRenderOptions options;
  return CpuPath(options).render(plan, {}).frame;
}

TEST(SamplePattern, EveryRowAndColumnOfTheSubGridHoldsOneSampleAndTwoByTwoIsTheRotatedGrid) {
  for (int n = 1; n <= core::kMaxSamplesPerSide; ++n) {
    std::set<int> columns, rows;
    for (int s = 0; s < n * n; ++s) {
      // The pattern's x and y in units of 1 / (2 n^2): odd integers, exactly.
      const int a = s / n, b = s % n;
      columns.insert(a * n + b);
      rows.insert((n - 1 - b) * n + a);
    }
    EXPECT_EQ(columns.size(), size_t(n * n)) << n;
    EXPECT_EQ(rows.size(), size_t(n * n)) << n;
  }
  // n = 2: offsets from the centre (-3/8, +1/8), (-1/8, -3/8), (1/8, 3/8), (3/8, -1/8) in x
  // right and y down, read back from the rays of a camera whose pixel is the unit square.
  core::CameraData<double> cam{{0, 0, 0}, {0, 0, -1}, {1, 0, 0}, {0, 1, 0}, 0.5};
  const double expected[4][2] = {
      {-0.375, 0.125}, {-0.125, -0.375}, {0.125, 0.375}, {0.375, -0.125}};
  for (int s = 0; s < 4; ++s) {
    const core::Ray<double> ray = core::sample_ray(cam, 1, 1, 0, 0, s, 2);
    // Pixel (0, 0) of a 1x1 image with tan(fov/2) = 0.5 spans [-0.5, 0.5] in both directions.
    const double x = ray.dir.x / -ray.dir.z, y = -ray.dir.y / -ray.dir.z;
    EXPECT_NEAR(x, expected[s][0], 1e-12) << s;
    EXPECT_NEAR(y, expected[s][1], 1e-12) << s;
  }
}

TEST(SamplePattern, TheMiddleSampleOfAnOddGridIsThePrimaryRayToTheBit) {
  const Plan plan = make_plan(test::poster_scene("torus", 37, 23));
  const core::SceneData<float> sc = make_scene_data<float>(plan);
  for (int n : {1, 3, 5, 7})
    for (int j = 0; j < sc.height; j += 5)
      for (int i = 0; i < sc.width; i += 3) {
        const core::Ray<float> a = core::primary_ray(sc.camera, sc.width, sc.height, i, j);
        const core::Ray<float> b =
            core::sample_ray(sc.camera, sc.width, sc.height, i, j, n * n / 2, n);
        EXPECT_TRUE(a.dir.x == b.dir.x && a.dir.y == b.dir.y && a.dir.z == b.dir.z)
            << n << " " << i << " " << j;
      }
}

// A plan through the extra rays' entry point with one sample and no bounce computes what
// render_pixel computes: the same colour, root and evaluations on every pixel.
TEST(ExtraRays, OneSampleAndNoBounceIsRenderPixelToTheBit) {
  const Plan plan = make_plan(test::poster_scene("blobby", 64, 36));
  const core::SceneData<float> sc = make_scene_data<float>(plan);
  core::ExtraRaysData<float> xr = make_extra_rays_data<float>(plan);
  ASSERT_EQ(xr.samples_per_side, 1);
  ASSERT_EQ(xr.max_bounces, 0);
  const ExprSurfaces<float> s(plan);
  size_t differ = 0;
  for (int j = 0; j < sc.height; ++j)
    for (int i = 0; i < sc.width; ++i) {
      const auto a = core::render_pixel<IntervalTest::taylor, Refiner::ridders>(sc, s, i, j);
      const auto b =
          core::render_pixel_rays<IntervalTest::taylor, Refiner::ridders>(sc, xr, s, i, j);
      differ +=
          !(a.rgba[0] == b.rgba[0] && a.rgba[1] == b.rgba[1] && a.rgba[2] == b.rgba[2] &&
            a.t == b.t && a.evals == b.evals && a.invalid == b.invalid && a.splits == b.splits);
    }
  EXPECT_EQ(differ, 0u);
}

// Supersampling changes the colour only: depth, normal and invalid roots stay the centre's,
// for even n (the centre traced once more) and odd n (the middle sample), and the evaluations
// grow with the samples.
TEST(ExtraRays, SamplesKeepTheCentresDepthAndNormalAndAddUpTheEvaluations) {
  Scene scene = scene_at("scenes/examples/mirror-torus.toml", 80, 45);
  scene.image.samples = 1;
  const Frame one = cpu_frame(make_plan(scene));
  for (int samples : {4, 9}) {
    scene.image.samples = samples;
    const Frame many = cpu_frame(make_plan(scene));
    size_t depth_differ = 0, normal_differ = 0, colour_differ = 0;
    double evals_one = 0, evals_many = 0;
    for (size_t k = 0; k < one.pixel_count(); ++k) {
      depth_differ += !(one.z[k] == many.z[k] || (std::isinf(one.z[k]) && std::isinf(many.z[k])));
      normal_differ +=
          !(one.nx[k] == many.nx[k] && one.ny[k] == many.ny[k] && one.nz[k] == many.nz[k]);
      colour_differ += one.rgba[4 * k] != many.rgba[4 * k];
      evals_one += one.steps[k];
      evals_many += many.steps[k];
    }
    std::printf(
        "mirror-torus 80x45, %d samples: colour differs on %zu of %zu pixels, "
        "evaluations %.0f against %.0f with one\n",
        samples, colour_differ, one.pixel_count(), evals_many, evals_one);
    EXPECT_EQ(depth_differ, 0u) << samples;
    EXPECT_EQ(normal_differ, 0u) << samples;
    EXPECT_GT(colour_differ, one.pixel_count() / 10) << samples << ": the edges are smoothed";
    EXPECT_GT(evals_many, 0.8 * samples * evals_one) << samples;
    EXPECT_LT(evals_many, 1.2 * (samples + 1) * evals_one) << samples;
  }
}

// The weights at a hit sum to at most 1, so a pixel's colour lies within what local shading
// and the background can give: each channel finite, >= 0, and at most the brightest a lit
// surface can be (ambient + every light's diffuse and specular at full strength).
TEST(ExtraRays, ColourIsFiniteAndWithinTheRangeOfLocalShadingOnTheExampleScenes) {
  for (const char* file : {"scenes/examples/mirror-torus.toml", "scenes/examples/glass-blobby.toml",
                           "scenes/hard/grazing-mirror.toml"}) {
    const Plan plan = make_plan(scene_at(file, 96, 54));
    ASSERT_TRUE(plan.needs_secondary()) << file;
    double bound = 0;
    for (const PlannedSurface& s : plan.surfaces) {
      const Material& m = s.surface.material;
      const double colour = std::max({m.color[0], m.color[1], m.color[2]});
      double lit = plan.shading.ambient * colour;
      for (const Light& l : plan.lights)
        lit += std::max({l.color[0], l.color[1], l.color[2]}) * (m.diffuse * colour + m.specular);
      bound = std::max(bound, lit);
    }
    for (double b : plan.shading.background) bound = std::max(bound, b);
    const Frame f = cpu_frame(plan);
    size_t bad = 0;
    float brightest = 0;
    for (size_t k = 0; k < f.pixel_count(); ++k)
      for (int c = 0; c < 3; ++c) {
        const float v = f.rgba[4 * k + c];
        bad += !(std::isfinite(v) && v >= 0.0f && v <= float(bound) * 1.0001f);
        brightest = std::max(brightest, v);
      }
    std::printf("%s: brightest channel %.4f, bound %.4f\n", file, brightest, bound);
    EXPECT_EQ(bad, 0u) << file;
    EXPECT_GT(brightest, 0.2f) << file << " renders dark";
  }
}

TEST(ExtraRays, SchlickGivesF0HeadOnAndOneAtGrazing) {
  EXPECT_NEAR(core::schlick(1.0, 1.5), 0.04, 1e-15);
  EXPECT_NEAR(core::schlick(0.0, 1.5), 1.0, 1e-15);
  EXPECT_NEAR(core::schlick(0.5, 1.0), 0.0 + 1.0 * std::pow(0.5, 5), 1e-15);
}

// The grazing mirror against its closed-form twin: the same scene with the sphere solved
// exactly. With the scene's bias the two agree; with a bias far below the hit's error the
// reflected rays of the marched sphere find it again where they start, and the pictures part.
struct MirrorDiff {
  size_t hits = 0, colour_apart = 0;
};

MirrorDiff grazing_mirror_against_closed_form(double bias) {
  Scene marched = scene_at("scenes/hard/grazing-mirror.toml", 160, 90);
  marched.shading.secondary_bias = bias;
  Scene closed = marched;
  closed.surfaces[0].kind = Surface::Kind::sphere;
  closed.surfaces[0].center = {0, 0, 0};
  closed.surfaces[0].radius = 1.0;
  const Frame a = cpu_frame(make_plan(marched)), b = cpu_frame(make_plan(closed));
  MirrorDiff d;
  for (size_t k = 0; k < a.pixel_count(); ++k) {
    if (!(a.hit(k) && b.hit(k) && a.z[k] < 6.0f)) continue;  // the mirror, not the walls
    ++d.hits;
    double apart = 0;
    for (int c = 0; c < 3; ++c)
      apart = std::max(apart, double(std::abs(a.rgba[4 * k + c] - b.rgba[4 * k + c])));
    d.colour_apart += apart > 0.05;
  }
  return d;
}

TEST(GrazingMirror, ReflectedRaysLeaveTheMarchedMirrorAsTheyLeaveTheClosedFormOne) {
  const MirrorDiff ok = grazing_mirror_against_closed_form(1e-3);
  const MirrorDiff acne = grazing_mirror_against_closed_form(1e-9);
  std::printf(
      "grazing-mirror 160x90: %zu mirror pixels; colour apart (> 0.05) from the closed "
      "form on %zu with bias 1e-3, on %zu with bias 1e-9\n",
      ok.hits, ok.colour_apart, acne.colour_apart);
  ASSERT_GT(ok.hits, 2000u);
  EXPECT_LE(ok.colour_apart, ok.hits / 200);
  EXPECT_GT(acne.colour_apart, 20 * std::max<size_t>(ok.colour_apart, 1))
      << "the hard case no longer separates a good bias from a bad one";
}

TEST(GrazingMirror, SecondaryRaysAreCountedInTheEvaluations) {
  Scene scene = scene_at("scenes/hard/grazing-mirror.toml", 96, 54);
  const Frame mirror = cpu_frame(make_plan(scene));
  scene.surfaces[0].material.reflect = 0.0;
  const Frame matte = cpu_frame(make_plan(scene));
  double with = 0, without = 0;
  for (size_t k = 0; k < mirror.pixel_count(); ++k) {
    with += mirror.steps[k];
    without += matte.steps[k];
  }
  std::printf("grazing-mirror 96x54: %.0f evaluations with the mirror, %.0f without\n", with,
              without);
  EXPECT_GT(with, without);
}

}  // namespace
}  // namespace isotrace
