// The reference over whole scenes: nearest root over surfaces, the uncertain-before-root rule,
// the probe, the Path, and the poster scenes.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/plan.h"
#include "common/reference/reference_path.h"
#include "common/scene/scene_loader.h"

namespace isotrace {
namespace {

Plan plan_of(const std::string& surfaces, int w = 33, int h = 33) {
  const std::string text =
      "[camera]\neye = [0.0, 0.0, 5.0]\ntarget = [0.0, 0.0, 0.0]\n"
      "fov_y = 30.0\n[image]\nwidth = " +
      std::to_string(w) + "\nheight = " + std::to_string(h) + "\n" + surfaces;
  return make_plan(parse_scene(text, "test.toml"));
}

const char* kImplicitSphere =
    "[[surface]]\nf = \"x^2 + y^2 + z^2 - 1\"\nbounds = { center = [0.0, 0.0, 0.0], radius = 1.5 "
    "}\n";

TEST(ReferenceTracer, CentrePixelOfAnImplicitSphereIsAtDistanceFour) {
  const Plan plan = plan_of(kImplicitSphere);
  reference::ReferenceTracer tracer(plan);
  const RayRoot r = tracer.trace_pixel(16, 16);  // the centre ray is the z axis
  ASSERT_EQ(r.status, RootStatus::root);
  EXPECT_NEAR(r.t, 4.0, 1e-9);
  EXPECT_NEAR(r.normal[2], 1.0, 1e-9);
  EXPECT_EQ(r.surface, 0);
  EXPECT_GT(r.evaluations, 0u);
  // The corner ray misses the ball of radius 1 (the view is +-1.34 wide at the centre).
  EXPECT_EQ(tracer.trace_pixel(0, 0).status, RootStatus::none);
}

TEST(ReferenceTracer, AnalyticSphereInFrontIsTheFirstRoot) {
  const Plan plan = plan_of(std::string(kImplicitSphere) +
                            "[[surface]]\nkind = \"sphere\"\ncenter = [0.0, 0.0, 2.0]\n"
                            "radius = 0.5\n");
  reference::ReferenceTracer tracer(plan);
  const RayRoot r = tracer.trace_pixel(16, 16);
  ASSERT_EQ(r.status, RootStatus::root);
  EXPECT_NEAR(r.t, 2.5, 1e-12);
  EXPECT_EQ(r.surface, 1);
}

TEST(ReferenceTracer, UncertainSurfaceBeforeTheNearestRootMakesThePixelUncertain) {
  // (z - c)^2 = 0 is a plane where f touches 0 without a sign change: never certifiable.
  const std::string sphere =
      "[[surface]]\nkind = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0\n";
  const std::string in_front =
      "[[surface]]\nf = \"(z - 2)^2\"\nbounds = { min = [-3.0, -3.0, 1.0], max = [3.0, 3.0, 3.0] "
      "}\n";
  const std::string behind =
      "[[surface]]\nf = \"(z + 2)^2\"\nbounds = { min = [-3.0, -3.0, -3.0], max = [3.0, 3.0, -1.5] "
      "}\n";
  {
    const Plan plan = plan_of(sphere + in_front);
    reference::ReferenceTracer tracer(plan);
    const RayRoot r = tracer.trace_pixel(16, 16);
    EXPECT_EQ(r.status, RootStatus::uncertain);
    EXPECT_NEAR(r.t, 3.0, 1e-4);  // certain up to the double plane at z = 2
    EXPECT_LE(r.t, 3.0);
  }
  {
    const Plan plan = plan_of(sphere + behind);
    reference::ReferenceTracer tracer(plan);
    const RayRoot r = tracer.trace_pixel(16, 16);
    EXPECT_EQ(r.status, RootStatus::root);  // the doubt lies beyond the sphere: it does not matter
    EXPECT_NEAR(r.t, 4.0, 1e-12);
  }
}

TEST(ReferenceTracer, ProbeCertifiesARootInAWindowAndNoneOutside) {
  const Plan plan = plan_of(kImplicitSphere);
  reference::ReferenceTracer tracer(plan);
  const core::Ray<double> ray = tracer.pixel_ray(16, 16);
  EXPECT_EQ(tracer.probe(ray, 3.9, 4.1), RootStatus::root);
  EXPECT_EQ(tracer.probe(ray, 0.0, 3.9), RootStatus::none);
  EXPECT_EQ(tracer.probe(ray, 4.1, 5.9), RootStatus::none);
  EXPECT_EQ(tracer.probe(ray, 4.1, 6.1), RootStatus::root);  // the far side, t = 6
  EXPECT_EQ(tracer.probe(ray, 6.1, 9.0), RootStatus::none);
}

TEST(ReferencePath, FrameHasDepthExactlyWhereTheReferenceHasARoot) {
  const Plan plan = plan_of(kImplicitSphere, 40, 30);
  ReferencePath path({1e-10, 100000, 2});
  const RenderResult result = path.render(plan, {});
  const ReferenceImage& image = path.last_image();
  ASSERT_EQ(image.pixel_count(), result.frame.pixel_count());
  size_t hits = 0;
  for (size_t k = 0; k < image.pixel_count(); ++k) {
    EXPECT_EQ(result.frame.hit(k), image.pixels[k].status == RootStatus::root);
    if (result.frame.hit(k)) {
      EXPECT_EQ(result.frame.z[k], float(image.pixels[k].t));
      ++hits;
    }
  }
  EXPECT_GT(hits, 200u);
  EXPECT_EQ(result.frame.metadata.at("path"), "reference");
  EXPECT_EQ(result.frame.metadata.at("reference.uncertain"),
            std::to_string(image.count(RootStatus::uncertain)));
  EXPECT_EQ(result.times.wall_ms.size(), 1u);
}

// The poster scenes at a quarter of 320x180 here (the test must run in seconds on 2 cores);
// nearly every pixel is certified, and how long the full 320x180 takes is in the report.
TEST(ReferencePath, PosterScenesAreCertifiedAlmostEverywhere) {
  for (const char* name : {"three-spheres", "torus", "blobby"}) {
    Scene scene = load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/poster/" + name + ".toml");
    scene.image = {160, 90};
    const Plan plan = make_plan(scene);
    const auto start = std::chrono::steady_clock::now();
    const ReferenceImage image = render_reference(plan, {1e-10, 100000, 2});
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const size_t uncertain = image.count(RootStatus::uncertain);
    std::printf("%s 160x90: %zu roots, %zu none, %zu uncertain, %s evaluations, %.2f s\n", name,
                image.count(RootStatus::root), image.count(RootStatus::none), uncertain,
                image.metadata.at("reference.evaluations.total").c_str(), s);
    EXPECT_GT(image.count(RootStatus::root), image.pixel_count() / 10) << name;
    EXPECT_LE(uncertain, image.pixel_count() / 500) << name;  // at most 0.2 %
  }
}

// Every hard case (scenes/hard/) at 80x45: the reference decides nearly every pixel, without
// ever spending a ray's budget; what is left uncertain is a tangency it will not guess.
TEST(ReferencePath, HardScenesAreCertifiedAlmostEverywhereWithinBudget) {
  size_t scenes = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/hard")) {
    if (entry.path().extension() != ".toml") continue;
    Scene scene = load_scene(entry.path().string());
    scene.image = {80, 45};
    const Plan plan = make_plan(scene);
    const ReferenceImage image = render_reference(plan, {1e-10, 100000, 2});
    const size_t uncertain = image.count(RootStatus::uncertain);
    std::printf("%-16s %5zu roots %5zu none %3zu uncertain, at most %s evaluations a ray\n",
                scene.name.c_str(), image.count(RootStatus::root), image.count(RootStatus::none),
                uncertain, image.metadata.at("reference.evaluations.max").c_str());
    // A tangent contact (f = g^2) has no sign change anywhere on its surface: every pixel
    // that sees it is uncertain by design (tests/hard/multiple_roots_test.cpp measures it
    // against the closed form instead).
    if (entry.path().stem() == "tangent-contact") {
      EXPECT_EQ(image.count(RootStatus::root), 0u);
      EXPECT_GT(uncertain, image.pixel_count() / 10);
      ++scenes;
      continue;
    }
    EXPECT_GT(image.count(RootStatus::root), 0u) << scene.name;
    // hard/flat-gradient's triple root is flat to third order: rays that graze it are left
    // uncertain a little more often (seen: 38 of 3600).
    const size_t allowed = entry.path().stem() == "flat-gradient" ? image.pixel_count() / 50
                                                                  : image.pixel_count() / 100;
    EXPECT_LE(uncertain, allowed) << scene.name;
    EXPECT_LT(std::stoul(image.metadata.at("reference.evaluations.max")), 100000u) << scene.name;
    ++scenes;
  }
  EXPECT_GE(scenes, 12u);
}

}  // namespace
}  // namespace isotrace
