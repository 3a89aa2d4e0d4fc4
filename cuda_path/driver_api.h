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

// CUDA-GL interop, for the viewer (docs/platform-notes.md "CUDA-GL interop"). A second table,
// resolved apart and optionally: a driver without these entry points (or the tests' stand-in, which
// has none) still runs every other part of the path, and gl_interop_missing() says what is lacking.
// cudaGL.h is not included: it pulls in <GL/gl.h>, which must not meet glad's gl.h in the viewer,
// so the two functions it declares get their types here (GLuint is unsigned int, CUGLDeviceList an
// int-sized enum). cuGLGetDevices is named by its current ABI, _v2, as cudaGL.h #defines it.
namespace gl_interop_types {
using cuGraphicsGLRegisterBuffer = CUresult (*)(CUgraphicsResource*, unsigned int, unsigned int);
using cuGLGetDevices_v2 = CUresult (*)(unsigned int*, CUdevice*, unsigned int, int);
using cuGraphicsUnregisterResource = decltype(&::cuGraphicsUnregisterResource);
using cuGraphicsMapResources = decltype(&::cuGraphicsMapResources);
using cuGraphicsUnmapResources = decltype(&::cuGraphicsUnmapResources);
using cuGraphicsResourceGetMappedPointer = decltype(&::cuGraphicsResourceGetMappedPointer);
}  // namespace gl_interop_types

#define ISOTRACE_CUDA_GL_FUNCTIONS(X) \
  X(cuGraphicsGLRegisterBuffer)       \
  X(cuGLGetDevices_v2)                \
  X(cuGraphicsUnregisterResource)     \
  X(cuGraphicsMapResources)           \
  X(cuGraphicsUnmapResources)         \
  X(cuGraphicsResourceGetMappedPointer)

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

  // The interop table: every member null, and the reason here, when the driver lacks one.
  const std::optional<std::string>& gl_interop_missing() const {
    return gl_interop_missing_;
  }
#define ISOTRACE_CUDA_GL_MEMBER(name) gl_interop_types::name name = nullptr;
  ISOTRACE_CUDA_GL_FUNCTIONS(ISOTRACE_CUDA_GL_MEMBER)
#undef ISOTRACE_CUDA_GL_MEMBER

 private:
  Driver() = default;
  int version_ = 0;
  std::optional<std::string> gl_interop_missing_;
  friend struct DriverLoader;
};

}  // namespace isotrace::cuda

// Calls one driver function through `driver` and checks its result:
//   ISOTRACE_CU(d, cuMemAlloc(&ptr, bytes));
#define ISOTRACE_CU(driver, call) (driver).check((driver).call, #call)
