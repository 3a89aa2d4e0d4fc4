// CUDA-GL interop through the driver API (docs/platform-notes.md "CUDA-GL interop", after pbrt-v4's
// CUDAOutputBuffer): a GL buffer object is registered with CUDA once, then mapped around each
// launch, so a kernel writes straight into memory that GL then copies into a texture on the GPU: no
// frame crosses to the host. GL object names are passed as plain unsigned ints (a GLuint), so this
// layer needs no GL headers and keeps cuda_path/ free of GL.
//
// Interop works only when the GL context runs on the CUDA device (NVIDIA's GL, the same GPU):
// not with Mesa, not under VirtualGL-style remoting. Callers ask first and fall back to a host
// copy (cuMemcpyDtoH + glTexSubImage2D) with the reason.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "cuda_path/device_context.h"

namespace isotrace::cuda {

// Why interop cannot be used with the GL context current on this thread, or nullopt: the driver
// lacks the entry points, or no GPU of the GL context is `context`'s device (cuGLGetDevices).
// Needs a current GL context.
std::optional<std::string> gl_interop_unavailable_reason(const DeviceContext& context);

// One GL buffer object registered for CUDA (write-discard: CUDA overwrites all of it each frame,
// so the driver need not preserve what GL left there).
class GlBufferResource {
 public:
  // Needs the GL context current and the buffer's storage allocated. Throws isotrace::Error.
  GlBufferResource(const DeviceContext& context, unsigned int gl_buffer);
  ~GlBufferResource();
  GlBufferResource(const GlBufferResource&) = delete;
  GlBufferResource& operator=(const GlBufferResource&) = delete;

  // Maps the buffer on the default stream; GL must not touch it until unmap(). Returns the
  // device address; `bytes` gets the mapped size.
  CUdeviceptr map(size_t* bytes);
  // Unmaps; work issued on the default stream before it completes before GL uses the buffer.
  void unmap();

 private:
  const DeviceContext* context_;
  CUgraphicsResource resource_ = nullptr;
  bool mapped_ = false;
};

// Maps for one scope: unmapped again however the scope is left (an Error in the launch too).
class MappedGlBuffer {
 public:
  explicit MappedGlBuffer(GlBufferResource& resource) : resource_(resource) {
    pointer_ = resource_.map(&bytes_);
  }
  ~MappedGlBuffer() { resource_.unmap(); }
  MappedGlBuffer(const MappedGlBuffer&) = delete;
  MappedGlBuffer& operator=(const MappedGlBuffer&) = delete;

  CUdeviceptr pointer() const { return pointer_; }
  size_t bytes() const { return bytes_; }

 private:
  GlBufferResource& resource_;
  CUdeviceptr pointer_ = 0;
  size_t bytes_ = 0;
};

}  // namespace isotrace::cuda
