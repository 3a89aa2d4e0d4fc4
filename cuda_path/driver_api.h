// The CUDA driver API, loaded at run time: libcuda.so.1 exists only where the NVIDIA driver
// is installed, so the binary links nothing of it and the same build starts everywhere. On a
// machine without the driver, unavailable_reason() says so in one line and nothing else runs.
// $ISOTRACE_LIBCUDA, when set, names the file to open instead of libcuda.so.1 (a driver outside
// the loader's search path; the tests' stand-in driver).
#pragma once

#include <cuda.h>

#include <optional>
#include <string>

namespace isotrace::cuda {

// Every driver function the path calls, named as in the API. cuda.h #defines many of these
// to their current ABI (cuMemAlloc -> cuMemAlloc_v2, cuEventElapsedTime -> _v2, ...); the
// table below is expanded after those macros, so each member and each symbol looked up is
// the versioned name the headers were written against.
#define ISOTRACE_CUDA_DRIVER_FUNCTIONS(X) \
  X(cuGetErrorName)                       \
  X(cuGetErrorString)                     \
  X(cuInit)                               \
  X(cuDriverGetVersion)                   \
  X(cuDeviceGetCount)                     \
  X(cuDeviceGet)                          \
  X(cuDeviceGetName)                      \
  X(cuDeviceGetAttribute)                 \
  X(cuDevicePrimaryCtxRetain)             \
  X(cuDevicePrimaryCtxRelease)            \
  X(cuCtxSetCurrent)                      \
  X(cuCtxSynchronize)                     \
  X(cuModuleLoadData)                     \
  X(cuModuleUnload)                       \
  X(cuModuleGetFunction)                  \
  X(cuModuleGetGlobal)                    \
  X(cuMemAlloc)                           \
  X(cuMemFree)                            \
  X(cuMemcpyHtoD)                         \
  X(cuMemcpyDtoH)                         \
  X(cuMemsetD8)                           \
  X(cuLaunchKernel)                       \
  X(cuStreamCreate)                       \
  X(cuStreamDestroy)                      \
  X(cuStreamSynchronize)                  \
  X(cuEventCreate)                        \
  X(cuEventRecord)                        \
  X(cuEventSynchronize)                   \
  X(cuEventElapsedTime)                   \
  X(cuEventDestroy)

class Driver {
 public:
  // The process-wide driver: libcuda.so.1 opened, every function resolved and cuInit(0) done,
  // once. Throws isotrace::Error with the reason when that is not possible.
  static const Driver& get();

  // Why the driver cannot be used here, in one line ("libcuda.so.1 not found", "cuInit:
  // CUDA_ERROR_NO_DEVICE (...)"), or nullopt when it can. Cheap after the first call.
  static std::optional<std::string> unavailable_reason();

  // Throws isotrace::Error "cuda: CALL failed: CUDA_ERROR_X (description)" unless `result`
  // is CUDA_SUCCESS. Use through ISOTRACE_CU, which passes the call as written.
  void check(CUresult result, const char* call) const;

  // "CUDA_ERROR_OUT_OF_MEMORY (out of memory)".
  std::string describe(CUresult result) const;

  int version() const { return version_; }  // cuDriverGetVersion: 13000 for CUDA 13.0

#define ISOTRACE_CUDA_DRIVER_MEMBER(name) decltype(&::name) name = nullptr;
  ISOTRACE_CUDA_DRIVER_FUNCTIONS(ISOTRACE_CUDA_DRIVER_MEMBER)
#undef ISOTRACE_CUDA_DRIVER_MEMBER

 private:
  Driver() = default;
  int version_ = 0;
  friend struct DriverLoader;
};

}  // namespace isotrace::cuda

// Calls one driver function through `driver` and checks its result:
//   ISOTRACE_CU(d, cuMemAlloc(&ptr, bytes));
#define ISOTRACE_CU(driver, call) (driver).check((driver).call, #call)
