// The CUDA kernel of one plan: its program description (common/codegen/program.h) printed by the
// CUDA dialect, as source text for NVRTC. The marching core is included by name, never copied:
// NVRTC gets the core's own bytes as in-memory headers (core_source.h). What the description
// holds (the data, read at run time from __constant__ memory or compiled in; the surfaces'
// functions; the dispatch) is the same as the GLSL programs'.
#pragma once

#include <string>

#include "common/codegen/program.h"
#include "common/plan.h"

namespace isotrace::cuda {

// Names shared by the generated source and the host code that launches it.
inline constexpr const char* kKernelName = codegen::kKernelName;
inline constexpr const char* kSceneSymbol = codegen::kSceneSymbol;    // SceneData<R>
inline constexpr const char* kParamsSymbol = codegen::kParamsSymbol;  // ParamData (of R)
// The empty kernel whose launch, between the frame's events, is the overhead in every frame time.
inline constexpr const char* kEmptyKernelName = "isotrace_empty";
// One thread that spins on the GPU's clock for a given time, launched ahead of a timed frame's
// start event so that the event and the frame's launch are both queued when it runs
// (CudaPath::render says why).
inline constexpr const char* kHoldKernelName = "isotrace_hold";
// How long the hold kernel holds the stream: more than the host needs to queue an event and a
// launch (a few microseconds each), little beside the frame's wall time.
inline constexpr unsigned long long kHoldNanoseconds = 50000;
// The default thread block (--cuda-block): 8 x 8 threads, so that each warp covers an 8 x 4
// tile of pixels, whose rays march alike (fewer lanes idle at divergent loop exits than with a
// 32 x 1 row). A larger block launches fewer blocks: the launch of 32 400 blocks of 64 is about
// 25 us of an H100's 1080p frame (docs/results/2026-12-15-h100-floors.md).
inline constexpr int kBlockWidth = 8;
inline constexpr int kBlockHeight = 8;

// Blocks of `block` threads that cover `pixels` along one axis.
inline unsigned grid_size(int pixels, int block) {
  return unsigned((pixels + block - 1) / block);
}

struct KernelSource {
  std::string text;
  std::string file_name = "scene.cu";  // the name NVRTC reports errors against
  std::string scene_name;
  std::string scene_path;
  // The march's scalar. The text says it already (types, literals, functions); it is part of
  // the module cache key all the same, so that no two precisions can ever share a module.
  codegen::Precision precision = codegen::Precision::f32;
};

// The pointers the kernel of the full channel set writes through, one per Frame channel; the
// same layout as the generated `FrameBuffers` (nine 64-bit device pointers). The display and
// depth sets' FrameBuffers is one pointer (common/codegen/channel_outputs.cpp).
struct DeviceFrame {
  unsigned long long rgba;  // float4 per pixel
  unsigned long long z;     // float
  unsigned long long nx, ny, nz;
  unsigned long long steps;      // unsigned
  unsigned long long invalid;    // unsigned
  unsigned long long uncertain;  // unsigned
  unsigned long long splits;     // unsigned
};

struct KernelOptions {
  codegen::Specialization specialize = codegen::kDefaultSpecialization;
  bool highlight_invalid = false;                          // or the plan's own
  codegen::Precision precision = codegen::Precision::f32;  // --precision
  // --channels: full writes DeviceFrame's nine buffers; display one uint32 a pixel (RGBA8, R
  // in the low byte), depth one float (Z): the kernel's FrameBuffers is then one pointer.
  ChannelSet channels = ChannelSet::full;
  // The thread block the kernel is launched with (__launch_bounds__ is their product).
  int block_x = kBlockWidth, block_y = kBlockHeight;
  // The steps buffer counts the march's samples alone (codegen::ProgramOptions).
  bool count_samples_only = false;
};

// The description of the plan's kernel (block block_x x block_y).
codegen::GpuProgram describe_kernel(const Plan& plan, const KernelOptions& options = {});
KernelSource kernel_source_of(const codegen::GpuProgram& program);
KernelSource generate_kernel_source(const Plan& plan, const KernelOptions& options = {});

}  // namespace isotrace::cuda
