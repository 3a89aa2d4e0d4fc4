// CI's proof that every scene's CUDA kernel compiles: NVRTC needs no GPU, so each scene under
// scenes/ is planned, its kernel generated under both specialisation policies and compiled for
// sm_90 (the Hopper cards the poster is measured on) to a CUBIN. One test per scene and policy,
// so ctest -j spreads the compiles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <regex>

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
    const CompiledKernel k =
        compile_scene(GetParam().scene, codegen::CudaMath::fmad, GetParam().specialize);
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

// --precision double on the cuda path: the poster scenes' kernels are printed in double and
// compile; "in double" is checked twice, on the text (the data and the core's instantiation are
// double; the generated code between the data and the core's adaptor has no float type, no
// float-suffixed literal, no float function) and on what NVRTC made of it (PTX whose arithmetic
// is f64, where the float kernel's is f32).
struct PtxCounts {
  int f32 = 0, f64 = 0;
};

// add/sub/mul/fma/div/sqrt/min/max/abs/neg instructions on .f32 and .f64 operands.
PtxCounts arithmetic_of(const std::string& ptx) {
  static const std::regex op(
      R"(\b(add|sub|mul|fma|div|sqrt|min|max|abs|neg)(\.[a-z]+)*\.(f32|f64)\b)");
  PtxCounts c;
  for (auto it = std::sregex_iterator(ptx.begin(), ptx.end(), op); it != std::sregex_iterator();
       ++it)
    ((*it)[3] == "f64" ? c.f64 : c.f32) += 1;
  return c;
}

// The generated part of the text: the data, the surfaces' functions and the dispatch.
std::string generated_part(const std::string& text) {
  const size_t from = text.find("// ---- Data");
  const size_t to = text.find("struct SceneSurfaces");
  EXPECT_NE(from, std::string::npos);
  EXPECT_NE(to, std::string::npos);
  if (from == std::string::npos || to == std::string::npos || to < from) return "";
  return text.substr(from, to - from);
}

class DoublePoster : public ::testing::TestWithParam<std::string> {};

TEST_P(DoublePoster, KernelIsDoubleInTextAndInPtx) {
  try {
    const Plan plan = cuda_test::plan_of("scenes/poster/" + GetParam() + ".toml");
    KernelOptions f64;
    f64.precision = codegen::Precision::f64;
    const KernelSource source = generate_kernel_source(plan, f64);
    const KernelSource single = generate_kernel_source(plan, {});
    EXPECT_EQ(source.precision, codegen::Precision::f64);
    EXPECT_NE(source.text.find("using Real = double;"), std::string::npos);
    EXPECT_NE(source.text.find("__constant__ isotrace::core::SceneData<double> sc;"),
              std::string::npos);
    EXPECT_NE(source.text.find("// Precision: double"), std::string::npos);

    const std::string generated = generated_part(source.text);
    // three-spheres is closed-form spheres only: its generated part is the data and the
    // dispatch's fallbacks.
    const bool implicit =
        std::any_of(plan.surfaces.begin(), plan.surfaces.end(),
                    [](const auto& s) { return s.surface.kind == Surface::Kind::implicit; });
    if (implicit) {
      EXPECT_NE(generated.find("double f_"), std::string::npos) << "no double f_k";
    }
    EXPECT_NE(generated.find("double surface_f(int k, Vec3d p)"), std::string::npos);
    static const std::regex float_literal(R"(\b[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?f\b)");
    static const std::regex float_call(
        R"(\b(sinf|cosf|tanf|asinf|acosf|atanf|atan2f|expf|logf|powf|sqrtf|fabsf|fminf|fmaxf|floorf)\()");
    std::smatch m;
    EXPECT_FALSE(std::regex_search(generated, m, float_literal)) << "float literal " << m.str();
    EXPECT_FALSE(std::regex_search(generated, m, float_call)) << "float function " << m.str();
    EXPECT_EQ(generated.find("float"), std::string::npos) << "a float type in the generated code";
    // The float kernel of the same scene does have them: the checks above can fail.
    EXPECT_NE(generated_part(single.text).find("float surface_f(int k, Vec3f p)"),
              std::string::npos);
    if (implicit) {
      EXPECT_TRUE(std::regex_search(generated_part(single.text), float_literal));
    }

    CompileOptions options;
    options.arch = "sm_90";
    options.no_cache = true;
    const CompiledKernel k = compile_kernel(source, options);
    EXPECT_TRUE(is_cuda_elf(k.cubin));
    EXPECT_NE(cache_key(source, options), cache_key(single, options));

    const PtxCounts d = arithmetic_of(kernel_ptx(source, options));
    const PtxCounts f = arithmetic_of(kernel_ptx(single, options));
    std::printf("%s PTX arithmetic: double kernel %d f64 / %d f32, float kernel %d f64 / %d f32\n",
                GetParam().c_str(), d.f64, d.f32, f.f64, f.f32);
    EXPECT_GT(d.f64, 100) << "the double kernel does its arithmetic in f64";
    EXPECT_LT(d.f32, d.f64 / 10) << "what stays f32 is the frame's channels, not the march";
    EXPECT_GT(f.f32, 100);
    EXPECT_LT(f.f64, f.f32 / 10);
  } catch (const Error& e) {
    FAIL() << e.format();
  }
}

