// Orbit, pan and zoom move the camera as the mouse promises, and never break its basis.
#include <gtest/gtest.h>

#include <cmath>

#include "compare/viewer/orbit_camera.h"

namespace isotrace::viewer {
namespace {

double distance(const Vec3d& a, const Vec3d& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

Vec3d direction(const Camera& c) {
  const double d = distance(c.target, c.eye);
  return {(c.target[0] - c.eye[0]) / d, (c.target[1] - c.eye[1]) / d, (c.target[2] - c.eye[2]) / d};
}

Camera start() {
  Camera c;
  c.eye = {0.0, 2.5, 4.0};
  c.target = {0.5, 0.0, 0.0};
  c.up = {0.0, 1.0, 0.0};
  c.fov_y = 45.0;
  return c;
}

TEST(OrbitCamera, OrbitKeepsTheDistanceToTheTargetAndTheTarget) {
  const Camera c = start();
  const double d0 = distance(c.eye, c.target);
  for (double yaw : {-2.0, -0.3, 0.0, 0.7, 3.0})
    for (double pitch : {-1.0, -0.1, 0.2, 1.2}) {
      const Camera o = orbit(c, yaw, pitch);
      EXPECT_NEAR(distance(o.eye, o.target), d0, 1e-12) << yaw << " " << pitch;
      EXPECT_EQ(o.target, c.target);
    }
}

TEST(OrbitCamera, YawAloneKeepsTheEyesHeightAndPitchRaisesIt) {
  const Camera c = start();
  const Camera yawed = orbit(c, 0.8, 0.0);
  EXPECT_NEAR(yawed.eye[1], c.eye[1], 1e-12);
  EXPECT_GT(distance(yawed.eye, c.eye), 0.5);
  EXPECT_GT(orbit(c, 0.0, 0.3).eye[1], c.eye[1]);
  EXPECT_LT(orbit(c, 0.0, -0.3).eye[1], c.eye[1]);
}

TEST(OrbitCamera, PitchStopsShortOfThePoleSoTheBasisStaysDefined) {
  const Camera c = start();
  const Camera top = orbit(c, 0.0, 10.0);  // far past straight above
  const Vec3d f = direction(top);
  const double along_up = -f[1];  // up is +y: looking down means f.y near -1
  EXPECT_LT(along_up, 1.0 - 1e-6);
  EXPECT_GT(along_up, 0.99);
}

TEST(OrbitCamera, PanMovesEyeAndTargetTogetherAndKeepsTheViewDirection) {
  const Camera c = start();
  const Camera p = pan(c, 0.25, -0.1);
  const Vec3d f0 = direction(c), f1 = direction(p);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f0[k], f1[k], 1e-12);
  EXPECT_NEAR(distance(p.eye, c.eye), distance(p.target, c.target), 1e-12);
  // A drag over the whole view height moves the scene by the height it shows at the target.
  const double view_height = 2.0 * distance(c.eye, c.target) * std::tan(22.5 * M_PI / 180.0);
  EXPECT_NEAR(distance(pan(c, 0.0, 1.0).target, c.target), view_height, 1e-9);
}

TEST(OrbitCamera, ZoomScalesTheDistanceAndNeverPassesTheTarget) {
  const Camera c = start();
  const double d0 = distance(c.eye, c.target);
  EXPECT_NEAR(distance(zoom(c, 0.5).eye, c.target), 0.5 * d0, 1e-12);
  EXPECT_NEAR(distance(zoom(c, 2.0).eye, c.target), 2.0 * d0, 1e-12);
  const Camera close = zoom(c, 1e-9);
  EXPECT_GE(distance(close.eye, close.target), 1e-3 - 1e-15);
  const Vec3d f0 = direction(c), f1 = direction(close);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f0[k], f1[k], 1e-9);
  EXPECT_EQ(zoom(c, 0.0).eye, c.eye);  // a factor that makes no sense changes nothing
}

}  // namespace
}  // namespace isotrace::viewer
