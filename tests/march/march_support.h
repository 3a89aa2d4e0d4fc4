// Scenes and small helpers shared by the marching tests.
#pragma once

#include <string>

#include "common/plan.h"
#include "common/scene/scene_loader.h"

namespace isotrace::test {

// A poster scene from scenes/poster/, at a test-sized image.
inline Scene poster_scene(const std::string& name, int width, int height) {
  Scene scene = load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/poster/" + name + ".toml");
  scene.image.width = width;
  scene.image.height = height;
  return scene;
}

// One implicit surface in a box, seen by a camera at `eye` looking at the origin.
inline Scene box_scene(const std::string& f, const Vec3d& lo, const Vec3d& hi, const Vec3d& eye,
                       int width, int height) {
  Scene scene = scene_from_expression(f);
  scene.surfaces[0].bounds.kind = Bounds::Kind::box;
  scene.surfaces[0].bounds.min = lo;
  scene.surfaces[0].bounds.max = hi;
  scene.camera.eye = eye;
  scene.camera.target = {0.0, 0.0, 0.0};
  scene.image.width = width;
  scene.image.height = height;
  return scene;
}

inline Scene with_methods(Scene scene, IntervalTest test, Refiner refine) {
  scene.march.test = test;
  scene.march.refine = refine;
  return scene;
}

}  // namespace isotrace::test