INSTANTIATE_TEST_SUITE_P(Poster, DoublePoster,
                         ::testing::Values("torus", "three-spheres", "blobby"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum((unsigned char)c)) c = '_';
                           return n;
                         });

// The math modes apply to the double kernel as to the float one: precise (no FMA
// contraction) and fmad are different CUBINs. --use_fast_math approximates float division,
// square root and transcendentals and flushes float subnormals; CUDA has no fast double
// intrinsics, so for a double kernel it changes only what is still float.
TEST(DoubleKernels, MathModesApplyToTheDoubleKernel) {
  try {
    const Plan plan = cuda_test::plan_of("scenes/poster/blobby.toml");
    KernelOptions f64;
    f64.precision = codegen::Precision::f64;
    const KernelSource source = generate_kernel_source(plan, f64);
    std::vector<CompiledKernel> k;
    for (codegen::CudaMath math :
         {codegen::CudaMath::precise, codegen::CudaMath::fmad, codegen::CudaMath::fast}) {
      CompileOptions options;
      options.arch = "sm_90";
      options.math = math;
      options.no_cache = true;
      k.push_back(compile_kernel(source, options));
      EXPECT_TRUE(is_cuda_elf(k.back().cubin));
    }
    EXPECT_NE(k[0].cubin, k[1].cubin) << "precise and fmad must differ in double too";
    EXPECT_NE(k[0].cache_key, k[1].cache_key);
    EXPECT_NE(k[1].cache_key, k[2].cache_key);
    std::printf("double blobby: fast and fmad CUBINs %s\n",
                k[1].cubin == k[2].cubin ? "identical" : "differ");
  } catch (const Error& e) {
    FAIL() << e.format();
  }
}

}  // namespace
}  // namespace isotrace::cuda

namespace isotrace::cuda {
namespace {

// Each channel set (--channels; common/image/channel_set.h) is its own kernel: full writes the
// nine buffers, display one RGBA8 word a pixel with the stated rounding in the kernel, depth
// one float. NVRTC compiles each for sm_90, under fast math too (the rounding is rintf of one
// multiply, which --use_fast_math leaves exact).
class ChannelSetKernels : public ::testing::TestWithParam<ChannelSet> {};

TEST_P(ChannelSetKernels, TorusAndThreeSpheresCompileToCubinForSm90) {
  try {
    for (const char* name : {"torus", "three-spheres"}) {
      const Plan plan = make_plan(load_scene(
          (cuda_test::source_root() / "scenes/poster" / (std::string(name) + ".toml")).string()));
      KernelOptions ko;
      ko.channels = GetParam();
      const KernelSource source = generate_kernel_source(plan, ko);
      const bool display = GetParam() == ChannelSet::display;
      const bool depth = GetParam() == ChannelSet::depth;
      EXPECT_EQ(source.text.find("rintf(fminf(fmaxf(") != std::string::npos, display) << name;
      EXPECT_EQ(source.text.find("out.nx[idx]") != std::string::npos, !display && !depth) << name;
      EXPECT_EQ(source.text.find("out.z[idx] = float(px.t);") != std::string::npos, !display)
          << name;
      for (codegen::CudaMath math : {codegen::CudaMath::fmad, codegen::CudaMath::fast}) {
        CompileOptions options;
        options.arch = "sm_90";
        options.math = math;
        options.no_cache = true;
        const CompiledKernel k = compile_kernel(source, options);
        EXPECT_TRUE(is_cuda_elf(k.cubin)) << name << " " << codegen::name_of(math);
      }
    }
  } catch (const Error& e) {
    FAIL() << e.format();
  }
}

INSTANTIATE_TEST_SUITE_P(EverySet, ChannelSetKernels,
                         ::testing::Values(ChannelSet::full, ChannelSet::display,
                                           ChannelSet::depth),
                         [](const auto& info) { return std::string(name_of(info.param)); });

}  // namespace
}  // namespace isotrace::cuda
