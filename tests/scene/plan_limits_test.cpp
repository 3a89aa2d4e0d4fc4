// The image bound at the two places every path's size comes through: make_plan (whatever built
// the scene) and apply_overrides (--size and friends), before anything is rendered.
#include <gtest/gtest.h>

#include "common/plan.h"
#include "common/scene/scene_loader.h"

namespace isotrace {
namespace {

Scene sphere_scene() {
  return parse_scene("[[surface]]\nkind = \"sphere\"\nradius = 1.0\n", "sphere.toml");
}

TEST(PlanLimits, AnOverrideBeyondTheImageBoundIsRefusedAndLeavesTheSceneAsItWas) {
  Scene scene = sphere_scene();
  Overrides o;
  o.width = 100000;
  o.height = 100000;
  try {
    apply_overrides(scene, o);
    FAIL() << "accepted 100000x100000";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "--size");
    EXPECT_NE(e.message().find("image 100000x100000 is too large: each side at most 16384"),
              std::string::npos)
        << e.format();
  }
  EXPECT_EQ(scene.image.width, 1280);
  EXPECT_EQ(scene.image.height, 720);
  // One side given: the other is the scene's, and the product is what is checked.
  o.width = 16384;
  o.height = 0;
  Scene tall = parse_scene(
      "[image]\nheight = 16384\n[[surface]]\nkind = \"sphere\"\n"
      "radius = 1.0\n",
      "tall.toml");
  tall.image.height = 4096;
  EXPECT_THROW(apply_overrides(tall, o), Error);
  o.width = 1920;
  o.height = 1080;
  apply_overrides(scene, o);
  EXPECT_EQ(scene.image.width, 1920);
}

TEST(PlanLimits, APlanOfAnImageBeyondTheBoundIsRefused) {
  Scene scene = sphere_scene();
  scene.image.width = 65536;
  scene.image.height = 65536;
  EXPECT_THROW(make_plan(scene), Error);
  scene.image.width = 7680;
  scene.image.height = 4320;
  EXPECT_NO_THROW(make_plan(scene));
}

TEST(PlanLimits, ASceneImageWhoseSidesPassButWhosePixelsDoNotIsRefusedAtHeight) {
  try {
    parse_scene(
        "[image]\nwidth = 16384\nheight = 16384\n[[surface]]\nkind = \"sphere\"\n"
        "radius = 1.0\n",
        "big.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "image.height");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(e.message().find("at most 33554432 pixels in all"), std::string::npos);
  }
}

}  // namespace
}  // namespace isotrace
