// CI's proof that every scene's CUDA kernel compiles: NVRTC needs no GPU, so each scene under
// scenes/ is planned, its kernel generated under both specialisation policies and compiled for
// sm_90 (the Hopper cards the poster is measured on) to a CUBIN. One test per scene and policy,
// so ctest -j spreads the compiles.
#include <gtest/gtest.h>

#include <cctype>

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

CompiledKernel compile_scene(const std::filesystem::path& file, bool fast_math,
                             codegen::Specialization specialize = codegen::kDefaultSpecialization) {
  const Plan plan = make_plan(load_scene(file.string()));
  CompileOptions options;
  options.arch = "sm_90";
  options.fast_math = fast_math;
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
    const CompiledKernel k = compile_scene(GetParam().scene, /*fast_math=*/false, GetParam().specialize);
    EXPECT_EQ(nvrtc_compile_count(), before + 1) << "NVRTC must really have run";
    EXPECT_TRUE(is_cuda_elf(k.cubin)) << k.cubin.size() << " bytes";
    EXPECT_GT(k.cubin.size(), 1000u);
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

// Fast math changes the machine code (approximate sin/cos/div/sqrt, ftz), so it is a separate
// CUBIN; the scene with sines is the one where it matters.
TEST(SceneKernels, BlobbyKernelCompilesWithFastMathToADifferentCubin) {
  try {
    const std::filesystem::path blobby = cuda_test::source_root() / "scenes/poster/blobby.toml";
    const CompiledKernel precise = compile_scene(blobby, false);
    const CompiledKernel fast = compile_scene(blobby, true);
    EXPECT_TRUE(is_cuda_elf(fast.cubin));
    EXPECT_NE(precise.cubin, fast.cubin);
    EXPECT_NE(precise.cache_key, fast.cache_key);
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
