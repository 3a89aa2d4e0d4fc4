// Checks before work: every subcommand that writes refuses an output it cannot write before it
// renders anything. Each run asks for a picture that would take the cpu path well over a
// minute (8192x4096), so a refusal that came after the render would show in the time.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/image/scratch_dir.h"
#include "tests/support/child_process.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;
using test_support::ChildOptions;
using test_support::ChildResult;

const std::string kScene = std::string(ISOTRACE_SOURCE_DIR) + "/scenes/default.toml";
const char* kHuge = "8192x4096";

struct Timed {
  ChildResult result;
  double seconds = 0;
};

Timed isotrace(std::vector<std::string> args, const ChildOptions& options = {}) {
  args.insert(args.begin(), ISOTRACE_BINARY);
  const auto t0 = std::chrono::steady_clock::now();
  Timed t;
  t.result = test_support::run_child(args, options);
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

// Refused with exit 1, at once, with `message` after the file the user named.
void expect_refused(const Timed& t, const std::string& file, const std::string& message) {
  EXPECT_EQ(t.result.exit_code, 1) << t.result.err;
  EXPECT_NE(t.result.err.find("isotrace: " + file + ": "), std::string::npos) << t.result.err;
  EXPECT_NE(t.result.err.find(message), std::string::npos) << t.result.err;
  EXPECT_EQ(t.result.err.find(".tmp."), std::string::npos) << t.result.err;
  EXPECT_LT(t.seconds, 5.0) << "refused after rendering: " << t.result.err;
}

TEST(OutputChecks, RenderRefusesAnUnknownExtensionBeforeItRenders) {
  testing::ScratchDir scratch("out-ext");
  const std::string jpg = scratch.file("out.jpg");
  expect_refused(isotrace({"render", kScene, "--size", kHuge, "-o", jpg}), jpg,
                 "-o: unknown image format '.jpg': expected .exr (all channels) or .png");
  const std::string bare = scratch.file("out");
  expect_refused(isotrace({"render", kScene, "--size", kHuge, "-o", bare}), bare,
                 "no file extension");
  EXPECT_EQ(scratch.entries(), 0u);
}

TEST(OutputChecks, RenderRefusesAMissingFolderAndAFolderInTheWay) {
  testing::ScratchDir scratch("out-folder");
  const std::string missing = scratch.file("nope/out.png");
  expect_refused(isotrace({"render", kScene, "--size", kHuge, "-o", missing}), missing,
                 "folder '" + scratch.file("nope") + "' does not exist");
  fs::create_directory(scratch.file("taken.exr"));
  expect_refused(isotrace({"render", kScene, "--size", kHuge, "-o", scratch.file("taken.exr")}),
                 scratch.file("taken.exr"), "a folder of that name exists");
  std::ofstream(scratch.file("file")) << "x";
  expect_refused(isotrace({"render", kScene, "--size", kHuge, "-o", scratch.file("file/a.png")}),
                 scratch.file("file/a.png"), "is not a folder");
}

// Permission bits do not stop root, so the child drops to nobody where the tests run as root.
TEST(OutputChecks, EveryCommandRefusesAFolderItCannotWrite) {
  testing::ScratchDir scratch("out-perm");
  const fs::path locked = scratch.path() / "locked";
  fs::create_directory(locked);
  ::chmod(scratch.path().c_str(), 0755);
  ::chmod(locked.c_str(), 0555);
  ChildOptions nobody;
  nobody.as_nobody = true;
  const Timed probe = isotrace({"check", kScene}, nobody);
  if (probe.result.exit_code != 0)
    GTEST_SKIP() << "the binary or the scene cannot be read as nobody here: " << probe.result.err;
  const std::string png = (locked / "a.png").string(), dir = (locked / "report").string();
  expect_refused(isotrace({"render", kScene, "--size", kHuge, "-o", png}, nobody), png,
                 "Permission denied");
  expect_refused(isotrace({"compare", kScene, "--size", kHuge, "-o", dir}, nobody), dir,
                 "Permission denied");
  expect_refused(
      isotrace({"pareto", kScene, "--steps", "0.1,0.2", "--size", kHuge, "-o", dir}, nobody), dir,
      "Permission denied");
  const std::string prefix = (locked / "bench").string();
  expect_refused(isotrace({"bench", kScene, "--sizes", kHuge, "-o", prefix}, nobody),
                 prefix + ".csv", "Permission denied");
  expect_refused(isotrace({"view", kScene, "--screenshot", png}, nobody), png, "Permission denied");
  EXPECT_TRUE(fs::is_empty(locked));
}

TEST(OutputChecks, CompareAndParetoRefuseAFileWhereTheirFolderGoes) {
  testing::ScratchDir scratch("out-file-as-folder");
  std::ofstream(scratch.file("report")) << "not a folder";
  expect_refused(isotrace({"compare", kScene, "--size", kHuge, "-o", scratch.file("report")}),
                 scratch.file("report"), "is not a folder");
  expect_refused(isotrace({"pareto", kScene, "--steps", "0.1,0.2", "--size", kHuge, "-o",
                           scratch.file("report/sub")}),
                 scratch.file("report/sub"), "is not a folder");
  EXPECT_EQ(scratch.entries(), 1u);
}

TEST(OutputChecks, BenchRefusesAPrefixInAMissingFolder) {
  testing::ScratchDir scratch("out-bench");
  const std::string prefix = scratch.file("nope/bench");
  expect_refused(isotrace({"bench", kScene, "--sizes", kHuge, "-o", prefix}), prefix + ".csv",
                 "does not exist");
}

TEST(OutputChecks, TheViewerRefusesAScreenshotThatIsNotAWritablePngBeforeAWindowOpens) {
  testing::ScratchDir scratch("out-view");
  const std::string exr = scratch.file("view.exr");
  expect_refused(isotrace({"view", kScene, "--screenshot", exr}), exr,
                 "--screenshot: unknown image format '.exr': expected .png");
  const std::string missing = scratch.file("nope/view.png");
  expect_refused(isotrace({"view", kScene, "--offscreen", "--screenshot", missing}), missing,
                 "does not exist");
}

// `check --cubin`: the kernel NVRTC compiles for the cuda path, written whole, with the options
// it was given (what scripts/kernel-sass.sh disassembles); a missing folder is refused first.
TEST(OutputChecks, CheckWritesTheCubinNvrtcCompilesAndSaysWithWhichOptions) {
#ifndef ISOTRACE_HAVE_CUDA
  GTEST_SKIP() << "this build has no cuda path (CUDA toolkit and NVRTC missing at configure time)";
#else
  testing::ScratchDir scratch("cubin");
  const std::string cubin = scratch.file("k.cubin");
  const std::string torus = std::string(ISOTRACE_SOURCE_DIR) + "/scenes/poster/torus.toml";
  const Timed t =
      isotrace({"check", torus, "--cubin", cubin, "--cuda-math", "precise", "--no-cache"});
  ASSERT_EQ(t.result.exit_code, 0) << t.result.err;
  EXPECT_NE(t.result.out.find("cubin: " + cubin), std::string::npos) << t.result.out;
  EXPECT_NE(t.result.out.find("--gpu-architecture=sm_90"), std::string::npos) << t.result.out;
  EXPECT_NE(t.result.out.find("--fmad=false --prec-div=true --prec-sqrt=true"), std::string::npos)
      << t.result.out;
  EXPECT_NE(t.result.out.find(" registers, "), std::string::npos) << t.result.out;
  std::ifstream file(cubin, std::ios::binary);
  char magic[4] = {};
  file.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4),
            "\x7f"
            "ELF")
      << "a CUBIN is an ELF file";
  EXPECT_GT(std::filesystem::file_size(cubin), 10000u);
  EXPECT_EQ(scratch.entries(), 1u) << "no temporary file left beside it";
  // --cuda-libm outline reaches NVRTC as the core's switch (common/march/core_math.h).
  const Timed outlined =
      isotrace({"check", torus, "--cubin", cubin, "--cuda-libm", "outline", "--no-cache"});
  ASSERT_EQ(outlined.result.exit_code, 0) << outlined.result.err;
  EXPECT_NE(outlined.result.out.find(" -DISOTRACE_OUTLINE_LIBM "), std::string::npos)
      << outlined.result.out;
  // --cuda-occupancy reaches NVRTC as the kernel's minimum of resident blocks (2 warps a block).
  const Timed occupied =
      isotrace({"check", torus, "--cubin", cubin, "--cuda-occupancy", "48", "--no-cache"});
  ASSERT_EQ(occupied.result.exit_code, 0) << occupied.result.err;
  EXPECT_NE(occupied.result.out.find(" -DISOTRACE_MIN_BLOCKS=24 "), std::string::npos)
      << occupied.result.out;
  const Timed too_many = isotrace({"check", torus, "--cubin", cubin, "--cuda-occupancy", "65"});
  EXPECT_NE(too_many.result.exit_code, 0);
  EXPECT_NE(too_many.result.err.find("--cuda-occupancy: Value 65 not in range 0 to 64"),
            std::string::npos)
      << too_many.result.err;
  expect_refused(isotrace({"check", torus, "--cubin", scratch.file("nope/k.cubin")}),
                 scratch.file("nope/k.cubin"), "does not exist");
#endif
}

}  // namespace
}  // namespace isotrace
