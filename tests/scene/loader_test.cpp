// What the loader makes of scene text: defaults, numbers, locations, and the errors that are
// not one-file-each cases (missing files, expressions from the command line).
#include <gtest/gtest.h>

#include <string>

#include "common/scene/scene_loader.h"

namespace isotrace {
namespace {

const char* kSphere = "[[surface]]\nf = \"x^2 + y^2 + z^2 - 1\"\nbounds = { radius = 1.5 }\n";

Error error_of(const std::string& text) {
  try {
    parse_scene(text, "inline.toml");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return Error("accepted");
}

TEST(SceneLoader, FillsEveryDefaultWhenOnlyASurfaceIsGiven) {
  const Scene scene = parse_scene(kSphere, "dir/minimal.toml");
  EXPECT_EQ(scene.name, "minimal");
  EXPECT_EQ(scene.path, "dir/minimal.toml");
  EXPECT_EQ(scene.camera.eye, (Vec3d{0.0, 2.5, 4.0}));
  EXPECT_EQ(scene.camera.fov_y, 45.0);
  EXPECT_EQ(scene.image.width, 1280);
  EXPECT_EQ(scene.image.height, 720);
  EXPECT_EQ(scene.march.step, 0.3);
  EXPECT_EQ(scene.march.test, IntervalTest::taylor);
  EXPECT_EQ(scene.march.refine, Refiner::ridders);
  EXPECT_EQ(scene.march.max_steps, 4096);
  EXPECT_TRUE(scene.params.empty());
  ASSERT_EQ(scene.lights.size(), 1u);  // one default light when the file names none
  EXPECT_EQ(scene.lights[0].position, (Vec3d{5.0, 5.0, 5.0}));
  EXPECT_FALSE(scene.shading.shadows);
  ASSERT_EQ(scene.surfaces.size(), 1u);
  const Surface& s = scene.surfaces[0];
  EXPECT_EQ(s.kind, Surface::Kind::implicit);
  EXPECT_EQ(s.name, "surface[0]");
  EXPECT_EQ(s.bounds.kind, Bounds::Kind::sphere);
  EXPECT_EQ(s.bounds.radius, 1.5);
  EXPECT_EQ(s.bounds.center, (Vec3d{0.0, 0.0, 0.0}));
  EXPECT_EQ(s.material.color, (Vec3d{0.8, 0.8, 0.8}));
  EXPECT_EQ(s.where.line, 1);
}

TEST(SceneLoader, AcceptsIntegersWhereverANumberIsExpected) {
  const Scene scene = parse_scene(
      "[camera]\neye = [1, 2, 3]\nfov_y = 40\n[march]\nstep = 1\ntolerance = 0.001\n"
      "max_refine = 20.0\n[params]\nk = 3\n" +
          std::string(kSphere),
      "ints.toml");
  EXPECT_EQ(scene.camera.eye, (Vec3d{1.0, 2.0, 3.0}));
  EXPECT_EQ(scene.camera.fov_y, 40.0);
  EXPECT_EQ(scene.march.step, 1.0);
  EXPECT_EQ(scene.march.max_refine, 20);  // an integral float is an integer too
  ASSERT_EQ(scene.params.size(), 1u);
  EXPECT_EQ(scene.params[0].value, 3.0);
}

TEST(SceneLoader, KeepsParamsInFileOrder) {
  const Scene scene =
      parse_scene("[params]\nzeta = 1\nalpha = 2.5\nmid = -3\n" + std::string(kSphere), "p.toml");
  ASSERT_EQ(scene.params.size(), 3u);
  EXPECT_EQ(scene.params[0].name, "zeta");
  EXPECT_EQ(scene.params[1].name, "alpha");
  EXPECT_EQ(scene.params[1].value, 2.5);
  EXPECT_EQ(scene.params[2].name, "mid");
  EXPECT_EQ(scene.params[2].value, -3.0);
}

TEST(SceneLoader, PointsTheExpressionLocationAtItsFirstCharacterInsideTheQuotes) {
  const Scene scene = parse_scene(
      "[[surface]]\n  f   =  \"x - 1\"\nbounds = { radius = 2 }\n"
      "[[surface]]\nf = 'y + 2'\nbounds = { radius = 2 }\n"
      "[[surface]]\nf = \"\"\"\nz*z - 1\"\"\"\nbounds = { radius = 2 }\n",
      "f.toml");
  ASSERT_EQ(scene.surfaces.size(), 3u);
  EXPECT_EQ(scene.surfaces[0].f_where.line, 2);
  EXPECT_EQ(scene.surfaces[0].f_where.column, 11);
  EXPECT_EQ(scene.surfaces[1].f_where.line, 5);
  EXPECT_EQ(scene.surfaces[1].f_where.column, 6);
  // A newline right after """ is trimmed by TOML, so the expression starts on the next line.
  EXPECT_EQ(scene.surfaces[2].f, "z*z - 1");
  EXPECT_EQ(scene.surfaces[2].f_where.line, 9);
  EXPECT_EQ(scene.surfaces[2].f_where.column, 1);
  EXPECT_EQ(scene.surfaces[1].where.line, 4);
}

TEST(SceneLoader, ReadsAnalyticSurfacesAndNormalisesThePlane) {
  const Scene scene = parse_scene(
      "[[surface]]\nkind = \"sphere\"\ncenter = [1, 2, 3]\nradius = 0.5\nname = \"ball\"\n"
      "[[surface]]\nkind = \"plane\"\nnormal = [0, 2, 0]\noffset = -3\n"
      "material = { color = [0.1, 0.2, 0.3], diffuse = 0.5, specular = 0, shininess = 8 }\n",
      "a.toml");
  ASSERT_EQ(scene.surfaces.size(), 2u);
  EXPECT_EQ(scene.surfaces[0].kind, Surface::Kind::sphere);
  EXPECT_EQ(scene.surfaces[0].name, "ball");
  EXPECT_EQ(scene.surfaces[0].center, (Vec3d{1.0, 2.0, 3.0}));
  EXPECT_EQ(scene.surfaces[0].radius, 0.5);
  const Surface& plane = scene.surfaces[1];
  EXPECT_EQ(plane.kind, Surface::Kind::plane);
  EXPECT_EQ(plane.name, "surface[1]");
  // dot(n, p) = offset scaled by 1/|n|: the same plane y = -1.5 with a unit normal.
  EXPECT_EQ(plane.normal, (Vec3d{0.0, 1.0, 0.0}));
  EXPECT_EQ(plane.offset, -1.5);
  EXPECT_EQ(plane.material.color, (Vec3d{0.1, 0.2, 0.3}));
  EXPECT_EQ(plane.material.diffuse, 0.5);
  EXPECT_EQ(plane.material.specular, 0.0);
  EXPECT_EQ(plane.material.shininess, 8.0);
}

TEST(SceneLoader, ReadsBoxBoundsLightsShadingAndTheSceneName) {
  const Scene scene = parse_scene(
      "name = \"boxed\"\nlight = [{ position = [1, 2, 3] }, { color = [0.5, 0.5, 0.5] }]\n"
      "[shading]\nshadows = true\nambient = 0.2\nbackground = [0, 0, 0]\n"
      "[[surface]]\nf = \"x\"\nbounds = { min = [-1, -2, -3], max = [1, 2, 3.5] }\n",
      "file-stem.toml");
  EXPECT_EQ(scene.name, "boxed");
  EXPECT_TRUE(scene.shading.shadows);
  EXPECT_EQ(scene.shading.ambient, 0.2);
  EXPECT_EQ(scene.shading.background, (Vec3d{0.0, 0.0, 0.0}));
  ASSERT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.lights[0].position, (Vec3d{1.0, 2.0, 3.0}));
  EXPECT_EQ(scene.lights[1].position, (Vec3d{5.0, 5.0, 5.0}));
  EXPECT_EQ(scene.lights[1].color, (Vec3d{0.5, 0.5, 0.5}));
  const Bounds& b = scene.surfaces.at(0).bounds;
  EXPECT_EQ(b.kind, Bounds::Kind::box);
  EXPECT_EQ(b.min, (Vec3d{-1.0, -2.0, -3.0}));
  EXPECT_EQ(b.max, (Vec3d{1.0, 2.0, 3.5}));
}

TEST(SceneLoader, PointsAnUnknownKeyErrorAtTheKeysColumn) {
  const Error e = error_of("[march]\n   stpe = 0.3\n" + std::string(kSphere));
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 4);
  EXPECT_EQ(e.format(),
            "inline.toml:2:4: march.stpe: unknown key 'stpe' in [march] "
            "(did you mean 'step'?)");
}

TEST(SceneLoader, ListsTheKnownKeysWhenNoneIsClose) {
  const Error e = error_of("[image]\nbrightness = 2\n" + std::string(kSphere));
  EXPECT_NE(e.message().find("known keys: width, height"), std::string::npos) << e.format();
}

TEST(SceneLoader, ReportsTomlSyntaxErrorsAtTomlsLineAndColumn) {
  const Error e = error_of("[march]\nstep = 0.3\ntest = \"sign\n" + std::string(kSphere));
  EXPECT_EQ(e.where().line, 3);
  EXPECT_GT(e.where().column, 1);
  EXPECT_EQ(e.message().rfind("TOML syntax error: ", 0), 0u) << e.format();
}

TEST(SceneLoader, RejectsAMissingFileNamingIt) {
  try {
    load_scene("scenes/no-such-scene.toml");
    FAIL() << "a missing file was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "scenes/no-such-scene.toml");
    EXPECT_EQ(e.format(), "scenes/no-such-scene.toml: no such scene file");
  }
}

TEST(SceneLoader, RejectsADirectory) {
  EXPECT_THROW(load_scene(std::string(ISOTRACE_SOURCE_DIR) + "/scenes"), Error);
}

TEST(SceneFromExpression, MakesOneImplicitSurfaceInASphereOfTheGivenRadius) {
  const Scene scene = scene_from_expression("x^2+y^2+z^2-1", 3.0);
  EXPECT_TRUE(scene.path.empty());
  ASSERT_EQ(scene.surfaces.size(), 1u);
  const Surface& s = scene.surfaces[0];
  EXPECT_EQ(s.kind, Surface::Kind::implicit);
  EXPECT_EQ(s.f, "x^2+y^2+z^2-1");
  EXPECT_EQ(s.bounds.kind, Bounds::Kind::sphere);
  EXPECT_EQ(s.bounds.radius, 3.0);
  // Column 1: an expression error's column is then its column in the argument.
  EXPECT_EQ(s.f_where.line, 1);
  EXPECT_EQ(s.f_where.column, 1);
  EXPECT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene_from_expression("x").surfaces[0].bounds.radius, 2.0);
}

TEST(SceneFromExpression, RejectsAnEmptyExpressionAndANonPositiveRadius) {
  EXPECT_THROW(scene_from_expression("  "), Error);
  EXPECT_THROW(scene_from_expression("x", 0.0), Error);
  EXPECT_THROW(scene_from_expression("x", -1.0), Error);
}

}  // namespace
}  // namespace isotrace
