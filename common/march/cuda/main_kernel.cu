// ---- main_kernel.cu: the `cuda` path's entry, one thread per pixel, writing the channels of a
// Frame (cuda_path/kernel_source.h, DeviceFrame) into one buffer each. Every loop inside the
// core has a bound from the scene's march constants, so no launch can run unbounded. Pixel
// (i, j): i from the left, j from the top (row-major, top row first, as Frame stores it).
// Blocks of the program's work group: neighbouring rays take nearly the same march, so fewer
// lanes idle at divergent loop exits than with a row of 32. The march is in Real (float, or
// double under --precision double); the channels are float whichever it is, as Frame stores
// them, so a double march's depth and normal are rounded to float here, once.

// @splice work_group

// @splice-begin frame_buffers
struct FrameBuffers {
  float4* rgba;
  float* z;
  float* nx;
  float* ny;
  float* nz;
  unsigned* steps;
  unsigned* invalid;
  unsigned* uncertain;
  unsigned* splits;
};
static_assert(sizeof(FrameBuffers) == 72, "host and device disagree on FrameBuffers' layout");
// @splice-end frame_buffers

// The block's thread count bounds the registers ptxas may give a thread; --cuda-occupancy adds
// the blocks an SM should hold (ISOTRACE_MIN_BLOCKS, nvrtc_compiler.cpp), which bounds them
// further: fewer registers, more warps to hide latency, perhaps spills (docs/cuda-kernel.md
// "Occupancy").
#ifdef ISOTRACE_MIN_BLOCKS
#define ISOTRACE_KERNEL_BOUNDS __launch_bounds__(kBlockWidth* kBlockHeight, ISOTRACE_MIN_BLOCKS)
#else
#define ISOTRACE_KERNEL_BOUNDS __launch_bounds__(kBlockWidth* kBlockHeight)
#endif
extern "C" __global__ void ISOTRACE_KERNEL_BOUNDS isotrace_render(FrameBuffers out) {
  const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
  const int j = int(blockIdx.y * blockDim.y + threadIdx.y);
  if (i >= sc.width || j >= sc.height) return;
  const SceneSurfaces surfaces{};
  // @splice-begin pixel_rays
  const isotrace::core::PixelResult<Real> px =
      isotrace::core::render_pixel<kTest, kRefine>(sc, surfaces, i, j);
  // @splice-end pixel_rays
  const unsigned idx = unsigned(j) * unsigned(sc.width) + unsigned(i);
  // @splice-begin frame_writes
  out.rgba[idx] =
      make_float4(float(px.rgba[0]), float(px.rgba[1]), float(px.rgba[2]), float(px.rgba[3]));
  out.z[idx] = float(px.t);
  out.nx[idx] = float(px.normal.x);
  out.ny[idx] = float(px.normal.y);
  out.nz[idx] = float(px.normal.z);
  out.steps[idx] = px.evals;
  out.invalid[idx] = px.invalid;
  out.uncertain[idx] = px.uncertain;
  out.splits[idx] = px.splits;
  // @splice-end frame_writes
}
