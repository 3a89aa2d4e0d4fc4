// A stand-in for libcuda.so.1 with no GPU behind it, so that CI can run the cuda path's host
// side: dlopen and symbol lookup under the versioned names cuda.h asks for (cuMemAlloc_v2, ...),
// every result checked, buffers, module globals, events, readback and clean-up. Kernels are not
// run: a launch fills each output buffer with a pattern that tells buffer and element apart,
// so a test can check which channel landed where. Tests steer it through the fake_cuda_*
// functions at the end. Defining the functions under cuda.h's own macros gives them exactly
// the exported names of the real driver.
#include <cuda.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

struct State {
  std::map<uintptr_t, size_t> allocations;           // device pointer -> bytes
  std::map<std::string, std::vector<char>> globals;  // module globals the test declared
  int modules = 0, module_loads = 0, contexts = 0, launches = 0, events = 0, holds = 0;
  unsigned long long hold_ns = 0;  // the last hold kernel's argument
  unsigned grid[3] = {}, block[3] = {};
  std::string fail_call;
};
// $ISOTRACE_FAKE_CUDA_FAIL names a call that fails from the start, for tests that run the
// `isotrace` binary and so cannot reach fake_cuda_fail(): "cuMemAlloc" (the device is out of
// memory) or "cuCtxSynchronize" (a fault in the kernel, after which the context is lost).
State& state() {
  static State s = [] {
    State fresh;
    if (const char* call = std::getenv("ISOTRACE_FAKE_CUDA_FAIL")) fresh.fail_call = call;
    return fresh;
  }();
  return s;
}

CUresult fail_if(const char* call) {
  if (state().fail_call != call) return CUDA_SUCCESS;
  return std::strcmp(call, "cuMemAlloc") == 0 ? CUDA_ERROR_OUT_OF_MEMORY : CUDA_ERROR_LAUNCH_FAILED;
}

int module_token, function_token, empty_function_token, hold_function_token, context_token;

}  // namespace

