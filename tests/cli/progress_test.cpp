// Progress goes through the CLI's one progress bar, which draws only on a terminal: with stderr
// a file, as in a log, a pipe or CI, the cpu path's frames leave no progress text there. Each
// frame here takes the cpu path over a second (a small picture at a fine step), the time after
// which the path reports its rows.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/image/scratch_dir.h"
#include "tests/support/child_process.h"

namespace isotrace {
namespace {

const std::string kScene = std::string(ISOTRACE_SOURCE_DIR) + "/scenes/default.toml";
// The step and size of a frame that takes the cpu path about two seconds on two cores.
const char* kFineStep = "0.004";
const char* kSize = "320x180";

test_support::ChildResult isotrace(std::vector<std::string> args) {
  args.insert(args.begin(), ISOTRACE_BINARY);
  return test_support::run_child(args);
}

// Succeeded, and stderr (a file) holds no progress: no rows counted, no line redrawn in place.
void expect_no_progress(const test_support::ChildResult& r, const std::string& command) {
  EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
  EXPECT_EQ(r.err.find("rows"), std::string::npos) << command << ": " << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << command << ": " << r.err;
  EXPECT_EQ(r.err.find("\033["), std::string::npos) << command << ": " << r.err;
}

TEST(Progress, TheCpuPathPrintsNoProgressWhenStderrIsAFile) {
  testing::ScratchDir scratch("progress");
  expect_no_progress(isotrace({"render", kScene, "--path", "cpu", "--size", kSize, "--step",
                               kFineStep, "-o", scratch.file("render.png")}),
                     "render");
  expect_no_progress(
      isotrace({"compare", kScene, "--paths", "cpu", "--size", kSize, "--step", kFineStep,
                "--warmup", "0", "--frames", "1", "--no-accuracy", "-o", scratch.file("compare")}),
      "compare");
  expect_no_progress(isotrace({"bench", kScene, "--paths", "cpu", "--sizes", kSize, "--steps",
                               kFineStep, "--tests", "sign", "--warmup", "0", "--frames", "1",
                               "--no-accuracy", "-o", scratch.file("bench")}),
                     "bench");
}

}  // namespace
}  // namespace isotrace
