// The driver is loaded at run time: on a machine without libcuda the same binary runs, and
// the path says why it cannot in one line. On a GPU host the probe finds the device.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include "common/error.h"
#include "cuda_path/cuda_path.h"
#include "cuda_path/driver_api.h"

namespace isotrace::cuda {
namespace {

bool dlopen_probe_finds_libcuda() {
  void* lib = dlopen("libcuda.so.1", RTLD_LAZY | RTLD_LOCAL);
  if (lib) dlclose(lib);
  return lib != nullptr;
}

TEST(DriverProbe, UnavailableDriverIsReportedInOneLineAndConstructionSaysTheSame) {
  const std::optional<std::string> why = CudaPath::unavailable_reason();
  if (!why) {
    // A machine with a driver and a device: constructing the path works and names the card.
    CudaPath path;
    EXPECT_FALSE(path.device().empty());
    EXPECT_EQ(path.arch().rfind("sm_", 0), 0u);
    return;
  }
  EXPECT_FALSE(why->empty());
  EXPECT_EQ(why->find('\n'), std::string::npos) << *why;
  EXPECT_EQ(CudaPath::unavailable_reason(), why) << "the probe must be stable";
  try {
    CudaPath path;
    FAIL() << "CudaPath constructed without a driver";
  } catch (const Error& e) {
    EXPECT_EQ(e.message(), "cuda: unavailable (" + *why + ")");
  }
}

TEST(DriverProbe, MissingLibcudaIsNamed) {
  // Where no NVIDIA driver is installed (CI, build machines) the reason is exactly this.
  if (dlopen_probe_finds_libcuda()) GTEST_SKIP() << "libcuda.so.1 is installed here";
  EXPECT_EQ(CudaPath::unavailable_reason(), std::optional<std::string>("libcuda.so.1 not found"));
}

}  // namespace
}  // namespace isotrace::cuda
