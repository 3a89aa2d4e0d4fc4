#include "cuda_path/cuda_path.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "common/error.h"
#include "common/size_text.h"
#include "cuda_path/device_context.h"
#include "cuda_path/kernel_source.h"

namespace isotrace::cuda {
namespace {

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// The kernel's FrameBuffers is nine device pointers; the host passes DeviceFrame by value.
static_assert(sizeof(DeviceFrame) == 9 * sizeof(unsigned long long));
static_assert(sizeof(CUdeviceptr) == sizeof(unsigned long long));

// The device memory of one frame of the full set, one buffer per channel, in the layout Frame
// uses on the host, so that readback is one copy per channel with no conversion.
struct FullFrameBuffers {
  DeviceBuffer rgba, z, nx, ny, nz, steps, invalid, uncertain, splits;

  FullFrameBuffers(const DeviceContext& ctx, size_t n)
      : rgba(ctx, n * 4 * sizeof(float)),
        z(ctx, n * sizeof(float)),
        nx(ctx, n * sizeof(float)),
        ny(ctx, n * sizeof(float)),
        nz(ctx, n * sizeof(float)),
        steps(ctx, n * sizeof(uint32_t)),
        invalid(ctx, n * sizeof(uint32_t)),
        uncertain(ctx, n * sizeof(uint32_t)),
        splits(ctx, n * sizeof(uint32_t)) {}

  DeviceFrame pointers() const {
    return {rgba.ptr(),  z.ptr(),       nx.ptr(),        ny.ptr(),    nz.ptr(),
            steps.ptr(), invalid.ptr(), uncertain.ptr(), splits.ptr()};
  }

  void download(Frame& f) const {
    const size_t n = f.pixel_count();
    rgba.download(f.rgba.data(), n * 4 * sizeof(float));
    z.download(f.z.data(), n * sizeof(float));
    nx.download(f.nx.data(), n * sizeof(float));
    ny.download(f.ny.data(), n * sizeof(float));
    nz.download(f.nz.data(), n * sizeof(float));
    steps.download(f.steps.data(), n * sizeof(uint32_t));
    invalid.download(f.invalid.data(), n * sizeof(uint32_t));
    uncertain.download(f.uncertain.data(), n * sizeof(uint32_t));
    splits.download(f.splits.data(), n * sizeof(uint32_t));
  }
};

// The device memory of one frame of any set, and the kernel's one argument: DeviceFrame for
// full, one pointer for display (a uint32 a pixel, RGBA8 with R in the low byte) and depth (Z).
class FrameBuffersOnDevice {
 public:
  FrameBuffersOnDevice(const DeviceContext& ctx, size_t n, ChannelSet channels)
      : channels_(channels) {
    if (channels == ChannelSet::full) {
      full_ = std::make_unique<FullFrameBuffers>(ctx, n);
      pointers_ = full_->pointers();
    } else {
      one_ = std::make_unique<DeviceBuffer>(ctx, n * sizeof(uint32_t));
      single_ = one_->ptr();
    }
  }

  // What cuLaunchKernel's args point at: the kernel's FrameBuffers, by value.
  void* argument() { return full_ ? static_cast<void*>(&pointers_) : static_cast<void*>(&single_); }

  void download(Frame& f) {
    if (full_) return full_->download(f);
    const size_t n = f.pixel_count();
    if (channels_ == ChannelSet::depth) return one_->download(f.z.data(), n * sizeof(float));
    words_.resize(n);
    one_->download(words_.data(), n * sizeof(uint32_t));
    unpack_rgba8(words_.data(), n, f.rgba.data());
  }

