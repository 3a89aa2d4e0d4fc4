// CI's proof that every scene's CUDA kernel compiles: NVRTC needs no GPU, so each scene under
// scenes/ is planned, its kernel generated under both specialisation policies and compiled for
// sm_90 (the Hopper cards the poster is measured on) to a CUBIN. One test per scene and policy,
// so ctest -j spreads the compiles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "common/error.h"
#include "common/march/method_names.h"
#include "cuda_path/kernel_source.h"
#include "cuda_path/nvrtc_compiler.h"
#include "cuda_test_support.h"

namespace isotrace::cuda {
namespace {

using cuda_test::scene_files;

// A CUBIN is an ELF image for the NVIDIA CUDA machine type (EM_CUDA = 190).
bool is_cuda_elf(const std::vector<char>& bytes) {
  if (bytes.size() < 20) return false;
  if (bytes[0] != 0x7f || bytes[1] != 'E' || bytes[2] != 'L' || bytes[3] != 'F') return false;
  const int machine = int((unsigned char)bytes[18]) | int((unsigned char)bytes[19]) << 8;
  return machine == 190;
}

CompiledKernel compile_scene(const std::filesystem::path& file, codegen::CudaMath math,
                             codegen::Specialization specialize = codegen::kDefaultSpecialization) {
  const Plan plan = make_plan(load_scene(file.string()));
  CompileOptions options;
  options.arch = "sm_90";
  options.math = math;
  options.no_cache = true;  // this test is about NVRTC compiling, not about the cache
  return compile_kernel(generate_kernel_source(plan, {specialize, false}), options);
}

struct Case {
  std::filesystem::path scene;
  codegen::Specialization specialize;
};

class EveryScene : public ::testing::TestWithParam<Case> {};

TEST_P(EveryScene, KernelCompilesToCubinForSm90) {
  try {
    const int before = nvrtc_compile_count();
    const CompiledKernel k = compile_scene(GetParam().scene, codegen::CudaMath::fmad, GetParam().specialize);
    EXPECT_EQ(nvrtc_compile_count(), before + 1) << "NVRTC must really have run";
    EXPECT_TRUE(is_cuda_elf(k.cubin)) << k.cubin.size() << " bytes";
    EXPECT_GT(k.cubin.size(), 1000u);
    // ptxas's report of the kernel, which the bench keeps with every cuda row: registers
    // within the architecture's 255, and an occupancy for the 8 x 8 block on sm_90.
    ASSERT_TRUE(k.resources) << "no ptxas report in NVRTC's log:\n" << k.log;
    KernelResources r = *k.resources;
    EXPECT_GT(r.registers, 0);
    EXPECT_LE(r.registers, 255);
    EXPECT_GE(r.spill_store_bytes, 0);
    ASSERT_TRUE(add_occupancy(r, "sm_90", kBlockWidth * kBlockHeight));
    EXPECT_GT(r.active_warps, 0);
    EXPECT_LE(r.active_warps, 64);
    std::printf("%s: %d registers, %d bytes stack, %d/%d bytes spilled, %d/64 warps (%s)\n",
                GetParam().scene.filename().c_str(), r.registers, r.stack_bytes,
                r.spill_store_bytes, r.spill_load_bytes, r.active_warps, r.limited_by.c_str());
  } catch (const Error& e) {
    FAIL() << e.format();
  }
}

std::string test_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.scene.parent_path().filename().string() + "_" +
                     info.param.scene.stem().string() + "_" +
                     std::string(codegen::name_of(info.param.specialize));
  for (char& c : name)
    if (!std::isalnum((unsigned char)c)) c = '_';
  return name;
}

std::vector<Case> every_scene_and_policy() {
  std::vector<Case> cases;
  for (const auto& file : scene_files())
    for (codegen::Specialization s :
         {codegen::Specialization::runtime, codegen::Specialization::constants})
      cases.push_back({file, s});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Scenes, EveryScene, ::testing::ValuesIn(every_scene_and_policy()),
                         test_name);

TEST(SceneKernels, SceneListIsNotEmpty) {
  EXPECT_GE(scene_files().size(), 4u);
}

// The three math modes (--cuda-math) are three CUBINs: precise contracts no FMA and keeps IEEE
// division and square root, fmad is NVRTC's default (no option: its modules keep the cache
// keys they had), fast approximates sin/cos/div/sqrt and flushes to zero. The scene with sines
// is the one where it matters most.
TEST(SceneKernels, BlobbyKernelCompilesInEachMathModeToADifferentCubin) {
  try {
    const std::filesystem::path blobby = cuda_test::source_root() / "scenes/poster/blobby.toml";
    const CompiledKernel precise = compile_scene(blobby, codegen::CudaMath::precise);
    const CompiledKernel fmad = compile_scene(blobby, codegen::CudaMath::fmad);
    const CompiledKernel fast = compile_scene(blobby, codegen::CudaMath::fast);
    for (const CompiledKernel* k : {&precise, &fmad, &fast}) EXPECT_TRUE(is_cuda_elf(k->cubin));
    EXPECT_NE(precise.cubin, fmad.cubin);
    EXPECT_NE(fmad.cubin, fast.cubin);
    EXPECT_NE(precise.cubin, fast.cubin);
    auto has = [](const CompiledKernel& k, const std::string& option) {
      return std::find(k.options.begin(), k.options.end(), option) != k.options.end();
    };
    EXPECT_TRUE(has(precise, "--fmad=false"));
    EXPECT_TRUE(has(precise, "--prec-div=true"));
    EXPECT_TRUE(has(precise, "--prec-sqrt=true"));
    EXPECT_FALSE(has(fmad, "--fmad=false"));
    EXPECT_FALSE(has(fmad, "--use_fast_math"));
    EXPECT_TRUE(has(fast, "--use_fast_math"));
  } catch (const Error& e) {
    FAIL() << e.format();
  }
}

// Every refiner compiles, under the sign test (a newton kernel carries the surfaces' f_dfdt
// though its test reads f alone: the dispatch and the adaptor must both be there) and the
// Taylor test, whose samples carry the slope as well.
TEST(SceneKernels, EveryRefinerCompilesUnderTheSignAndTheTaylorTests) {
  Scene scene = load_scene((cuda_test::source_root() / "scenes/poster/torus.toml").string());
  for (IntervalTest test : {IntervalTest::sign, IntervalTest::taylor}) {
    for (const std::string& name : refiner_names()) {
      scene.march.test = test;
      scene.march.refine = *parse_refiner(name);
      CompileOptions options;
      options.arch = "sm_90";
      options.no_cache = true;
      try {
        const Plan plan = make_plan(scene);
        const CompiledKernel k = compile_kernel(generate_kernel_source(plan, {}), options);
        EXPECT_TRUE(is_cuda_elf(k.cubin)) << name;
      } catch (const Error& e) {
        FAIL() << name_of(test) << " + " << name << ": " << e.format();
      }
    }
  }
}

}  // namespace
}  // namespace isotrace::cuda
