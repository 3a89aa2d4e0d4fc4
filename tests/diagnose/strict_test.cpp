// --strict on the commands as library functions: warnings become exit status 3 and nothing is
// written; without it the same warnings are printed and the work goes on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compare/cli/commands.h"
#include "compare/cli/warnings.h"
#include "tests/diagnose/scene_text.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;

class Strict : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("isotrace-strict-" +
            std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string scene(const std::string& f, const std::string& extra = "") {
    const std::string path = (dir_ / "s.toml").string();
    std::ofstream(path) << testing_scenes::implicit_scene(f, extra);
    return path;
  }

  fs::path dir_;
};

TEST_F(Strict, RenderWithAWarningWritesTheImageAndSaysWhy) {
  RenderArgs args;
  args.scene = scene("0/0");
  args.output = (dir_ / "a.png").string();
  std::ostringstream out, err;
  EXPECT_EQ(run_render(args, out, err), 0);
  EXPECT_TRUE(fs::exists(args.output));
  EXPECT_NE(err.str().find("isotrace: warning: "), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("[f-not-finite]"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("[probe-not-finite]"), std::string::npos) << err.str();
}

TEST_F(Strict, RenderStopsBeforeRenderingOnAStaticWarning) {
  RenderArgs args;
  args.scene = scene("1/0");
  args.output = (dir_ / "a.png").string();
  args.strict = true;
  std::ostringstream out, err;
  EXPECT_EQ(run_render(args, out, err), kStrictExitCode);
  EXPECT_FALSE(fs::exists(args.output));
  EXPECT_NE(
      err.str().find("isotrace: --strict: 1 warning counts as an error; nothing was rendered"),
      std::string::npos)
      << err.str();
  EXPECT_TRUE(out.str().empty());
}

TEST_F(Strict, RenderStopsBeforeWritingOnAnEmptyImage) {
  // No static finding: f is finite and the step crosses the bounds; only the image is empty.
  RenderArgs args;
  args.scene = scene("x^2+y^2+z^2+1");
  args.output = (dir_ / "a.exr").string();
  args.strict = true;
  std::ostringstream out, err;
  EXPECT_EQ(run_render(args, out, err), kStrictExitCode);
  EXPECT_FALSE(fs::exists(args.output));
  EXPECT_NE(err.str().find("[empty-image]"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("the image was not written"), std::string::npos) << err.str();
}

TEST_F(Strict, CheckReportsAndStrictFails) {
  CheckArgs args;
  args.scene = scene("x^2+y^2+z^2-1", "[march]\nstep = 1e-4\n");
  std::ostringstream out, err;
  EXPECT_EQ(run_check(args, out, err), 0);
  EXPECT_NE(out.str().find("march: test"), std::string::npos);  // the plan is printed anyway
  EXPECT_NE(err.str().find("[march-cannot-cross]"), std::string::npos) << err.str();
  args.strict = true;
  std::ostringstream out2, err2;
  EXPECT_EQ(run_check(args, out2, err2), kStrictExitCode);
}

TEST_F(Strict, CompareWritesNoReport) {
  CompareArgs args;
  args.scene = scene("0/0");
  args.paths = "cpu";
  args.output = (dir_ / "report").string();
  args.frames = 1;
  args.warmup = 0;
  args.accuracy = false;
  args.strict = true;
  std::ostringstream out, err;
  EXPECT_EQ(run_compare(args, out, err), kStrictExitCode);
  EXPECT_FALSE(fs::exists(args.output));
}

TEST_F(Strict, BenchJudgesEveryStepOfTheSweep) {
  BenchArgs args;
  args.scenes = {scene("x^2+y^2+z^2-1")};
  args.paths = "cpu";
  args.steps = {0.3, 1e-300, 1e-300};
  args.sizes = {"16x16"};
  args.output = (dir_ / "b").string();
  args.accuracy = false;
  args.strict = true;
  std::ostringstream out, err;
  EXPECT_EQ(run_bench(args, out, nullptr, err), kStrictExitCode);
  EXPECT_FALSE(fs::exists(args.output + ".csv"));
  // The step's warning is printed once, not once per cell.
  const std::string text = err.str();
  EXPECT_EQ(text.find("[step-not-float]"), text.rfind("[step-not-float]")) << text;
}

TEST_F(Strict, ASoundSceneIsNotStopped) {
  RenderArgs args;
  args.scene = scene("x^2+y^2+z^2-1");
  args.output = (dir_ / "a.png").string();
  args.strict = true;
  std::ostringstream out, err;
  EXPECT_EQ(run_render(args, out, err), 0);
  EXPECT_TRUE(err.str().empty()) << err.str();
  EXPECT_TRUE(fs::exists(args.output));
}

}  // namespace
}  // namespace isotrace