 private:
  ChannelSet channels_;
  std::unique_ptr<FullFrameBuffers> full_;
  std::unique_ptr<DeviceBuffer> one_;
  DeviceFrame pointers_{};
  unsigned long long single_ = 0;
  std::vector<uint32_t> words_;  // the display set's readback, before unpacking
};

}  // namespace

CompileOptions compile_options(const CudaOptions& options, const std::string& arch) {
  CompileOptions c;
  c.arch = arch;
  c.math = options.math;
  c.libm = options.libm;
  c.min_blocks = min_blocks_for(options.occupancy_warps, options.block_x, options.block_y);
  c.line_info = options.line_info;
  c.no_cache = options.no_cache;
  c.cache_dir = options.cache_dir;
  return c;
}

int min_blocks_for(int warps, int block_x, int block_y) {
  if (warps <= 0) return 0;
  const int block_warps = warps_of_block(std::max(1, block_x * block_y));
  return (warps + block_warps - 1) / block_warps;
}

KernelOptions kernel_options(const CudaOptions& options) {
  KernelOptions k;
  k.specialize = options.specialize;
  k.precision = options.precision;
  k.channels = options.channels;
  k.block_x = options.block_x;
  k.block_y = options.block_y;
  k.count_samples_only = options.count_samples_only;
  return k;
}

std::optional<std::string> CudaPath::unavailable_reason() {
  return Driver::unavailable_reason();
}

namespace {

// The block is checked before a context is made: CUDA refuses more than 1024 threads a block.
CudaOptions checked(CudaOptions o) {
  if (!group_size_fits(o.block_x, o.block_y))
    throw Error("cuda: a thread block of " + std::to_string(o.block_x) + "x" +
                    std::to_string(o.block_y) +
                    " threads; expected WIDTHxHEIGHT, each at least 1, "
                    "at most 1024 threads",
                {}, "--cuda-block");
  if (o.occupancy_warps < 0 || o.occupancy_warps > codegen::kMaxCudaOccupancyWarps)
    throw Error("cuda: an occupancy of " + std::to_string(o.occupancy_warps) +
                    " warps an SM; expected 0 (ptxas decides) to " +
                    std::to_string(codegen::kMaxCudaOccupancyWarps),
                {}, "--cuda-occupancy");
  return o;
}

}  // namespace

CudaPath::CudaPath(CudaOptions options)
    : options_(checked(std::move(options))),
      context_(std::make_unique<DeviceContext>(options_.device)) {}

CudaPath::~CudaPath() {
  // Modules belong to the context: unload them while it is still retained and current.
  try {
    context_->make_current();
  } catch (const Error&) {  // nothing useful to do in a destructor
  }
  modules_.clear();
  timing_.reset();
}

std::string CudaPath::device() const {
  return context_->name();
}

std::string CudaPath::arch() const {
  return options_.arch.empty() ? arch_for(context_->cc_major(), context_->cc_minor())
                               : options_.arch;
}

const Module& CudaPath::module_for(const codegen::GpuProgram& program) {
  const Clock::time_point t0 = Clock::now();
  const KernelSource source = kernel_source_of(program);
  const CompileOptions copts = compile_options(options_, arch());
  // A module this path loaded before is used again without asking NVRTC or the disk, also
  // with no_cache: that option is about the disk cache, not about compiling every frame.
  const std::string key = cache_key(source, copts);
  if (auto it = modules_.find(key); it != modules_.end()) {
    last_compile_ = {
        copts.arch,     nvrtc_options(copts), key, false, true, ms_between(t0, Clock::now()),
        resources_[key]};
    return *it->second;
  }
  const CompiledKernel compiled = compile_kernel(source, copts);
  auto it = modules_.emplace(key, std::make_unique<Module>(*context_, compiled.cubin)).first;
  std::optional<KernelResources> resources = compiled.resources;
  if (resources) add_occupancy(*resources, copts.arch, options_.block_x * options_.block_y);
  resources_[key] = resources;
  last_compile_ = {
      copts.arch, compiled.options, key, compiled.from_cache, false, ms_between(t0, Clock::now()),
      resources};
  return *it->second;
}

const Module& CudaPath::prepare_launch(const Plan& plan) {
  const int width = plan.image.width, height = plan.image.height;
  if (width <= 0 || height <= 0)
    throw Error("cuda: image size " + std::to_string(width) + "x" + std::to_string(height) +
                    " has no pixels",
                {plan.scene_path, 0, 0}, "image");
  context_->make_current();
  const codegen::GpuProgram program = describe_kernel(plan, kernel_options(options_));
  const Module& module = module_for(program);

  // Under the runtime policy the scene and the parameters go to __constant__ memory: moving
  // the camera or a parameter re-uploads them and recompiles nothing. A kernel of constants
  // has them compiled in and no such symbols.
  if (program.options.specialize == codegen::Specialization::runtime) {
    const std::vector<std::byte> scene = codegen::cuda_scene_bytes(program);
    module.upload_global(kSceneSymbol, scene.data(), scene.size());
    const std::vector<std::byte> params = codegen::cuda_param_bytes(program);
    if (!params.empty()) module.upload_global(kParamsSymbol, params.data(), params.size());
    const std::vector<std::byte> rays = codegen::cuda_extra_rays_bytes(program);
    if (!rays.empty()) module.upload_global(codegen::kExtraRaysSymbol, rays.data(), rays.size());
  }
  return module;
}

RenderResult CudaPath::render(const Plan& plan, const RenderRequest& request) {
  const Module& module = prepare_launch(plan);
  const int width = plan.image.width, height = plan.image.height;
  const Driver& d = context_->driver();

  RenderResult result;
  result.frame.resize(width, height, options_.channels);
  FrameBuffersOnDevice buffers(*context_, result.frame.pixel_count(), options_.channels);
  void* args[] = {buffers.argument()};
  const CUfunction kernel = module.function(kKernelName);
  const unsigned grid_x = grid_size(width, options_.block_x);
  const unsigned grid_y = grid_size(height, options_.block_y);
  const auto launch = [&] {
    ISOTRACE_CU(d, cuLaunchKernel(kernel, grid_x, grid_y, 1, unsigned(options_.block_x),
                                  unsigned(options_.block_y), 1, 0, nullptr, args, nullptr));
  };

  // A fault inside the kernel (bad address, trap) is reported by the next synchronising
  // call; synchronising after every frame pins it to that frame and names the call.
  for (int w = 0; w < request.warmup; ++w) {
    launch();
    ISOTRACE_CU(d, cuCtxSynchronize());
  }
  timing_kernels();  // compiled (or read from the cache) before any frame is timed
  const Event start(*context_), stop(*context_);
  const int frames = request.frames > 0 ? request.frames : 1;
  result.times.gpu_ms.reserve(size_t(frames));
  result.times.wall_ms.reserve(size_t(frames));
  // The start event runs when the GPU reaches it. On an idle GPU that is at once, before the
  // host has queued the frame's launch, and the time the host takes to queue it (a few to tens
  // of microseconds, by the host's speed and scheduling) would count as the frame's. The hold
  // kernel keeps the stream busy until the event, the launch and the stop event are all
  // queued, so the pair brackets the frame alone, as a GL timestamp pair submitted with the
  // frame's commands does (docs/design.md "Frame times").
  for (int f = 0; f < frames; ++f) {
    const Clock::time_point t0 = Clock::now();
    hold_stream();
    start.record();
    launch();
    stop.record();
    const float gpu_ms = stop.elapsed_since(start);
    ISOTRACE_CU(d, cuCtxSynchronize());
    buffers.download(result.frame);
    result.times.wall_ms.push_back(ms_between(t0, Clock::now()));
    result.times.gpu_ms.push_back(double(gpu_ms));
  }

  // Back to back: the same launches between one pair of events, so that the figure holds no
  // event read per frame; the work is the frames' own (the buffers are written again).
  if (request.overheads) {
    start.record();
    for (int f = 0; f < frames; ++f) launch();
    stop.record();
    result.times.back_to_back_ms = double(stop.elapsed_since(start)) / frames;
    result.times.back_to_back_frames = frames;
    ISOTRACE_CU(d, cuCtxSynchronize());
    result.times.empty_kernel_ms = time_empty_kernel(grid_x, grid_y, frames);
  }

  result.frame.metadata = plan.options();
  result.frame.metadata["path"] = name();
  result.frame.metadata["device"] = device();
  result.frame.metadata["cuda.arch"] = last_compile_.arch;
  result.frame.metadata["cuda.math"] = std::string(codegen::name_of(options_.math));
  result.frame.metadata["cuda.libm"] = std::string(codegen::name_of(options_.libm));
  result.frame.metadata["cuda.occupancy_asked"] = std::to_string(options_.occupancy_warps);
  result.frame.metadata["precision"] = std::string(codegen::name_of(options_.precision));
  result.frame.metadata["specialize"] = std::string(codegen::name_of(options_.specialize));
  result.frame.metadata["channels"] = std::string(name_of(options_.channels));
  if (options_.count_samples_only) result.frame.metadata[kStepsKey] = kStepsOfSamples;
  result.frame.metadata["cuda.block"] =
      std::to_string(options_.block_x) + "x" + std::to_string(options_.block_y);
  result.frame.metadata["cuda.nvrtc"] = nvrtc_version();
  result.frame.metadata["cuda.driver"] = std::to_string(d.version());
  if (const auto& r = last_compile_.resources) {
    result.frame.metadata["cuda.registers"] = std::to_string(r->registers);
    result.frame.metadata["cuda.stack_bytes"] = std::to_string(r->stack_bytes);
    result.frame.metadata["cuda.spill_bytes"] = std::to_string(r->spill_store_bytes) + " stored, " +
                                                std::to_string(r->spill_load_bytes) + " loaded";
    if (r->max_warps > 0)
      result.frame.metadata["cuda.occupancy"] = std::to_string(r->active_warps) + "/" +
                                                std::to_string(r->max_warps) + " warps (" +
                                                r->limited_by + ")";
  }
  return result;
}

struct CudaPath::TimingKernels {
  std::unique_ptr<Module> module;
  CUfunction empty = nullptr, hold = nullptr;
};

const CudaPath::TimingKernels& CudaPath::timing_kernels() {
  if (!timing_) {
    KernelSource timing;
    // The hold's loop ends when the clock has moved on by `ns`, and after 2^24 reads of it
    // whatever the clock does (every GPU loop is bounded).
    timing.text = std::string("extern \"C\" __global__ void ") + kEmptyKernelName + "() {}\n" +
                  "extern \"C\" __global__ void " + kHoldKernelName +
                  "(unsigned long long ns) {\n"
                  "  unsigned long long start, now;\n"
                  "  asm volatile(\"mov.u64 %0, %%globaltimer;\" : \"=l\"(start));\n"
                  "  for (unsigned i = 0; i < (1u << 24); ++i) {\n"
                  "    asm volatile(\"mov.u64 %0, %%globaltimer;\" : \"=l\"(now));\n"
                  "    if (now - start >= ns) break;\n"
                  "  }\n"
                  "}\n";
    timing.file_name = "timing.cu";
    timing.scene_name = "(timing kernels)";
    auto kernels = std::make_unique<TimingKernels>();
    kernels->module = std::make_unique<Module>(
        *context_, compile_kernel(timing, compile_options(options_, arch())).cubin);
    kernels->empty = kernels->module->function(kEmptyKernelName);
    kernels->hold = kernels->module->function(kHoldKernelName);
    timing_ = std::move(kernels);
  }
  return *timing_;
}

void CudaPath::hold_stream() {
  const Driver& d = context_->driver();
  unsigned long long ns = kHoldNanoseconds;
  void* args[] = {&ns};
  ISOTRACE_CU(d,
              cuLaunchKernel(timing_kernels().hold, 1, 1, 1, 1, 1, 1, 0, nullptr, args, nullptr));
}

double CudaPath::time_empty_kernel(unsigned grid_x, unsigned grid_y, int frames) {
  const Driver& d = context_->driver();
  const CUfunction kernel = timing_kernels().empty;
  const Event start(*context_), stop(*context_);
  std::vector<double> ms;
  for (int f = 0; f < frames; ++f) {
    hold_stream();
    start.record();
    ISOTRACE_CU(d, cuLaunchKernel(kernel, grid_x, grid_y, 1, unsigned(options_.block_x),
                                  unsigned(options_.block_y), 1, 0, nullptr, nullptr, nullptr));
    stop.record();
    ms.push_back(double(stop.elapsed_since(start)));
  }
  ISOTRACE_CU(d, cuCtxSynchronize());
  std::nth_element(ms.begin(), ms.begin() + ptrdiff_t(ms.size() / 2), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace isotrace::cuda
