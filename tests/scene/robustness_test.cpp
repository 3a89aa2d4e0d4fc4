// Bad input gets an isotrace::Error, never a crash or another exception: every truncation and
// a few thousand single-byte corruptions of the poster scenes either load or fail cleanly,
// with a location inside the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "common/scene/scene_loader.h"
#include "tests/support/read_text.h"

namespace isotrace {
namespace {

// 0 when it loaded, 1 when it failed with an Error that points inside the text.
int load_or_error(const std::string& text) {
  const int lines = int(std::count(text.begin(), text.end(), '\n')) + 1;
  try {
    parse_scene(text, "mutant.toml");
    return 0;
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "mutant.toml") << e.format();
    EXPECT_GE(e.where().line, 1) << e.format();
    EXPECT_LE(e.where().line, lines) << e.format() << "\n" << text;
    return 1;
  }
}

const char* kPosterScenes[] = {"torus.toml", "blobby.toml", "three-spheres.toml"};

TEST(SceneLoaderRobustness, EveryTruncationOfAPosterSceneLoadsOrFailsWithAnError) {
  for (const char* name : kPosterScenes) {
    const std::string text =
        test_support::read_text_file(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/poster/" + name);
    ASSERT_GT(text.size(), 100u) << name;
    int failed = 0;
    for (size_t n = 0; n < text.size(); ++n) failed += load_or_error(text.substr(0, n));
    // Cutting before the last surface is complete must be caught most of the time.
    EXPECT_GT(failed, int(text.size()) / 2) << name;
  }
}

TEST(SceneLoaderRobustness, SingleByteCorruptionsLoadOrFailWithAnError) {
  std::mt19937 random(12345);
  const std::string alphabet = "[]{}=\",.'#\n 0123456789-+eEabcfxyz_";
  for (const char* name : kPosterScenes) {
    const std::string text =
        test_support::read_text_file(std::string(ISOTRACE_SOURCE_DIR) + "/scenes/poster/" + name);
    int failed = 0;
    for (int trial = 0; trial < 1000; ++trial) {
      std::string mutant = text;
      mutant[random() % mutant.size()] = alphabet[random() % alphabet.size()];
      failed += load_or_error(mutant);
    }
    EXPECT_GT(failed, 100) << name;  // many corruptions land in comments and numbers
  }
}

}  // namespace
}  // namespace isotrace
