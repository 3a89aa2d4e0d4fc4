// NVRTC: generated kernel source -> CUBIN, with the on-disk module cache in front.
// Compiling needs no GPU and no driver, so CI compiles every scene's kernel on a CPU machine.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/codegen/target.h"
#include "cuda_path/kernel_resources.h"
#include "cuda_path/kernel_source.h"

namespace isotrace::cuda {

struct CompileOptions {
  std::string arch = "sm_90";  // a real architecture, so NVRTC emits a CUBIN (compute_XX: PTX only)
  // precise: --fmad=false --prec-div=true --prec-sqrt=true --ftz=false; fmad: NVRTC's default
  // (no option, so its modules keep their cache keys); fast: --use_fast_math.
  codegen::CudaMath math = codegen::CudaMath::fmad;
  // outline: -DISOTRACE_OUTLINE_LIBM, one out-of-line copy of each large elementary function
  // (common/march/core_math.h), except under fast math; inline: no option.
  codegen::CudaLibm libm = codegen::kDefaultCudaLibm;
  // -DISOTRACE_MIN_BLOCKS=N when above 0: the kernel's __launch_bounds__ asks for N resident
  // blocks an SM, so ptxas caps its registers to fit them (--cuda-occupancy, cuda_path.h).
  int min_blocks = 0;
  bool line_info = true;            // -lineinfo: source lines in profiles and sanitizer reports
  bool no_cache = false;            // neither read nor write the module cache
  std::filesystem::path cache_dir;  // empty: ModuleCache::default_directory()
};

struct CompiledKernel {
  std::vector<char> cubin;
  std::vector<std::string> options;  // exactly as passed to NVRTC
  std::string log;                   // NVRTC's log (warnings); empty on a cache hit
  std::string cache_key;
  bool from_cache = false;
  // Registers, stack and spills of the kernel entry kKernelName, from ptxas (-Xptxas=-v; kept
  // in the cache beside the CUBIN); nullopt when ptxas said nothing of it.
  std::optional<KernelResources> resources;
};

// "13.0": the NVRTC this binary runs with (part of every cache key).
std::string nvrtc_version();
// Real architectures this NVRTC can target, e.g. {75, 80, ..., 90, 100, 120}.
std::vector<int> nvrtc_supported_archs();
// "sm_90" for compute capability 9.0.
std::string arch_for(int cc_major, int cc_minor);

std::vector<std::string> nvrtc_options(const CompileOptions& options);

// The cache key: hash of source, embedded core headers, options, architecture, NVRTC version.
std::string cache_key(const KernelSource& source, const CompileOptions& options);

// Compiles (or loads from the cache) the kernel. A compile error is an isotrace::Error against
// the scene (file = the scene file, key "cuda") quoting each offending generated line;
// an unsupported architecture is an Error naming the supported ones.
CompiledKernel compile_kernel(const KernelSource& source, const CompileOptions& options);

// The kernel as PTX for the virtual architecture of options.arch (sm_90 -> compute_90), never
// cached: for tests that read what arithmetic the program does (f32 or f64 instructions).
std::string kernel_ptx(const KernelSource& source, const CompileOptions& options);

// How many times this process has called nvrtcCompileProgram: tests use it to tell a cache hit
// (or an error caught before NVRTC) from a compile.
int nvrtc_compile_count();

}  // namespace isotrace::cuda
