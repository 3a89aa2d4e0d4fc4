// What ptxas gave a kernel: registers per thread, stack frame and spills, read from NVRTC's
// log (the path compiles with -Xptxas=-v), and the occupancy those registers allow for the
// kernel's block on its architecture. Why it matters: a generated kernel of 80 registers runs
// 24 of 64 warps per SM, where 56 registers would allow 32.
#pragma once

#include <optional>
#include <string>

namespace isotrace::cuda {

struct KernelResources {
  int registers = 0;    // per thread
  int stack_bytes = 0;  // the kernel's own stack frame (the split stack, spills, arrays)
  // Spilled bytes of the kernel and of the functions it calls (--cuda-libm outline's copies).
  int spill_store_bytes = 0;
  int spill_load_bytes = 0;
  // Warps a multiprocessor keeps resident for a block of `block_threads`, limited by
  // registers, threads and blocks per SM; max_warps is the architecture's limit.
  int active_warps = 0;
  int max_warps = 0;
  std::string limited_by;  // "registers", "threads" or "blocks"
};

// The ptxas lines of `log` for entry function `kernel`: "Used N registers", "N bytes stack
// frame, N bytes spill stores, N bytes spill loads"; nullopt when the log has none (a cached
// module compiled before this was kept, or NVRTC without ptxas output).
std::optional<KernelResources> parse_ptxas_log(const std::string& log, const std::string& kernel);

// The warps a block of `block_threads` threads takes (32 threads a warp, the last one partly
// filled).
inline int warps_of_block(int block_threads) {
  return (block_threads + 31) / 32;
}

// Fills active_warps, max_warps and limited_by for `arch` ("sm_90") and a block of
// `block_threads`; false when the architecture is not in the table (kernel_resources.cpp).
bool add_occupancy(KernelResources& r, const std::string& arch, int block_threads);

}  // namespace isotrace::cuda
