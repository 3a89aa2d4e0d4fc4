// The CUDA kernel of one plan, as source text for NVRTC: a header comment saying what it is,
// the marching core included by name (never copied: NVRTC gets the core's own bytes as
// in-memory headers, see core_source.h), the generated surface functions, a surfaces type
// that dispatches f / f_dfdt / grad by surface index, and the extern "C" kernel.
//
// Only what decides the machine code is in the text: the expressions, the interval test and
// the refiner. Camera, image size, march constants, lights, materials and parameter values
// arrive at run time (SceneData and the params array in __constant__ memory), so changing
// them reuses the cached module.
#pragma once

#include <string>

#include "common/plan.h"

namespace isotrace::cuda {

// Names shared by the generated source and the host code that launches it.
inline constexpr const char* kKernelName = "isotrace_render";
inline constexpr const char* kSceneSymbol = "isotrace_scene";    // __constant__ SceneData<float>
inline constexpr const char* kParamsSymbol = "isotrace_params";  // __constant__ float[kMaxParams]
// 8 x 8 threads: each warp covers an 8 x 4 tile of pixels, whose rays march alike, so fewer
// lanes idle at divergent loop exits than with a 32 x 1 row.
inline constexpr int kBlockWidth = 8;
inline constexpr int kBlockHeight = 8;

struct KernelSource {
  std::string text;
  std::string file_name = "scene.cu";  // the name NVRTC reports errors against
  std::string scene_name;
  std::string scene_path;
};

// The pointers the kernel writes through, one per Frame channel; the same layout as the
// generated `FrameBuffers` (seven 64-bit device pointers).
struct DeviceFrame {
  unsigned long long rgba;  // float4 per pixel
  unsigned long long z;     // float
  unsigned long long nx, ny, nz;
  unsigned long long steps;    // unsigned
  unsigned long long invalid;  // unsigned
};

KernelSource generate_kernel_source(const Plan& plan);

}  // namespace isotrace::cuda
