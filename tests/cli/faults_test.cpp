// How a run fails: interrupted (SIGINT, SIGTERM), out of disk, or with a GPU that gives out.
// Whatever happens, no partial or temporary file is left, a report folder holds the earlier
// complete report or the new one (never a mix), and a compare carries on past a failed path.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "common/path.h"
#include "compare/paths/path_table.h"
#include "tests/image/scratch_dir.h"
#include "tests/support/child_process.h"

namespace isotrace {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test_support::Child;
using test_support::ChildOptions;
using test_support::ChildResult;
using test_support::read_text_file;

const std::string kScene = std::string(ISOTRACE_SOURCE_DIR) + "/scenes/default.toml";

std::vector<std::string> isotrace(std::vector<std::string> args) {
  args.insert(args.begin(), ISOTRACE_BINARY);
  return args;
}

std::vector<std::string> compare_args(const std::string& dir, const std::string& size,
                                      const std::string& paths = "cpu,cpu,cpu") {
  return isotrace({"compare", kScene, "--paths", paths, "--size", size, "--frames", "1", "--warmup",
                   "0", "--no-accuracy", "-o", dir});
}

// Every entry of `dir` (names only), recursively: what a run left behind.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.push_back(fs::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

// Watches a folder for a new entry whose name contains `part` (inotify: told at once, so the
// signal lands while the file or folder is being written, not after).
class CreationWatch {
 public:
  CreationWatch(const fs::path& dir, std::string part) : part_(std::move(part)) {
    fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    inotify_add_watch(fd_, dir.c_str(), IN_CREATE);
  }
  ~CreationWatch() { ::close(fd_); }
  // True once such an entry was created; false if the child ended first or time ran out.
  bool wait(Child& child, std::chrono::seconds limit = std::chrono::seconds(120)) {
    const auto end = std::chrono::steady_clock::now() + limit;
    alignas(inotify_event) char buffer[4096];
    while (std::chrono::steady_clock::now() < end) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 5) > 0) {
        const ssize_t n = ::read(fd_, buffer, sizeof buffer);
        for (ssize_t at = 0; at < n;) {
          const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
          if (e->len > 0 && std::string(e->name).find(part_) != std::string::npos) return true;
          at += ssize_t(sizeof(inotify_event) + e->len);
        }
      }
      if (child.ended()) return false;
    }
    return false;
  }

 private:
  int fd_ = -1;
  std::string part_;
};

