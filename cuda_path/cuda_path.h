// The `cuda` path: the plan's kernel generated as CUDA C++, compiled by NVRTC (cached), and
// launched through the driver API, one thread per pixel. Frames are timed on the GPU with an
// event pair around each launch and on the host from launch to the end of readback.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "common/codegen/program.h"
#include "common/path.h"
#include "cuda_path/kernel_source.h"
#include "cuda_path/nvrtc_compiler.h"

namespace isotrace::cuda {

class DeviceContext;
class Module;
struct DeviceFrame;

struct CudaOptions {
  codegen::CudaMath math = codegen::CudaMath::fmad;    // --cuda-math (common/codegen/target.h)
  codegen::CudaLibm libm = codegen::kDefaultCudaLibm;  // --cuda-libm (the same)
  // --cuda-occupancy: the warps an SM should hold at least. The kernel asks ptxas for enough
  // resident blocks of its block (min_blocks_for) and ptxas caps its registers to fit; 0 leaves
  // the registers to ptxas. At most codegen::kMaxCudaOccupancyWarps.
  int occupancy_warps = 0;
  bool no_cache = false;            // compile afresh, and store nothing
  std::string arch;                 // e.g. "sm_90"; empty: the device's own compute capability
  bool line_info = true;            // -lineinfo, for compute-sanitizer and profilers
  int device = 0;                   // device ordinal
  std::filesystem::path cache_dir;  // empty: ModuleCache::default_directory()
  codegen::Specialization specialize = codegen::kDefaultSpecialization;  // --specialize
  // --precision: the kernel's march in float or double; the frame is float either way.
  codegen::Precision precision = codegen::Precision::f32;
  ChannelSet channels = ChannelSet::full;  // --channels: what the kernel writes and reads back
  // --cuda-block: the thread block, width x height threads (one a pixel), at most 1024. Each
  // warp is 32 threads of consecutive x: 8 x 8 gives warps of 8 x 4 pixels (kernel_source.h).
  int block_x = kBlockWidth, block_y = kBlockHeight;
  // The steps channel counts the march's samples alone (Frame's kStepsOfSamples): a counting
  // frame of the floor, a kernel of its own.
  bool count_samples_only = false;
};

// What the last render compiled, for reports and tests.
struct CompileInfo {
  std::string arch;
  std::vector<std::string> options;
  std::string cache_key;
  bool from_cache = false;  // the CUBIN came from the disk cache
  bool reused = false;      // the module was already loaded by this path: nothing compiled
  double compile_ms = 0.0;  // generation + NVRTC (or cache read) + module load
  // ptxas's registers, stack and spills, with the occupancy of the path's block on `arch`;
  // nullopt when ptxas said nothing (kernel_resources.h).
  std::optional<KernelResources> resources;
};

class CudaPath : public Path {
 public:
  // Why the cuda path cannot run here ("libcuda.so.1 not found", "no CUDA device", ...), or
  // nullopt. Builds nothing; cheap after the first call.
  static std::optional<std::string> unavailable_reason();

  // Retains the device's primary context. Throws isotrace::Error "cuda: unavailable (...)".
  explicit CudaPath(CudaOptions options = {});
  ~CudaPath() override;

  std::string name() const override { return path_name(PathId::cuda); }
  std::string device() const override;  // the device's name, e.g. "NVIDIA H100 80GB HBM3"
  RenderResult render(const Plan& plan, const RenderRequest& request) override;

  // One frame of `plan` into channel buffers the caller owns (the viewer's mapped GL buffer,
  // cuda_path/gl_interop.h), on the default stream; returns its GPU time in ms from an event
  // pair around the launch. Nothing is read back. Defined in device_target_render.cpp.
  float render_to_device(const Plan& plan, const DeviceFrame& target);
  const DeviceContext& context() const { return *context_; }

  const CompileInfo& last_compile() const { return last_compile_; }
  // The architecture kernels are compiled for: options.arch, else the device's.
  std::string arch() const;

 private:
  const Module& module_for(const codegen::GpuProgram& program);
  // What every launch needs first: a non-empty image, this path's context current, the plan's
  // module, and the scene and parameters in its __constant__ memory.
  const Module& prepare_launch(const Plan& plan);

  // An empty kernel over the plan's grid, timed as a frame is: median ms of `frames` launches.
  double time_empty_kernel(unsigned grid_x, unsigned grid_y, int frames);
  // The empty and the hold kernel (kEmptyKernelName, kHoldKernelName): their module, compiled
  // on first use, and the two functions, looked up once (defined in cuda_path.cpp).
  struct TimingKernels;
  const TimingKernels& timing_kernels();
  // Launches the hold kernel (kHoldKernelName): the stream waits kHoldNanoseconds on the GPU.
  void hold_stream();

  CudaOptions options_;
  std::unique_ptr<DeviceContext> context_;
  std::map<std::string, std::unique_ptr<Module>> modules_;           // by cache key: loaded once
  std::map<std::string, std::optional<KernelResources>> resources_;  // the same keys
  std::unique_ptr<TimingKernels> timing_;                            // see timing_kernels()
  CompileInfo last_compile_;
};

// CompileOptions for `options` and architecture `arch`.
CompileOptions compile_options(const CudaOptions& options, const std::string& arch);

// The resident blocks of a block_x x block_y block that hold `warps` warps, rounded up to whole
// blocks: the second argument of the kernel's __launch_bounds__; 0 for warps 0.
int min_blocks_for(int warps, int block_x, int block_y);
// The kernel `options` generate (specialisation, precision, channels, block).
KernelOptions kernel_options(const CudaOptions& options);

}  // namespace isotrace::cuda
