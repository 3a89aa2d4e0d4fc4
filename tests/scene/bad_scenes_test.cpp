// The catalogue of bad scenes: one file each under tests/scene/bad/, each rejected with one
// error that names the file, the line and the key, and says what was expected.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "common/scene/scene_loader.h"

namespace isotrace {
namespace {

struct BadScene {
  const char* file;     // under tests/scene/bad/
  int line;             // where the error must point: the key for an unknown key, else
  int column;           // the value; the table for a missing key; toml++'s for syntax
  const char* key;      // the error's dotted key ("" when the error has none)
  const char* message;  // substring of the error's message
};

const BadScene kBadScenes[] = {
    {"unknown-key-typo.toml", 3, 1, "march.stpe",
     "unknown key 'stpe' in [march] (did you mean 'step'?)"},
    {"unknown-table.toml", 2, 2, "lights", "did you mean 'light'?"},
    {"unknown-top-level-key.toml", 1, 1, "step", "it belongs in [march]"},
    {"unknown-material-key.toml", 4, 14, "surface[0].material.colour", "did you mean 'color'?"},
    {"wrong-type-number.toml", 2, 9, "camera.fov_y", "expected a number, got a string"},
    {"wrong-type-integer.toml", 2, 9, "image.width", "expected an integer, got 640.5"},
    {"wrong-type-bool.toml", 2, 11, "shading.shadows", "expected true or false, got a string"},
    {"bad-array-element.toml", 3, 13, "light[0].color[1]", "expected a number, got a string"},
    {"bad-array-length.toml", 2, 7, "camera.eye", "expected an array of 3 numbers, got 2"},
    {"nan-number.toml", 2, 13, "march.tolerance", "expected a finite number, got nan"},
    {"missing-surfaces.toml", 1, 1, "surface", "the scene has no surface"},
    {"empty-surface-array.toml", 1, 11, "surface", "the array is empty"},
    {"surface-not-array.toml", 1, 1, "surface", "expected an array of tables ([[surface]])"},
    {"zero-width.toml", 2, 9, "image.width", "must be between 1 and 16384, got 0"},
    {"negative-step.toml", 2, 8, "march.step", "must be positive, got -0.3"},
    {"zero-tolerance.toml", 2, 13, "march.tolerance", "must be positive, got 0"},
    {"max-split-too-large.toml", 2, 13, "march.max_split", "must be between 0 and 16, got 40"},
    {"unknown-test.toml", 2, 8, "march.test",
     "unknown interval test 'tailor'; expected one of: sign, taylor, "},
    {"unknown-refine.toml", 2, 10, "march.refine",
     "unknown refiner 'secant'; expected one of: bisection, ridders, illinois, newton, brent"},
    {"fov-out-of-range.toml", 2, 9, "camera.fov_y", "strictly between 0 and 180 degrees, got 180"},
    {"eye-equals-target.toml", 3, 10, "camera.target", "eye and target coincide"},
    {"zero-radius-bounds.toml", 3, 41, "surface[0].bounds.radius", "must be positive, got 0"},
    {"both-radius-and-box.toml", 3, 10, "surface[0].bounds", "not both"},
    {"box-min-above-max.toml", 3, 37, "surface[0].bounds.max",
     "must exceed min on every axis; on y: 1 <= 2"},
    {"box-without-max.toml", 3, 10, "surface[0].bounds.max", "needs min and max"},
    {"implicit-without-bounds.toml", 1, 1, "surface[0].bounds", "an implicit surface needs bounds"},
    {"implicit-without-f.toml", 1, 1, "surface[0].f", "an implicit surface needs f"},
    {"empty-expression.toml", 2, 5, "surface[0].f", "the expression is empty"},
    {"sphere-key-on-implicit.toml", 3, 1, "surface[0].center", "belongs to kind = \"sphere\""},
    {"unknown-surface-kind.toml", 2, 8, "surface[0].kind",
     "unknown surface kind 'cube'; expected one of: implicit, sphere, plane"},
    {"negative-sphere-radius.toml", 3, 10, "surface[0].radius", "must be positive, got -1"},
    {"zero-plane-normal.toml", 7, 10, "surface[1].normal", "must not be the zero vector"},
    {"param-named-x.toml", 3, 5, "params.x", "is a coordinate variable"},
    {"param-not-number.toml", 2, 5, "params.R", "expected a number, got a string"},
    {"samples-not-square.toml", 2, 11, "image.samples",
     "must be a square number of samples per pixel (one of 1, 4, 9, 16, 25, 36, 49, 64), got 5"},
    {"reflect-above-one.toml", 4, 24, "surface[0].material.reflect",
     "must lie in [0, 1] (a weight of the light), got 1.5"},
    {"ior-below-one.toml", 4, 35, "surface[0].material.ior",
     "must lie in [1, 4] (an index of refraction, outside is 1), got 0.5"},
    {"max-bounces-too-many.toml", 2, 15, "shading.max_bounces", "must be between 0 and 8, got 9"},
    {"syntax-error.toml", 2, 8, "", "TOML syntax error"},
    {"duplicate-key.toml", 3, 8, "", "TOML syntax error"},
};

std::string bad_dir() {
  return std::string(ISOTRACE_SOURCE_DIR) + "/tests/scene/bad/";
}

class BadSceneTest : public testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, IsRejectedWithFileLineKeyAndMessage) {
  const BadScene& bad = GetParam();
  const std::string path = bad_dir() + bad.file;
  try {
    load_scene(path);
    FAIL() << bad.file << " was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, bad.line) << e.format();
    EXPECT_EQ(e.where().column, bad.column) << e.format();
    EXPECT_EQ(e.key(), bad.key);
    EXPECT_NE(e.message().find(bad.message), std::string::npos) << e.format();
    // The one line the CLI prints: "file:line:column: key: message".
    const std::string prefix =
        path + ":" + std::to_string(bad.line) + ":" + std::to_string(bad.column) + ": ";
    EXPECT_EQ(e.format().rfind(prefix, 0), 0u) << e.format();
    EXPECT_EQ(e.format().find('\n'), std::string::npos) << e.format();
  }
}

std::string test_name(const testing::TestParamInfo<BadScene>& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.find('.'));
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadSceneTest, testing::ValuesIn(kBadScenes), test_name);

// A file in bad/ with no row would never be checked; a row with no file would fail anyway.
TEST(BadSceneCatalogue, EveryFileHasAnExpectationAndThereAreAtLeastFifteen) {
  std::set<std::string> listed;
  for (const BadScene& bad : kBadScenes) listed.insert(bad.file);
  std::set<std::string> present;
  for (const auto& entry : std::filesystem::directory_iterator(bad_dir()))
    present.insert(entry.path().filename().string());
  EXPECT_EQ(listed, present);
  EXPECT_GE(present.size(), 15u);
}

}  // namespace
}  // namespace isotrace