// A complete report in `dir`, and the bytes of two of its files to compare with later.
struct EarlierReport {
  std::string json, exr;
};
EarlierReport make_earlier_report(const std::string& dir) {
  const ChildResult r = test_support::run_child(compare_args(dir, "32x18", "cpu,cpu"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return {read_text_file(fs::path(dir) / "report.json"), read_text_file(fs::path(dir) / "cpu.exr")};
}

void expect_earlier_report_whole(const std::string& dir, const EarlierReport& earlier) {
  EXPECT_EQ(read_text_file(fs::path(dir) / "report.json"), earlier.json);
  EXPECT_EQ(read_text_file(fs::path(dir) / "cpu.exr"), earlier.exr);
  EXPECT_FALSE(fs::exists(fs::path(dir) / "cpu-3.exr")) << "a file of the interrupted run";
}

TEST(Interrupt, ARenderInterruptedWhileWritingLeavesNoFileAndExits130) {
  testing::ScratchDir scratch("fault-render-int");
  CreationWatch watch(scratch.path(), "out.exr.tmp.");
  Child child(isotrace(
      {"render", kScene, "--size", "1920x1080", "--step", "0.5", "-o", scratch.file("out.exr")}));
  ASSERT_TRUE(watch.wait(child)) << "the render ended before it wrote: " << child.wait().err;
  child.send(SIGINT);
  const ChildResult r = child.wait();
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted (SIGINT); no partial output left"), std::string::npos) << r.err;
  EXPECT_EQ(entries(scratch.path()), std::vector<std::string>{}) << "no file, no temporary file";
}

TEST(Interrupt, ARenderTerminatedWhileRenderingExits143AndWritesNothing) {
  testing::ScratchDir scratch("fault-render-term");
  Child child(isotrace(
      {"render", kScene, "--size", "1920x1080", "--frames", "50", "-o", scratch.file("out.png")}));
  ASSERT_TRUE(child.wait_for_handler(SIGTERM)) << child.wait().err;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // into the render (tens of s)
  ASSERT_FALSE(child.ended()) << child.wait().err;
  child.send(SIGTERM);
  const ChildResult r = child.wait();
  EXPECT_EQ(r.exit_code, 143) << r.err;
  EXPECT_EQ(entries(scratch.path()), std::vector<std::string>{});
}

// A compare stopped while it writes its report into the folder of an earlier
// one. The folder must still hold the earlier report, whole, and nothing of the new run.
TEST(Interrupt, ACompareInterruptedWhileWritingItsReportKeepsTheEarlierReportWhole) {
  testing::ScratchDir scratch("fault-compare-int");
  const std::string dir = scratch.file("report");
  const EarlierReport earlier = make_earlier_report(dir);
  CreationWatch watch(scratch.path(), ".incomplete.");
  Child child(compare_args(dir, "1280x720"));
  ASSERT_TRUE(watch.wait(child)) << "the compare ended before it wrote: " << child.wait().err;
  child.send(SIGINT);
  const ChildResult r = child.wait();
  EXPECT_EQ(r.exit_code, 130) << r.err;
  expect_earlier_report_whole(dir, earlier);
  for (const std::string& name : entries(scratch.path()))
    EXPECT_EQ(name.find(".incomplete."), std::string::npos) << name;
  for (const std::string& name : entries(dir))
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
}

TEST(Interrupt, ACompareTerminatedWhileRenderingKeepsTheEarlierReportAndExits143) {
  testing::ScratchDir scratch("fault-compare-term");
  const std::string dir = scratch.file("report");
  const EarlierReport earlier = make_earlier_report(dir);
  const std::vector<std::string> before = entries(scratch.path());
  Child child(compare_args(dir, "1920x1080", "cpu,cpu,cpu,cpu"));
  ASSERT_TRUE(child.wait_for_handler(SIGTERM)) << child.wait().err;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // into the first render
  ASSERT_FALSE(child.ended()) << child.wait().err;
  child.send(SIGTERM);
  const ChildResult r = child.wait();
  EXPECT_EQ(r.exit_code, 143) << r.err;
  expect_earlier_report_whole(dir, earlier);
  EXPECT_EQ(entries(scratch.path()), before);
}

// A full disk, made with a file-size limit on the child (RLIMIT_FSIZE, SIGXFSZ ignored):
// writes past 4 KiB fail with EFBIG, as they would with ENOSPC on a full file system. The
// limit holds for the child's captured stdout and stderr too, which stay well below it.
constexpr long kFileLimit = 4 * 1024;

TEST(FullDisk, ARenderThatCannotWriteItsImageSaysWhyNamesTheFileAndLeavesNothing) {
  testing::ScratchDir scratch("fault-render-full");
  for (const char* name : {"out.exr", "out.png"}) {
    ChildOptions limited;
    limited.max_file_bytes = kFileLimit;
    const ChildResult r = test_support::run_child(
        isotrace({"render", kScene, "--size", "640x360", "-o", scratch.file(name)}), limited);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("isotrace: " + scratch.file(name) + ": "), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(".tmp."), std::string::npos) << "names the temporary file: " << r.err;
    EXPECT_NE(r.err.find("File too large"), std::string::npos) << "the system's reason: " << r.err;
    size_t errors = 0;  // one error line (a slow render also prints its progress)
    for (size_t at = r.err.find("isotrace: "); at != std::string::npos;
         at = r.err.find("isotrace: ", at + 1))
      ++errors;
    EXPECT_EQ(errors, 1u) << r.err;
    EXPECT_EQ(entries(scratch.path()), std::vector<std::string>{}) << name;
  }
}

TEST(FullDisk, ACompareThatCannotWriteItsReportKeepsTheEarlierOne) {
  testing::ScratchDir scratch("fault-compare-full");
  const std::string dir = scratch.file("report");
  const EarlierReport earlier = make_earlier_report(dir);
  const std::vector<std::string> before = entries(scratch.path());
  ChildOptions limited;
  limited.max_file_bytes = kFileLimit;
  const ChildResult r = test_support::run_child(compare_args(dir, "640x360"), limited);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  expect_earlier_report_whole(dir, earlier);
  EXPECT_EQ(entries(scratch.path()), before);
}

TEST(FullDisk, TextFilesSayTheSystemsReason) {
  testing::ScratchDir scratch("fault-bench-full");
  ChildOptions limited;
  limited.max_file_bytes = 1024;  // the CSV (about 500 bytes) fits, its JSON does not
  const ChildResult r = test_support::run_child(
      isotrace({"bench", kScene, "--paths", "cpu", "--sizes", "32x18", "--frames", "1",
                "--no-accuracy", "-o", scratch.file("bench")}),
      limited);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(scratch.file("bench.json") + ": cannot write: File too large"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(entries(scratch.path()), std::vector<std::string>{});
}

// The GPU paths failing part way, on a machine with no GPU: what the user sees is one line
// naming the path and its reason, and the report of the paths that ran.
json compare_with_a_failing_path(const std::string& paths, const ChildOptions& options,
                                 const std::string& failed, const std::string& reason,
                                 const std::vector<std::string>& extra = {}) {
  testing::ScratchDir scratch("fault-gpu-" + failed);
  std::vector<std::string> args = compare_args(scratch.file("report"), "32x18", paths);
  args.insert(args.end(), extra.begin(), extra.end());
  const ChildResult r = test_support::run_child(args, options);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string line = "  " + failed + ": failed (";
  const size_t at = r.out.find(line);
  EXPECT_NE(at, std::string::npos) << r.out << r.err;
  if (at != std::string::npos) {
    const std::string whole = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_NE(whole.find(reason), std::string::npos) << whole;
  }
  return json::parse(read_text_file(fs::path(scratch.file("report")) / "report.json"));
}

std::vector<std::string> labels_of(const json& report) {
  std::vector<std::string> out;
  for (const json& p : report.at("paths")) out.push_back(p.at("label"));
  return out;
}

#ifdef ISOTRACE_FAKE_LIBCUDA
ChildOptions fake_cuda(const std::string& failing_call, const fs::path& cache) {
  ChildOptions o;
  o.env = {{"ISOTRACE_LIBCUDA", ISOTRACE_FAKE_LIBCUDA},
           {"ISOTRACE_FAKE_CUDA_FAIL", failing_call},
           {"ISOTRACE_CACHE_DIR", cache.string()}};
  return o;
}

// The stand-in libcuda has no device memory to give (cuMemAlloc: CUDA_ERROR_OUT_OF_MEMORY)
// or loses the context in the kernel (cuCtxSynchronize: a launch failure, sticky).
TEST(GpuFailure, CudaOutOfMemoryFailsThatPathInOneLineAndTheOthersCarryOn) {
  testing::ScratchDir cache("fault-cuda-cache");
  const json report =
      compare_with_a_failing_path("cpu,cuda,cpu", fake_cuda("cuMemAlloc", cache.path()), "cuda",
                                  "CUDA_ERROR_OUT_OF_MEMORY", {"--specialize", "constants"});
  EXPECT_EQ(labels_of(report), (std::vector<std::string>{"cpu", "cpu-2"}));
  ASSERT_EQ(report.at("unavailable").size(), 1u);
  EXPECT_TRUE(report.at("unavailable")[0].at("failed").get<bool>());
}

TEST(GpuFailure, ALostCudaContextFailsThatPathAndTheOthersCarryOn) {
  testing::ScratchDir cache("fault-cuda-cache-2");
  const json report =
      compare_with_a_failing_path("cuda,cpu", fake_cuda("cuCtxSynchronize", cache.path()), "cuda",
                                  "cuCtxSynchronize", {"--specialize", "constants"});
  EXPECT_EQ(labels_of(report), std::vector<std::string>{"cpu"});
}
#endif

// EGL on Mesa's llvmpipe, with one call failing under it (tests/cli/egl_fault_shim.cpp). The
// glsl paths first probe a context (call 1), then each makes its own (calls 2 and 3).
class EglFailure : public ::testing::Test {
 protected:
  void SetUp() override {
    PathOptions egl;
    egl.gl = "egl";
    if (auto why = unavailable_reason("glsl", egl))
      GTEST_SKIP() << "glsl through EGL cannot run here: " << *why;
  }
  static ChildOptions shim(const std::string& failure) {
    ChildOptions o;
    o.env = {{"LD_PRELOAD", ISOTRACE_EGL_FAULT_SHIM}, {"ISOTRACE_FAKE_EGL_FAIL", failure}};
    // Under AddressSanitizer (the asan preset) a preloaded library comes before ASan's runtime,
    // which ASan refuses unless told that the order is intended.
    const char* asan = std::getenv("ASAN_OPTIONS");
    o.env["ASAN_OPTIONS"] = std::string(asan ? asan : "") + ":verify_asan_link_order=0";
    return o;
  }
};

TEST_F(EglFailure, AContextThatCannotBeCreatedForLackOfMemoryFailsThatPathOnly) {
  const json report =
      compare_with_a_failing_path("cpu,glsl,glsl-compute", shim("eglCreateContext:2:EGL_BAD_ALLOC"),
                                  "glsl", "EGL_BAD_ALLOC", {"--gl", "egl"});
  EXPECT_EQ(labels_of(report), (std::vector<std::string>{"cpu", "glsl-compute"}));
}

TEST_F(EglFailure, ALostContextFailsThatPathOnly) {
  const json report = compare_with_a_failing_path(
      "cpu,glsl-compute,glsl", shim("eglMakeCurrent:2:EGL_CONTEXT_LOST"), "glsl-compute",
      "EGL_CONTEXT_LOST", {"--gl", "egl"});
  EXPECT_EQ(labels_of(report), (std::vector<std::string>{"cpu", "glsl"}));
}

}  // namespace
}  // namespace isotrace
