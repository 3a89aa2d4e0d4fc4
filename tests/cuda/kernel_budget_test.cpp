// The register budget of the poster and heavy scenes' CUDA kernels for sm_90, in every math mode
// (a generated kernel of 80 registers runs 24 of 64 warps per SM). NVRTC compiles each
// kernel to a CUBIN with -Xptxas=-v, which needs no GPU and no driver, and ptxas's report is read
// as the bench reads it (kernel_resources.h). Each case prints one row of the table in
// docs/design.md "Kernel specialisation"; the poster scenes must stay within the stated bound
// with nothing spilled. One test per scene and mode, so ctest -j spreads the compiles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>
#include <ostream>
#include <string>

#include "common/error.h"
#include "cuda_path/cuda_path.h"
#include "cuda_path/kernel_source.h"
#include "cuda_path/nvrtc_compiler.h"
#include "cuda_test_support.h"

namespace isotrace::cuda {
namespace {

// The bound for the poster scenes under the default policy: at most 64 registers keeps 8 x 8
// blocks at 32 of 64 warps per SM or more (80, as generated kernels once had, allowed 24).
// Measured with NVRTC 13.0: torus 61 / 60 / 54 (precise / fmad / fast), blobby 48 / 48 / 56,
// three-spheres 38 / 38 / 32 (docs/results/2026-12-15-sm90-kernel-specialisation.md).
constexpr int kPosterRegisterBound = 64;
// Nothing spilled, except blobby in precise and fmad (at most 16 bytes stored, counting the
// out-of-line functions', since the programs' order keeps few values live,
// common/expr/schedule.cpp; 68 and 64 before): the stack beyond the split stack's 96 bytes
// appears only in kernels with precise sin and cos, whose argument reduction keeps a local array
// for its slow path, and the spills come with it. A ceiling there, so that more fails.
constexpr int kBlobbyPreciseSpillCeiling = 24;
// blobby-75's f_dfdt and gradient read each of its 75 exponentials twice; in the graph's order
// every one stayed live across the rest of f and ptxas used all 255 registers (8 of 64 warps) in
// precise and fmad. Scheduled: 168 (12 warps), held here so that the order cannot quietly regress.
constexpr int kBlobby75PreciseRegisterCeiling = 176;

struct Case {
  std::string scene;  // relative to the source root
  codegen::CudaMath math;
  bool poster;
};

// gtest prints a case by its name, not its bytes.
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scene << " " << codegen::name_of(c.math);
}

// NVRTC's options for sm_90 in `math` and `libm`, never from or into the module cache.
CompileOptions sm90_options(codegen::CudaMath math,
                            codegen::CudaLibm libm = codegen::kDefaultCudaLibm) {
  CompileOptions options;
  options.arch = "sm_90";
  options.math = math;
  options.libm = libm;
  options.no_cache = true;
  return options;
}

// The scene's kernel compiled for sm_90 in `math` for `kernel`'s block, with ptxas's report and
// the occupancy of that block; nullopt, with the reason in `why`, when ptxas said nothing.
std::optional<KernelResources> resources_on_sm90(const std::string& scene, codegen::CudaMath math,
                                                 const KernelOptions& kernel, std::string& why) {
  const CompiledKernel k =
      compile_kernel(generate_kernel_source(cuda_test::plan_of(scene), kernel), sm90_options(math));
  std::optional<KernelResources> r = k.resources;
  if (!r) {
    why = "no ptxas report in NVRTC's log:\n" + k.log;
  } else if (!add_occupancy(*r, "sm_90", kernel.block_x * kernel.block_y)) {
    why = "no occupancy for sm_90";
    r.reset();
  }
  return r;
}

class KernelBudget : public ::testing::TestWithParam<Case> {};

TEST_P(KernelBudget, RegistersAndSpillsForSm90) {
  const Case& c = GetParam();
  try {
    std::string why;
    const std::optional<KernelResources> resources = resources_on_sm90(c.scene, c.math, {}, why);
    ASSERT_TRUE(resources) << why;
    const KernelResources& r = *resources;
    std::printf(
        "budget | %-28s | %-7s | %3d registers | %4d bytes stack | %d/%d bytes spilled | "
        "%2d/%d warps (%s)\n",
        c.scene.c_str(), std::string(codegen::name_of(c.math)).c_str(), r.registers, r.stack_bytes,
        r.spill_store_bytes, r.spill_load_bytes, r.active_warps, r.max_warps, r.limited_by.c_str());
    if (c.scene.find("blobby-75") != std::string::npos && c.math != codegen::CudaMath::fast) {
      EXPECT_LE(r.registers, kBlobby75PreciseRegisterCeiling);
    }
    if (!c.poster) return;  // the other heavy scenes are measured, not bounded
    EXPECT_LE(r.registers, kPosterRegisterBound);
    const bool trig_slow_path =
        c.scene.find("blobby") != std::string::npos && c.math != codegen::CudaMath::fast;
    const int spill_ceiling = trig_slow_path ? kBlobbyPreciseSpillCeiling : 0;
    EXPECT_LE(r.spill_store_bytes, spill_ceiling);
    EXPECT_LE(r.spill_load_bytes, spill_ceiling);
  } catch (const Error& e) {
    FAIL() << e.format();
  }
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* math : {"precise", "fmad", "fast"}) {
    const codegen::CudaMath m = *codegen::parse_cuda_math(math);
    for (const char* s : {"three-spheres", "torus", "blobby"})
      out.push_back({std::string("scenes/poster/") + s + ".toml", m, true});
    for (const char* s : {"blobby-75", "chmutov-50", "ripples-8"})
      out.push_back({std::string("scenes/heavy/") + s + ".toml", m, false});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Scenes, KernelBudget, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string n = info.param.scene.substr(info.param.scene.rfind('/') + 1);
                           n = n.substr(0, n.find('.')) + "_" +
                               std::string(codegen::name_of(info.param.math));
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// --cuda-block reaches the compiled kernel: __launch_bounds__ is the block's thread count, so
// ptxas keeps every thread of a block within one SM's 65 536 registers. blobby-75 holds 255
// registers at 8 x 8; at 32 x 32 (1024 threads) it must fit 64, and spills what does not fit:
// the price of a large block for a heavy kernel, printed for docs/design.md.
struct BlockCase {
  std::string scene;
  int block_x, block_y;
};

void PrintTo(const BlockCase& c, std::ostream* os) {
  *os << c.scene << " " << c.block_x << "x" << c.block_y;
}

class KernelBudgetPerBlock : public ::testing::TestWithParam<BlockCase> {};

TEST_P(KernelBudgetPerBlock, TheBlockBoundsTheRegistersOfEveryThread) {
  const BlockCase& c = GetParam();
  try {
    KernelOptions kernel;
    kernel.block_x = c.block_x;
    kernel.block_y = c.block_y;
    std::string why;
    const std::optional<KernelResources> resources =
        resources_on_sm90(c.scene, CompileOptions{}.math, kernel, why);
    ASSERT_TRUE(resources) << why;
    const KernelResources& r = *resources;
    const int threads = c.block_x * c.block_y;
    std::printf(
        "budget per block | %-28s | %2dx%-2d | %3d registers | %d/%d bytes spilled | "
        "%2d/%d warps (%s)\n",
        c.scene.c_str(), c.block_x, c.block_y, r.registers, r.spill_store_bytes, r.spill_load_bytes,
        r.active_warps, r.max_warps, r.limited_by.c_str());
    EXPECT_LE(r.registers * threads, 65536) << "the block does not fit an SM's registers";
    EXPECT_GE(r.active_warps, threads / 32) << "not one block an SM";
  } catch (const Error& e) {
    FAIL() << e.format();
  }
}

INSTANTIATE_TEST_SUITE_P(Blocks, KernelBudgetPerBlock,
                         ::testing::Values(BlockCase{"scenes/poster/torus.toml", 16, 16},
                                           BlockCase{"scenes/poster/torus.toml", 32, 32},
                                           BlockCase{"scenes/heavy/blobby-75.toml", 16, 16},
                                           BlockCase{"scenes/heavy/blobby-75.toml", 32, 32}),
                         [](const ::testing::TestParamInfo<BlockCase>& info) {
                           std::string n = info.param.scene.substr(info.param.scene.rfind('/') + 1);
                           n = n.substr(0, n.find('.')) + "_" + std::to_string(info.param.block_x) +
                               "x" + std::to_string(info.param.block_y);
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// --cuda-libm outline: one out-of-line copy of each large precise function instead of one a call
// site (common/march/core_math.h). blobby's programs call sinf, cosf and sincosf 9 times and its
// range arithmetic more; inlined, each call brings Payne-Hanek's argument reduction, and the
// CUBIN is 2.4x larger (measured: 374 against 153 KB at fmad, its .text 97 against 39 KB). Under
// fast math the option does nothing: the functions are SFU instructions, and NVRTC gets the same
// options.
TEST(KernelLibm, OutlineKeepsOneCopyOfEachPreciseFunctionAndFastMathIgnoresIt) {
  try {
    const KernelSource source =
        generate_kernel_source(cuda_test::plan_of("scenes/poster/blobby.toml"), {});
    for (const codegen::CudaMath math :
         {codegen::CudaMath::precise, codegen::CudaMath::fmad, codegen::CudaMath::fast}) {
      const CompiledKernel inlined =
          compile_kernel(source, sm90_options(math, codegen::CudaLibm::inline_calls));
      const CompiledKernel outlined =
          compile_kernel(source, sm90_options(math, codegen::CudaLibm::outline));
      const auto defines = [](const CompiledKernel& k) {
        for (const std::string& o : k.options)
          if (o == "-DISOTRACE_OUTLINE_LIBM") return true;
        return false;
      };
      std::printf("libm | blobby | %-7s | CUBIN %zu bytes inline, %zu outline\n",
                  std::string(codegen::name_of(math)).c_str(), inlined.cubin.size(),
                  outlined.cubin.size());
      EXPECT_FALSE(defines(inlined));
      if (math == codegen::CudaMath::fast) {
        EXPECT_FALSE(defines(outlined));
        EXPECT_EQ(outlined.cubin, inlined.cubin);
      } else {
        EXPECT_TRUE(defines(outlined));
        EXPECT_LT(double(outlined.cubin.size()), 0.6 * double(inlined.cubin.size()));
        ASSERT_TRUE(outlined.resources && inlined.resources);
        // The spills of the called copies count as the kernel's (kernel_resources.h): no more
        // than inline's (16 bytes stored either way at fmad, NVRTC 13).
        EXPECT_LE(outlined.resources->spill_store_bytes, inlined.resources->spill_store_bytes);
      }
    }
  } catch (const Error& e) {
    FAIL() << e.format();
  }
}

// The small functions stay inline under outline: blobby-75's programs call only expf (75 an
// evaluation), whose call would cost more than its body, so its kernel stays the inline one but
// for the shading's one powf (measured: CUBIN 1 500 208 bytes inline, 1 500 848 outline; with
// expf called out of line too it was 1 029 040, and 1.4x slower on an H100).
TEST(KernelLibm, OutlineLeavesExpInline) {
  try {
    const KernelSource source =
        generate_kernel_source(cuda_test::plan_of("scenes/heavy/blobby-75.toml"), {});
    const codegen::CudaMath fmad = codegen::CudaMath::fmad;
    const CompiledKernel inlined =
        compile_kernel(source, sm90_options(fmad, codegen::CudaLibm::inline_calls));
    const CompiledKernel outlined =
        compile_kernel(source, sm90_options(fmad, codegen::CudaLibm::outline));
    EXPECT_NE(outlined.options, inlined.options);
    const double ratio = double(outlined.cubin.size()) / double(inlined.cubin.size());
    EXPECT_GT(ratio, 0.98) << "the exponentials were called out of line";
    EXPECT_LT(ratio, 1.02);
  } catch (const Error& e) {
    FAIL() << e.format();
  }
}

// --cuda-occupancy: the warps an SM should hold become __launch_bounds__'s minimum of resident
// blocks (min_blocks_for), and ptxas caps the registers to fit them, spilling what does not fit.
// torus at fmad keeps 60 registers (32 of 64 warps); asked for 48 warps, the 8 x 8 block's 2
// warps make 24 blocks, 40 registers, 50 warps. (blobby-75,
// docs/results/2026-12-24-sm90-codegen-registers.md: 168 -> 128 registers for 16 warps, 80 for 24,
// with 100 and 494 bytes spilled.)
TEST(KernelOccupancy, TheWarpsAskedForCapTheRegisters) {
  EXPECT_EQ(min_blocks_for(0, 8, 8), 0);
  EXPECT_EQ(min_blocks_for(48, 8, 8), 24);
  EXPECT_EQ(min_blocks_for(17, 8, 8), 9) << "rounded up to whole blocks";
  EXPECT_EQ(min_blocks_for(3, 4, 4), 3) << "a block of 16 threads is one warp";
  EXPECT_EQ(min_blocks_for(64, 16, 16), 8);
  try {
    const KernelSource source =
        generate_kernel_source(cuda_test::plan_of("scenes/poster/torus.toml"), {});
    CompileOptions asked = sm90_options(codegen::CudaMath::fmad);
    asked.min_blocks = min_blocks_for(48, kBlockWidth, kBlockHeight);
    const CompiledKernel k = compile_kernel(source, asked);
    EXPECT_NE(std::find(k.options.begin(), k.options.end(), "-DISOTRACE_MIN_BLOCKS=24"),
              k.options.end());
    ASSERT_TRUE(k.resources) << k.log;
    KernelResources r = *k.resources;
    ASSERT_TRUE(add_occupancy(r, "sm_90", kBlockWidth * kBlockHeight));
    std::printf(
        "occupancy | torus | fmad | 48 warps asked | %d registers | %d/%d bytes spilled | "
        "%d/%d warps\n",
        r.registers, r.spill_store_bytes, r.spill_load_bytes, r.active_warps, r.max_warps);
    EXPECT_LE(r.registers, 65536 / (24 * kBlockWidth * kBlockHeight));
    EXPECT_GE(r.active_warps, 48);
    EXPECT_NE(cache_key(source, asked), cache_key(source, sm90_options(codegen::CudaMath::fmad)));
  } catch (const Error& e) {
    FAIL() << e.format();
  }
}

// ptxas ignores a minimum of blocks an SM cannot hold (sm_90: 32 blocks, 2048 threads) with a
// warning; the path refuses it instead, naming the option, so that no run reports an occupancy
// it never asked ptxas for in vain.
TEST(KernelOccupancy, MoreBlocksThanAnSmHoldsIsRefused) {
  KernelOptions one_warp;
  one_warp.block_x = 8;
  one_warp.block_y = 4;
  const KernelSource source =
      generate_kernel_source(cuda_test::plan_of("scenes/poster/three-spheres.toml"), one_warp);
  CompileOptions asked = sm90_options(codegen::CudaMath::fmad);
  asked.min_blocks = min_blocks_for(64, one_warp.block_x, one_warp.block_y);  // 64 blocks
  try {
    compile_kernel(source, asked);
    FAIL() << "64 resident blocks of one warp compiled for sm_90";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "--cuda-occupancy") << e.format();
    EXPECT_NE(e.format().find("64 resident blocks"), std::string::npos) << e.format();
    EXPECT_NE(e.format().find("minnctapersm"), std::string::npos) << e.format();
  }
}

}  // namespace
}  // namespace isotrace::cuda