extern "C" {

CUresult CUDAAPI cuGetErrorName(CUresult error, const char** str) {
  switch (error) {
    case CUDA_SUCCESS:
      *str = "CUDA_SUCCESS";
      return CUDA_SUCCESS;
    case CUDA_ERROR_LAUNCH_FAILED:
      *str = "CUDA_ERROR_LAUNCH_FAILED";
      return CUDA_SUCCESS;
    case CUDA_ERROR_NOT_FOUND:
      *str = "CUDA_ERROR_NOT_FOUND";
      return CUDA_SUCCESS;
    case CUDA_ERROR_INVALID_IMAGE:
      *str = "CUDA_ERROR_INVALID_IMAGE";
      return CUDA_SUCCESS;
    case CUDA_ERROR_INVALID_VALUE:
      *str = "CUDA_ERROR_INVALID_VALUE";
      return CUDA_SUCCESS;
    case CUDA_ERROR_OUT_OF_MEMORY:
      *str = "CUDA_ERROR_OUT_OF_MEMORY";
      return CUDA_SUCCESS;
    default:
      return CUDA_ERROR_INVALID_VALUE;
  }
}
CUresult CUDAAPI cuGetErrorString(CUresult error, const char** str) {
  switch (error) {
    case CUDA_ERROR_LAUNCH_FAILED:
      *str = "unspecified launch failure";
      return CUDA_SUCCESS;
    case CUDA_ERROR_NOT_FOUND:
      *str = "named symbol not found";
      return CUDA_SUCCESS;
    case CUDA_ERROR_OUT_OF_MEMORY:
      *str = "out of memory";
      return CUDA_SUCCESS;
    default:
      *str = "fake driver error";
      return CUDA_SUCCESS;
  }
}
CUresult CUDAAPI cuInit(unsigned int) {
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuDriverGetVersion(int* v) {
  *v = CUDA_VERSION;
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuDeviceGetCount(int* n) {
  *n = 1;
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuDeviceGet(CUdevice* d, int ordinal) {
  if (ordinal != 0) return CUDA_ERROR_INVALID_VALUE;
  *d = 0;
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuDeviceGetName(char* name, int len, CUdevice) {
  std::strncpy(name, "Fake CUDA Device", size_t(len));
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuDeviceGetAttribute(int* v, CUdevice_attribute a, CUdevice) {
  if (a == CU_DEVICE_ATTRIBUTE_COMPUTE_CAPABILITY_MAJOR)
    *v = 9;
  else if (a == CU_DEVICE_ATTRIBUTE_COMPUTE_CAPABILITY_MINOR)
    *v = 0;
  // An H100 SXM's figures, as its driver reports them: the peaks' arithmetic is checked on them.
  else if (a == CU_DEVICE_ATTRIBUTE_MULTIPROCESSOR_COUNT)
    *v = 132;
  else if (a == CU_DEVICE_ATTRIBUTE_CLOCK_RATE)
    *v = 1980000;
  else if (a == CU_DEVICE_ATTRIBUTE_MEMORY_CLOCK_RATE)
    *v = 2619000;
  else if (a == CU_DEVICE_ATTRIBUTE_GLOBAL_MEMORY_BUS_WIDTH)
    *v = 5120;
  else
    return CUDA_ERROR_INVALID_VALUE;
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuDevicePrimaryCtxRetain(CUcontext* c, CUdevice) {
  ++state().contexts;
  *c = reinterpret_cast<CUcontext>(&context_token);
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuDevicePrimaryCtxRelease(CUdevice) {
  --state().contexts;
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuCtxSetCurrent(CUcontext) {
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuCtxSynchronize(void) {
  return fail_if("cuCtxSynchronize");
}
CUresult CUDAAPI cuModuleLoadData(CUmodule* m, const void* image) {
  const char* p = static_cast<const char*>(image);
  if (!p || std::memcmp(p,
                        "\x7f"
                        "ELF",
                        4) != 0)
    return CUDA_ERROR_INVALID_IMAGE;
  ++state().modules;
  ++state().module_loads;
  *m = reinterpret_cast<CUmodule>(&module_token);
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuModuleUnload(CUmodule) {
  --state().modules;
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuModuleGetFunction(CUfunction* f, CUmodule, const char* name) {
  // The scene's kernel, and the empty one whose launch is the overhead in a frame's time.
  if (std::strcmp(name, "isotrace_empty") == 0) {
    *f = reinterpret_cast<CUfunction>(&empty_function_token);
    return CUDA_SUCCESS;
  }
  // The hold kernel launched ahead of each timed frame (counted apart from the frames).
  if (std::strcmp(name, "isotrace_hold") == 0) {
    *f = reinterpret_cast<CUfunction>(&hold_function_token);
    return CUDA_SUCCESS;
  }
  if (std::strcmp(name, "isotrace_render") != 0) return CUDA_ERROR_NOT_FOUND;
  *f = reinterpret_cast<CUfunction>(&function_token);
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuModuleGetGlobal(CUdeviceptr* ptr, size_t* bytes, CUmodule, const char* name) {
  auto it = state().globals.find(name);
  if (it == state().globals.end()) return CUDA_ERROR_NOT_FOUND;
  *ptr = CUdeviceptr(uintptr_t(it->second.data()));
  *bytes = it->second.size();
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuMemAlloc(CUdeviceptr* ptr, size_t bytes) {
  if (CUresult r = fail_if("cuMemAlloc"); r != CUDA_SUCCESS) return r;
  void* p = std::malloc(bytes);
  if (!p) return CUDA_ERROR_OUT_OF_MEMORY;
  state().allocations[uintptr_t(p)] = bytes;
  *ptr = CUdeviceptr(uintptr_t(p));
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuMemFree(CUdeviceptr ptr) {
  if (!state().allocations.erase(uintptr_t(ptr))) return CUDA_ERROR_INVALID_VALUE;
  std::free(reinterpret_cast<void*>(uintptr_t(ptr)));
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuMemcpyHtoD(CUdeviceptr dst, const void* src, size_t bytes) {
  std::memcpy(reinterpret_cast<void*>(uintptr_t(dst)), src, bytes);
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuMemcpyDtoH(void* dst, CUdeviceptr src, size_t bytes) {
  std::memcpy(dst, reinterpret_cast<const void*>(uintptr_t(src)), bytes);
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuMemsetD8(CUdeviceptr dst, unsigned char v, size_t n) {
  std::memset(reinterpret_cast<void*>(uintptr_t(dst)), v, n);
  return CUDA_SUCCESS;
}
// params[0] is the kernel's FrameBuffers: nine device pointers. Buffer b, element e holds
// b * 1000000 + e, as float in the float channels (0..4) and as unsigned in the others.
CUresult CUDAAPI cuLaunchKernel(CUfunction function, unsigned gx, unsigned gy, unsigned gz,
                                unsigned bx, unsigned by, unsigned bz, unsigned, CUstream,
                                void** params, void**) {
  if (CUresult r = fail_if("cuLaunchKernel"); r != CUDA_SUCCESS) return r;
  State& s = state();
  if (function == reinterpret_cast<CUfunction>(&hold_function_token)) {
    // One thread, one argument: the nanoseconds it holds the stream.
    if (gx * gy * gz * bx * by * bz != 1 || !params) return CUDA_ERROR_INVALID_VALUE;
    s.hold_ns = *static_cast<const unsigned long long*>(params[0]);
    ++s.holds;
    return CUDA_SUCCESS;
  }
  ++s.launches;
  const unsigned dims[6] = {gx, gy, gz, bx, by, bz};
  for (int i = 0; i < 3; ++i) s.grid[i] = dims[i], s.block[i] = dims[3 + i];
  if (!params) return CUDA_SUCCESS;  // the empty kernel writes nothing
  const uint64_t* buffers = static_cast<const uint64_t*>(params[0]);
  for (int b = 0; b < 9; ++b) {
    auto it = s.allocations.find(uintptr_t(buffers[b]));
    if (it == s.allocations.end()) return CUDA_ERROR_INVALID_VALUE;
    for (size_t e = 0; e < it->second / 4; ++e) {
      const unsigned value = unsigned(b) * 1000000u + unsigned(e);
      if (b < 5)
        reinterpret_cast<float*>(it->first)[e] = float(value);
      else
        reinterpret_cast<unsigned*>(it->first)[e] = value;
    }
  }
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuStreamCreate(CUstream* s, unsigned int) {
  *s = nullptr;
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuStreamDestroy(CUstream) {
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuStreamSynchronize(CUstream) {
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuEventCreate(CUevent* e, unsigned int) {
  ++state().events;
  *e = reinterpret_cast<CUevent>(new int(0));
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuEventRecord(CUevent, CUstream) {
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuEventSynchronize(CUevent) {
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuEventElapsedTime(float* ms, CUevent, CUevent) {
  *ms = 0.75f;
  return CUDA_SUCCESS;
}
CUresult CUDAAPI cuEventDestroy(CUevent e) {
  --state().events;
  delete reinterpret_cast<int*>(e);
  return CUDA_SUCCESS;
}

// --- Steering, for the tests ---
void fake_cuda_declare_global(const char* name, size_t bytes) {
  state().globals[name].assign(bytes, 0);
}
const void* fake_cuda_global(const char* name) {
  return state().globals.at(name).data();
}
void fake_cuda_fail(const char* call) {
  state().fail_call = call ? call : "";
}
int fake_cuda_live_allocations() {
  return int(state().allocations.size());
}
int fake_cuda_live_modules() {
  return state().modules;
}
int fake_cuda_module_loads() {
  return state().module_loads;
}
int fake_cuda_retained_contexts() {
  return state().contexts;
}
int fake_cuda_live_events() {
  return state().events;
}
int fake_cuda_launches() {
  return state().launches;
}
int fake_cuda_holds() {
  return state().holds;
}
unsigned long long fake_cuda_last_hold_ns() {
  return state().hold_ns;
}
void fake_cuda_last_launch(unsigned* grid, unsigned* block) {
  for (int i = 0; i < 3; ++i) grid[i] = state().grid[i], block[i] = state().block[i];
}

}  // extern "C"
