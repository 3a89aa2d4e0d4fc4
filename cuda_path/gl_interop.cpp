#include "cuda_path/gl_interop.h"

#include <vector>

#include "common/error.h"

namespace isotrace::cuda {

namespace {

// cudaGL.h's CU_GL_DEVICE_LIST_ALL: every GPU the current GL context uses.
constexpr int kGlDeviceListAll = 0x01;
// cuda.h's CU_GRAPHICS_REGISTER_FLAGS_WRITE_DISCARD.
constexpr unsigned kWriteDiscard = CU_GRAPHICS_REGISTER_FLAGS_WRITE_DISCARD;

}  // namespace

std::optional<std::string> gl_interop_unavailable_reason(const DeviceContext& context) {
  const Driver& d = context.driver();
  if (d.gl_interop_missing())
    return "driver has no CUDA-GL interop (" + *d.gl_interop_missing() + ")";
  context.make_current();
  constexpr unsigned kMaxDevices = 16;
  unsigned count = 0;
  std::vector<CUdevice> devices(kMaxDevices);
  // Not through ISOTRACE_CU: a refusal here (e.g. CUDA_ERROR_NO_DEVICE when the GL context is
  // Mesa's) is the answer to the question, not a failure.
  const CUresult r = d.cuGLGetDevices_v2(&count, devices.data(), kMaxDevices, kGlDeviceListAll);
  if (r != CUDA_SUCCESS)
    return "the GL context is not on a CUDA device (cuGLGetDevices: " + d.describe(r) + ")";
  for (unsigned k = 0; k < count && k < kMaxDevices; ++k)
    if (devices[k] == context.device()) return std::nullopt;
  return "the GL context runs on " + std::to_string(count) + " GPU(s), none of them CUDA device " +
         context.name();
}

GlBufferResource::GlBufferResource(const DeviceContext& context, unsigned int gl_buffer)
    : context_(&context) {
  const Driver& d = context.driver();
  if (d.gl_interop_missing()) throw Error("cuda: " + *d.gl_interop_missing(), {}, "cuda");
  context.make_current();
  ISOTRACE_CU(d, cuGraphicsGLRegisterBuffer(&resource_, gl_buffer, kWriteDiscard));
}

GlBufferResource::~GlBufferResource() {
  const Driver& d = context_->driver();
  if (mapped_) d.cuGraphicsUnmapResources(1, &resource_, nullptr);
  if (resource_) d.cuGraphicsUnregisterResource(resource_);
}

CUdeviceptr GlBufferResource::map(size_t* bytes) {
  const Driver& d = context_->driver();
  context_->make_current();
  ISOTRACE_CU(d, cuGraphicsMapResources(1, &resource_, nullptr));
  mapped_ = true;
  CUdeviceptr pointer = 0;
  size_t size = 0;
  ISOTRACE_CU(d, cuGraphicsResourceGetMappedPointer(&pointer, &size, resource_));
  if (bytes) *bytes = size;
  return pointer;
}

void GlBufferResource::unmap() {
  if (!mapped_) return;
  mapped_ = false;
  // Unchecked: called from MappedGlBuffer's destructor, which must not throw.
  context_->driver().cuGraphicsUnmapResources(1, &resource_, nullptr);
}

}  // namespace isotrace::cuda
