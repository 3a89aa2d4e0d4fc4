#include "cuda_path/device_context.h"

#include "common/error.h"

namespace isotrace::cuda {

DeviceContext::DeviceContext(int ordinal) : driver_(&Driver::get()) {
  const Driver& d = *driver_;
  ISOTRACE_CU(d, cuDeviceGet(&device_, ordinal));
  char name[256] = {};
  ISOTRACE_CU(d, cuDeviceGetName(name, int(sizeof name - 1), device_));
  name_ = name;
  ISOTRACE_CU(
      d, cuDeviceGetAttribute(&cc_major_, CU_DEVICE_ATTRIBUTE_COMPUTE_CAPABILITY_MAJOR, device_));
  ISOTRACE_CU(
      d, cuDeviceGetAttribute(&cc_minor_, CU_DEVICE_ATTRIBUTE_COMPUTE_CAPABILITY_MINOR, device_));
  ISOTRACE_CU(d, cuDevicePrimaryCtxRetain(&context_, device_));
  try {
    make_current();
  } catch (...) {
    d.cuDevicePrimaryCtxRelease(device_);
    throw;
  }
}

DeviceContext::~DeviceContext() {
  if (context_) driver_->cuDevicePrimaryCtxRelease(device_);
}

void DeviceContext::make_current() const {
  ISOTRACE_CU(*driver_, cuCtxSetCurrent(context_));
}

DeviceBuffer::DeviceBuffer(const DeviceContext& ctx, size_t bytes)
    : driver_(&ctx.driver()), bytes_(bytes) {
  ISOTRACE_CU(*driver_, cuMemAlloc(&ptr_, bytes == 0 ? 1 : bytes));
}

DeviceBuffer::~DeviceBuffer() {
  if (ptr_) driver_->cuMemFree(ptr_);
}

void DeviceBuffer::download(void* host, size_t bytes) const {
  if (bytes > bytes_)
    throw Error("cuda: download of " + std::to_string(bytes) + " bytes from a buffer of " +
                    std::to_string(bytes_),
                {}, "cuda");
  ISOTRACE_CU(*driver_, cuMemcpyDtoH(host, ptr_, bytes));
}

void DeviceBuffer::clear() const {
  ISOTRACE_CU(*driver_, cuMemsetD8(ptr_, 0, bytes_));
}

Module::Module(const DeviceContext& ctx, const std::vector<char>& cubin) : driver_(&ctx.driver()) {
  ISOTRACE_CU(*driver_, cuModuleLoadData(&module_, cubin.data()));
}

Module::~Module() {
  if (module_) driver_->cuModuleUnload(module_);
}

CUfunction Module::function(const char* name) const {
  CUfunction f = nullptr;
  ISOTRACE_CU(*driver_, cuModuleGetFunction(&f, module_, name));
  return f;
}

void Module::upload_global(const char* name, const void* host, size_t bytes) const {
  CUdeviceptr ptr = 0;
  size_t size = 0;
  ISOTRACE_CU(*driver_, cuModuleGetGlobal(&ptr, &size, module_, name));
  if (size != bytes)
    throw Error(std::string("cuda: the kernel's global '") + name + "' has " +
                    std::to_string(size) + " bytes, the host's " + std::to_string(bytes) +
                    " (host and kernel disagree on the layout)",
                {}, "cuda");
  ISOTRACE_CU(*driver_, cuMemcpyHtoD(ptr, host, bytes));
}

Event::Event(const DeviceContext& ctx) : driver_(&ctx.driver()) {
  ISOTRACE_CU(*driver_, cuEventCreate(&event_, CU_EVENT_DEFAULT));
}

Event::~Event() {
  if (event_) driver_->cuEventDestroy(event_);
}

void Event::record(CUstream stream) const {
  ISOTRACE_CU(*driver_, cuEventRecord(event_, stream));
}

float Event::elapsed_since(const Event& start) const {
  ISOTRACE_CU(*driver_, cuEventSynchronize(event_));
  float ms = 0.0f;
  ISOTRACE_CU(*driver_, cuEventElapsedTime(&ms, start.event_, event_));
  return ms;
}

}  // namespace isotrace::cuda
