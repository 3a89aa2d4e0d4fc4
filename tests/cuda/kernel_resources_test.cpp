// ptxas's report read from NVRTC's log, and the occupancy its registers allow, against a log as
// ptxas writes it and against occupancies worked out by hand for sm_90 (64K registers per SM,
// granted per warp in units of 256; at most 64 warps and 32 blocks per SM).
#include <gtest/gtest.h>

#include "cuda_path/kernel_resources.h"

namespace isotrace::cuda {
namespace {

const char* const kLog =
    "ptxas info    : 24 bytes gmem\n"
    "ptxas info    : Compiling entry function 'other' for 'sm_90'\n"
    "ptxas info    : Function properties for other\n"
    "ptxas         .     0 bytes stack frame, 0 bytes spill stores, 0 bytes spill loads\n"
    "ptxas info    : Used 12 registers, used 0 barriers\n"
    "ptxas info    : Compiling entry function 'isotrace_render' for 'sm_90'\n"
    "ptxas info    : Function properties for isotrace_render\n"
    "ptxas         .     96 bytes stack frame, 32 bytes spill stores, 28 bytes spill loads\n"
    "ptxas info    : Used 80 registers, used 0 barriers, 96 bytes cumulative stack size\n"
    "ptxas info    : Compile time = 131.289 ms\n";

TEST(KernelResources, TheNamedEntryFunctionsLinesAreRead) {
  const auto r = parse_ptxas_log(kLog, "isotrace_render");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->registers, 80);
  EXPECT_EQ(r->stack_bytes, 96);
  EXPECT_EQ(r->spill_store_bytes, 32);
  EXPECT_EQ(r->spill_load_bytes, 28);
  EXPECT_EQ(parse_ptxas_log(kLog, "other")->registers, 12);
  EXPECT_FALSE(parse_ptxas_log(kLog, "missing"));
  EXPECT_FALSE(parse_ptxas_log("", "isotrace_render"));
}

// With --cuda-libm outline the module holds functions the kernel calls; ptxas reports each after
// the entry (as NVRTC 13.0 printed for torus). Their frames are their own: the kernel keeps its
// 96 bytes; their spills happen while the kernel runs, so they count as its.
TEST(KernelResources, CalledFunctionsAddTheirSpillsButNotTheirFrames) {
  const std::string log =
      "ptxas info    : 0 bytes gmem\n"
      "ptxas info    : Compiling entry function 'isotrace_render' for 'sm_90'\n"
      "ptxas info    : Function properties for isotrace_render\n"
      "ptxas         .     96 bytes stack frame, 4 bytes spill stores, 4 bytes spill loads\n"
      "ptxas info    : Used 60 registers, used 0 barriers, 96 bytes cumulative stack size\n"
      "ptxas info    : Compile time = 56.571 ms\n"
      "ptxas info    : Function properties for _ZN8isotrace4core8core_powEff\n"
      "ptxas         .     0 bytes stack frame, 8 bytes spill stores, 12 bytes spill loads\n"
      "ptxas info    : Function properties for _ZN8isotrace4core8core_sinEf\n"
      "ptxas         .     40 bytes stack frame, 0 bytes spill stores, 0 bytes spill loads\n";
  const auto r = parse_ptxas_log(log, "isotrace_render");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->registers, 60);
  EXPECT_EQ(r->stack_bytes, 96);
  EXPECT_EQ(r->spill_store_bytes, 12);
  EXPECT_EQ(r->spill_load_bytes, 16);
  // Two entries: a function after them is not known to be the kernel's, and is left out.
  const auto two = parse_ptxas_log(
      std::string(kLog) +
          "ptxas info    : Function properties for f\n"
          "ptxas         .     0 bytes stack frame, 8 bytes spill stores, 8 bytes spill loads\n",
      "isotrace_render");
  ASSERT_TRUE(two);
  EXPECT_EQ(two->spill_store_bytes, 32);
  EXPECT_EQ(two->stack_bytes, 96);
}

TEST(KernelResources, OccupancyOfAnEightByEightBlockOnSm90MatchesTheHandCount) {
  // 80 registers: 2560 a warp, 5120 a block of two warps, 65536 / 5120 = 12 blocks: 24 warps
  // (what the generated kernels of 80 registers ran at).
  KernelResources r;
  r.registers = 80;
  ASSERT_TRUE(add_occupancy(r, "sm_90", 64));
  EXPECT_EQ(r.active_warps, 24);
  EXPECT_EQ(r.max_warps, 64);
  EXPECT_EQ(r.limited_by, "registers");
  // 45 registers: 1440 rounded up to 1536 a warp, 3072 a block, 21 blocks: 42 warps.
  r.registers = 45;
  ASSERT_TRUE(add_occupancy(r, "sm_90", 64));
  EXPECT_EQ(r.active_warps, 42);
  // 32 registers: 1024 a warp, 32 blocks by registers and by threads alike: the blocks cap
  // (32 a SM) and the warps cap (64) meet at 64 warps.
  r.registers = 32;
  ASSERT_TRUE(add_occupancy(r, "sm_90", 64));
  EXPECT_EQ(r.active_warps, 64);
  EXPECT_FALSE(add_occupancy(r, "sm_42", 64));
}

}  // namespace
}  // namespace isotrace::cuda
