#include "cuda_path/driver_api.h"

#include <dlfcn.h>

#include <cstdlib>

#include "common/error.h"

// Expands its argument first, so that a name cuda.h #defines is stringised as its target.
#define ISOTRACE_CUDA_STRINGIFY_EXPANDED(x) ISOTRACE_CUDA_STRINGIFY(x)
#define ISOTRACE_CUDA_STRINGIFY(x) #x

namespace isotrace::cuda {

// Loads the driver once; keeps the reason when that fails, so every later probe is cheap and
// says the same thing.
struct DriverLoader {
  Driver driver;
  std::optional<std::string> failure;

  DriverLoader() {
    // RTLD_LOCAL: the driver's symbols stay out of the global namespace; we reach them only
    // through the table. The handle is never closed: the driver lives as long as the process.
    // $ISOTRACE_LIBCUDA names another file (a driver outside the loader's path, or the tests'
    // stand-in driver).
    const char* override_path = std::getenv("ISOTRACE_LIBCUDA");
    const std::string path = override_path && *override_path ? override_path : "libcuda.so.1";
    void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      failure = path + " not found";
      return;
    }
#define ISOTRACE_CUDA_DRIVER_RESOLVE(name)                                                         \
  driver.name =                                                                                    \
      reinterpret_cast<decltype(driver.name)>(dlsym(lib, ISOTRACE_CUDA_STRINGIFY_EXPANDED(name))); \
  if (!driver.name) {                                                                              \
    failure = path + " lacks " ISOTRACE_CUDA_STRINGIFY_EXPANDED(name) " (driver too old)";         \
    return;                                                                                        \
  }
    ISOTRACE_CUDA_DRIVER_FUNCTIONS(ISOTRACE_CUDA_DRIVER_RESOLVE)
#undef ISOTRACE_CUDA_DRIVER_RESOLVE
    resolve_gl_interop(lib, path);

    if (CUresult r = driver.cuInit(0); r != CUDA_SUCCESS) {
      failure = "cuInit: " + driver.describe(r);
      return;
    }
    if (CUresult r = driver.cuDriverGetVersion(&driver.version_); r != CUDA_SUCCESS) {
      failure = "cuDriverGetVersion: " + driver.describe(r);
      return;
    }
    // The kernels are compiled by NVRTC 13 for the device; an older driver cannot load them.
    if (driver.version_ < CUDA_VERSION) {
      failure = "driver supports CUDA " + std::to_string(driver.version_ / 1000) + "." +
                std::to_string(driver.version_ % 1000 / 10) + ", this build needs " +
                std::to_string(CUDA_VERSION / 1000) + "." +
                std::to_string(CUDA_VERSION % 1000 / 10);
      return;
    }
    int count = 0;
    if (CUresult r = driver.cuDeviceGetCount(&count); r != CUDA_SUCCESS) {
      failure = "cuDeviceGetCount: " + driver.describe(r);
      return;
    }
    if (count == 0) failure = "no CUDA device";
  }

  // Optional: a missing entry point disables interop only (all of its table stays null).
  void resolve_gl_interop(void* lib, const std::string& path) {
#define ISOTRACE_CUDA_GL_RESOLVE(name)                                                             \
  driver.name =                                                                                    \
      reinterpret_cast<decltype(driver.name)>(dlsym(lib, ISOTRACE_CUDA_STRINGIFY_EXPANDED(name))); \
  if (!driver.name && !driver.gl_interop_missing_)                                                 \
    driver.gl_interop_missing_ = path + " lacks " ISOTRACE_CUDA_STRINGIFY_EXPANDED(name);
    ISOTRACE_CUDA_GL_FUNCTIONS(ISOTRACE_CUDA_GL_RESOLVE)
#undef ISOTRACE_CUDA_GL_RESOLVE
    if (driver.gl_interop_missing_) {
#define ISOTRACE_CUDA_GL_CLEAR(name) driver.name = nullptr;
      ISOTRACE_CUDA_GL_FUNCTIONS(ISOTRACE_CUDA_GL_CLEAR)
#undef ISOTRACE_CUDA_GL_CLEAR
    }
  }
};

namespace {
const DriverLoader& loader() {
  static const DriverLoader instance;  // thread-safe, once
  return instance;
}
}  // namespace

const Driver& Driver::get() {
  const DriverLoader& l = loader();
  if (l.failure) throw Error("cuda: unavailable (" + *l.failure + ")", {}, "cuda");
  return l.driver;
}

std::optional<std::string> Driver::unavailable_reason() {
  return loader().failure;
}

std::string Driver::describe(CUresult result) const {
  const char* name = nullptr;
  const char* text = nullptr;
  // Both are themselves driver calls; if they fail, say the number rather than nothing.
  if (!cuGetErrorName || cuGetErrorName(result, &name) != CUDA_SUCCESS || !name)
    return "CUresult " + std::to_string(int(result));
  if (!cuGetErrorString || cuGetErrorString(result, &text) != CUDA_SUCCESS || !text) return name;
  return std::string(name) + " (" + text + ")";
}

void Driver::check(CUresult result, const char* call) const {
  if (result == CUDA_SUCCESS) return;
  throw Error(std::string("cuda: ") + call + " failed: " + describe(result), {}, "cuda");
}

}  // namespace isotrace::cuda
