// Camera rays, bounds clipping and the analytic surfaces of the marching core, in double.
#include <gtest/gtest.h>

#include <cmath>

#include "common/device_scene.h"
#include "common/march/geometry.h"
#include "march_support.h"

namespace isotrace::core {
namespace {

TEST(Camera, CentrePixelLooksAlongForwardAndCornersFollowTheDesignFormula) {
  Scene scene = scene_from_expression("x^2 + y^2 + z^2 - 1");
  scene.camera = {{1.0, 2.0, 3.0}, {0.0, 0.5, 0.0}, {0.0, 1.0, 0.0}, 40.0};
  scene.image = {5, 3};  // odd sizes: pixel (2, 1) sits on the optical axis
  const SceneData<double> sd = isotrace::make_scene_data<double>(make_plan(scene));
  const CameraData<double>& c = sd.camera;
  // The basis is the float one every path shoots with, in double too (device_scene.cpp): the
  // reference traces the rays the float paths trace.
  const Vec3d exact = normalize(Vec3d{-1.0, -1.5, -3.0});
  const Vec3d forward{double(float(exact.x)), double(float(exact.y)), double(float(exact.z))};
  EXPECT_EQ(c.forward.x, forward.x);
  EXPECT_EQ(c.forward.z, forward.z);
  const Ray<double> centre = primary_ray(c, 5, 3, 2, 1);
  EXPECT_NEAR(dot(centre.dir, normalize(forward)), 1.0, 1e-15);
  EXPECT_NEAR(dot(centre.dir, exact), 1.0, 1e-13);
  EXPECT_NEAR(dot(c.right, c.up), 0.0, 1e-7);
  EXPECT_NEAR(c.right.y, 0.0, 1e-15) << "right = forward x up is horizontal";
  EXPECT_GT(c.up.y, 0.0);
  // Top-left pixel: sx < 0 (left), sy > 0 (up), with docs/design.md's half-pixel offsets.
  const double th = double(float(std::tan(20.0 * 3.14159265358979323846 / 180.0)));
  EXPECT_EQ(c.tan_half_fov_y, th) << "rounded to float as the paths hold it";
  const double sx = (2 * 0.5 / 5 - 1) * th * 5 / 3, sy = (1 - 2 * 0.5 / 3) * th;
  const Vec3d expect = normalize(forward + sx * c.right + sy * c.up);
  const Ray<double> corner = primary_ray(c, 5, 3, 0, 0);
  EXPECT_NEAR(corner.dir.x, expect.x, 1e-15);
  EXPECT_NEAR(corner.dir.y, expect.y, 1e-15);
  EXPECT_NEAR(corner.dir.z, expect.z, 1e-15);
  EXPECT_NEAR(length(corner.dir), 1.0, 1e-15);
  // What a surface's local frame places the ray by (docs/design.md "Local frames").
  EXPECT_NEAR(length(corner.lateral - (sx * c.right + sy * c.up)), 0.0, 1e-15);
  EXPECT_NEAR(corner.aim_length, length(forward + sx * c.right + sy * c.up), 1e-15);
}

TEST(Geometry, SphereFromOutsideInsideAndBehind) {
  const Vec3d c{0, 0, 0};
  EXPECT_DOUBLE_EQ(intersect_sphere(Vec3d{0, 0, -5}, Vec3d{0, 0, 1}, c, 1.0, 0.0), 4.0);
  EXPECT_DOUBLE_EQ(intersect_sphere(Vec3d{0, 0, 0.5}, Vec3d{0, 0, 1}, c, 1.0, 0.0), 0.5);
  EXPECT_TRUE(std::isinf(intersect_sphere(Vec3d{0, 0, 5}, Vec3d{0, 0, 1}, c, 1.0, 0.0)));
  EXPECT_TRUE(std::isinf(intersect_sphere(Vec3d{1.01, 0, -5}, Vec3d{0, 0, 1}, c, 1.0, 0.0)));
  // A tiny, distant sphere in float: b^2 - c would cancel to nothing; the stable form hits.
  const float t = intersect_sphere(Vec3f{0, 0, -1000}, Vec3f{0, 0, 1}, Vec3f{0, 0, 0}, 1e-2f, 0.f);
  EXPECT_NEAR(t, 1000.0 - 1e-2, 1e-3);
}

TEST(Geometry, PlaneHitParallelMissAndBehind) {
  const Vec3d n{0, 1, 0};
  EXPECT_DOUBLE_EQ(intersect_plane(Vec3d{0, 3, 0}, Vec3d{0, -1, 0}, n, -1.0, 0.0), 4.0);
  EXPECT_TRUE(std::isinf(intersect_plane(Vec3d{0, 3, 0}, Vec3d{1, 0, 0}, n, -1.0, 0.0)));
  EXPECT_TRUE(std::isinf(intersect_plane(Vec3d{0, 3, 0}, Vec3d{0, 1, 0}, n, -1.0, 0.0)));
}

TEST(Geometry, BoxClipHandlesAxisParallelRaysOnASlabPlane) {
  const Vec3d lo{-1, -1, -1}, hi{1, 1, 1};
  const Span<double> s = clip_box(Vec3d{-3, 0, 0}, Vec3d{1, 0, 0}, lo, hi);
  EXPECT_DOUBLE_EQ(s.t0, 2.0);
  EXPECT_DOUBLE_EQ(s.t1, 4.0);
  // Origin exactly on the y = 1 slab plane with d.y = 0: inside that slab, no NaN.
  const Span<double> on = clip_box(Vec3d{-3, 1, 0}, Vec3d{1, 0, 0}, lo, hi);
  EXPECT_FALSE(on.empty());
  EXPECT_DOUBLE_EQ(on.t0, 2.0);
  EXPECT_TRUE(clip_box(Vec3d{-3, 1.5, 0}, Vec3d{1, 0, 0}, lo, hi).empty());
  // Starting inside: t0 = 0.
  EXPECT_DOUBLE_EQ(clip_box(Vec3d{0, 0, 0}, Vec3d{0, 0, 1}, lo, hi).t0, 0.0);
  EXPECT_TRUE(clip_box(Vec3d{0, 0, 3}, Vec3d{0, 0, 1}, lo, hi).empty()) << "box behind the ray";
}

TEST(Geometry, SphereBoundsClipStartsAtZeroInside) {
  const Span<double> s = clip_sphere(Vec3d{0, 0, 0.5}, Vec3d{0, 0, 1}, Vec3d{0, 0, 0}, 2.0);
  EXPECT_DOUBLE_EQ(s.t0, 0.0);
  EXPECT_DOUBLE_EQ(s.t1, 1.5);
  EXPECT_TRUE(clip_sphere(Vec3d{0, 0, 5}, Vec3d{0, 0, 1}, Vec3d{0, 0, 0}, 2.0).empty());
}

TEST(DeviceScene, PlaneNormalIsNormalisedAndLimitsAreEnforced) {
  Scene scene = scene_from_expression("x^2 + y^2 + z^2 - 1");
  Surface plane;
  plane.kind = Surface::Kind::plane;
  plane.name = "floor";
  plane.normal = {0.0, 2.0, 0.0};
  plane.offset = -2.0;  // 2y = -2: the plane y = -1
  scene.surfaces.push_back(plane);
  const Plan plan = make_plan(scene);
  const SceneData<double> sd = isotrace::make_scene_data<double>(plan);
  EXPECT_EQ(sd.surfaces[1].kind, kSurfacePlane);
  EXPECT_DOUBLE_EQ(sd.surfaces[1].normal.y, 1.0);
  EXPECT_DOUBLE_EQ(sd.surfaces[1].offset, -1.0);
  EXPECT_EQ(sd.shadows, 0);

  Plan deep = plan;
  deep.march.max_split = kMaxSplitDepth + 1;
  EXPECT_THROW(isotrace::make_scene_data<float>(deep), Error);
}

}  // namespace
}  // namespace isotrace::core
