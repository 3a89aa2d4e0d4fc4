// On a GPU: the cuda path renders the poster scenes as the cpu path does (the same marching
// core, float arithmetic on both sides), with and without fast math, under both specialisation
// policies. Skips where there is no CUDA driver or device, saying why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <utility>

#include "common/cpu/cpu_path.h"
#include "common/scene/scene_loader.h"
#include "cuda_path/cuda_path.h"
#include "cuda_path/nvrtc_compiler.h"
#include "cuda_test_support.h"

namespace isotrace::cuda {
namespace {

#define ISOTRACE_SKIP_WITHOUT_GPU()                                                            \
  do {                                                                                         \
    if (auto why = CudaPath::unavailable_reason()) GTEST_SKIP() << "no CUDA driver: " << *why; \
  } while (0)

Plan poster_plan(const std::string& name, int width, int height) {
  Scene scene = load_scene((cuda_test::source_root() / "scenes/poster" / name).string());
  scene.image = {width, height};
  return make_plan(scene);
}

Frame cpu_frame(const Plan& plan) {
  CpuRenderOptions options;
  return CpuPath(options).render(plan, {}).frame;
}

struct Agreement {
  size_t pixels = 0, mismatched_hits = 0, both_hit = 0;
  double median_dz = 0.0, max_dz = 0.0, median_dn = 0.0;
  double mismatch_fraction() const { return pixels ? double(mismatched_hits) / double(pixels) : 0; }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

Agreement compare(const Frame& a, const Frame& b) {
  Agreement out;
  out.pixels = a.pixel_count();
  std::vector<double> dz, dn;
  for (size_t k = 0; k < a.pixel_count(); ++k) {
    if (a.hit(k) != b.hit(k)) ++out.mismatched_hits;
    if (!a.hit(k) || !b.hit(k)) continue;
    ++out.both_hit;
    const double d = std::abs(double(a.z[k]) - double(b.z[k]));
    dz.push_back(d);
    out.max_dz = std::max(out.max_dz, d);
    dn.push_back(std::sqrt(std::pow(a.nx[k] - b.nx[k], 2) + std::pow(a.ny[k] - b.ny[k], 2) +
                           std::pow(a.nz[k] - b.nz[k], 2)));
  }
  out.median_dz = median(dz);
  out.median_dn = median(dn);
  return out;
}

struct Case {
  std::string scene;
  codegen::CudaMath math;
  codegen::Specialization policy;
};

// How CTest and gtest name a case (otherwise they print its bytes).
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scene << " math " << codegen::name_of(c.math) << " " << codegen::name_of(c.policy);
}

class CudaVsCpu : public ::testing::TestWithParam<Case> {};

TEST_P(CudaVsCpu, HitMaskAndDepthAgreeAt320x180) {
  ISOTRACE_SKIP_WITHOUT_GPU();
  const Plan plan = poster_plan(GetParam().scene, 320, 180);
  const Frame cpu = cpu_frame(plan);
  CudaOptions options;
  options.math = GetParam().math;
  options.specialize = GetParam().policy;
  CudaPath cuda(options);
  const RenderResult gpu = cuda.render(plan, RenderRequest{1, 3});
  EXPECT_EQ(gpu.frame.metadata.at("specialize"), codegen::name_of(GetParam().policy));
  ASSERT_EQ(gpu.frame.width, 320);
  ASSERT_EQ(gpu.frame.height, 180);
  ASSERT_EQ(gpu.times.gpu_ms.size(), 3u);

  const Agreement agree = compare(cpu, gpu.frame);
  std::printf(
      "%s math %s %s on %s: hit mismatches %zu of %zu (%.4f %%), both hit %zu, "
      "median |dZ| %.3g, max |dZ| %.3g, median |dN| %.3g, gpu %.3f ms\n",
      GetParam().scene.c_str(), std::string(codegen::name_of(GetParam().math)).c_str(),
      std::string(codegen::name_of(GetParam().policy)).c_str(), cuda.device().c_str(),
      agree.mismatched_hits, agree.pixels, 100.0 * agree.mismatch_fraction(), agree.both_hit,
      agree.median_dz, agree.max_dz, agree.median_dn, gpu.times.gpu_ms.back());
  RecordProperty("hit_mismatch_percent", std::to_string(100.0 * agree.mismatch_fraction()));
  RecordProperty("median_abs_dz", std::to_string(agree.median_dz));
  EXPECT_GT(agree.both_hit, agree.pixels / 20) << "the scene should fill part of the frame";
  EXPECT_LE(agree.mismatch_fraction(), 0.001);
  EXPECT_LE(agree.median_dz, 1e-4);
  EXPECT_LE(agree.median_dn, 1e-2);
  for (double ms : gpu.times.gpu_ms) EXPECT_GT(ms, 0.0);
  for (size_t f = 0; f < gpu.times.gpu_ms.size(); ++f)
    EXPECT_GE(gpu.times.wall_ms[f], gpu.times.gpu_ms[f]) << "wall time includes the kernel";
}

std::vector<Case> poster_cases() {
  std::vector<Case> cases;
  for (const char* scene : {"torus.toml", "blobby.toml", "three-spheres.toml"})
    for (codegen::CudaMath math :
         {codegen::CudaMath::precise, codegen::CudaMath::fmad, codegen::CudaMath::fast})
      for (codegen::Specialization policy :
           {codegen::Specialization::runtime, codegen::Specialization::constants})
        cases.push_back({scene, math, policy});
  return cases;
}

// The secondary-ray example scenes (the mirror torus with 4 samples per pixel): the hit
// mask and depth as above, and the colour within 40 dB PSNR, the limit the poster scenes'
// colour is held to on the NVIDIA GLSL paths (tests/glsl/glsl_agreement.h).
class CudaExtraRaysVsCpu : public ::testing::TestWithParam<Case> {};

TEST_P(CudaExtraRaysVsCpu, HitMaskDepthAndColourAgreeAt320x180) {
  ISOTRACE_SKIP_WITHOUT_GPU();
  Scene scene =
      load_scene((cuda_test::source_root() / "scenes/examples" / GetParam().scene).string());
  scene.image.width = 320;
  scene.image.height = 180;
  const Plan plan = make_plan(scene);
  const Frame cpu = cpu_frame(plan);
  CudaOptions options;
  options.math = GetParam().math;
  options.specialize = GetParam().policy;
  CudaPath cuda(options);
  const Frame gpu = cuda.render(plan, RenderRequest{1, 1}).frame;
  const Agreement agree = compare(cpu, gpu);
  double squared = 0;
  for (size_t k = 0; k < cpu.pixel_count(); ++k)
    for (int c = 0; c < 3; ++c) {
      const double d = std::clamp(double(cpu.rgba[4 * k + c]), 0.0, 1.0) -
                       std::clamp(double(gpu.rgba[4 * k + c]), 0.0, 1.0);
      squared += d * d;
    }
  const double mse = squared / double(3 * cpu.pixel_count());
  const double psnr = mse > 0 ? 10.0 * std::log10(1.0 / mse) : INFINITY;
  std::printf("%s math %s %s on %s: hit mismatches %zu of %zu, median |dZ| %.3g, PSNR %.2f dB\n",
              GetParam().scene.c_str(), std::string(codegen::name_of(GetParam().math)).c_str(),
              std::string(codegen::name_of(GetParam().policy)).c_str(), cuda.device().c_str(),
              agree.mismatched_hits, agree.pixels, agree.median_dz, psnr);
  EXPECT_LE(agree.mismatch_fraction(), 0.001);
  EXPECT_LE(agree.median_dz, 1e-4);
  EXPECT_GE(psnr, 40.0);
}

std::vector<Case> extra_rays_cases() {
  std::vector<Case> cases;
  for (const char* scene : {"mirror-torus.toml", "glass-blobby.toml"})
    for (codegen::CudaMath math : {codegen::CudaMath::precise, codegen::CudaMath::fast})
      for (codegen::Specialization policy :
           {codegen::Specialization::runtime, codegen::Specialization::constants})
        cases.push_back({scene, math, policy});
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.scene.substr(0, info.param.scene.find('.'));
  std::replace(name.begin(), name.end(), '-', '_');
  return name + "_" + std::string(codegen::name_of(info.param.math)) + "_" +
         std::string(codegen::name_of(info.param.policy));
}

INSTANTIATE_TEST_SUITE_P(ExampleScenes, CudaExtraRaysVsCpu, ::testing::ValuesIn(extra_rays_cases()),
                         case_name);

INSTANTIATE_TEST_SUITE_P(Poster, CudaVsCpu, ::testing::ValuesIn(poster_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string name =
                               info.param.scene.substr(0, info.param.scene.find('.'));
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name + "_" + std::string(codegen::name_of(info.param.math)) +
                                  "_" + std::string(codegen::name_of(info.param.policy));
                         });

TEST(CudaPathOnGpu, UnderRuntimeMovingAParameterRecompilesNothingAndMovesTheSurface) {
  ISOTRACE_SKIP_WITHOUT_GPU();
  Plan plan = poster_plan("torus.toml", 160, 90);
  CudaOptions options;
  options.specialize = codegen::Specialization::runtime;
  CudaPath cuda(options);
  const Frame before = cuda.render(plan, {}).frame;
  const int compiles = nvrtc_compile_count();
  ASSERT_EQ(plan.params[0].name, "R");
  plan.params[0].value = 0.8;  // a smaller ring
  const Frame after = cuda.render(plan, {}).frame;
  EXPECT_EQ(nvrtc_compile_count(), compiles);
  size_t changed = 0;
  for (size_t k = 0; k < before.pixel_count(); ++k) changed += before.hit(k) != after.hit(k);
  EXPECT_GT(changed, before.pixel_count() / 100) << "the new R did not reach the kernel";
  // And the cpu path agrees on the moved surface.
  const Agreement agree = compare(cpu_frame(plan), after);
  EXPECT_LE(agree.mismatch_fraction(), 0.001);
}

TEST(CudaPathOnGpu, UnderConstantsMovingAParameterCompilesANewKernelThatMovesTheSurface) {
  ISOTRACE_SKIP_WITHOUT_GPU();
  Plan plan = poster_plan("torus.toml", 160, 90);
  CudaOptions options;
  options.specialize = codegen::Specialization::constants;
  options.no_cache = true;
  CudaPath cuda(options);
  const Frame before = cuda.render(plan, {}).frame;
  const int compiles = nvrtc_compile_count();
  plan.params[0].value = 0.8;
  const Frame after = cuda.render(plan, {}).frame;
  EXPECT_EQ(nvrtc_compile_count(), compiles + 1) << "the new R is a literal of a new kernel";
  size_t changed = 0;
  for (size_t k = 0; k < before.pixel_count(); ++k) changed += before.hit(k) != after.hit(k);
  EXPECT_GT(changed, before.pixel_count() / 100);
  EXPECT_LE(compare(cpu_frame(plan), after).mismatch_fraction(), 0.001);
}

// The large-coordinate hard cases (docs/design.md "Local frames"): the kernel reads each
// surface's frame from the scene data and marches from the ray's entry as the cpu path does,
// whose frames reach the reference's accuracy there (tests/hard/precision_test.cpp). In the
// precise math mode the two round alike; a far camera's depths are held to ulp(1e5) in float.
TEST(CudaPathOnGpu, FarScenesInTheirFramesAgreeWithTheCpuPath) {
  ISOTRACE_SKIP_WITHOUT_GPU();
  CudaOptions options;
  options.math = codegen::CudaMath::precise;
  CudaPath cuda(options);
  for (const char* name : {"far-object", "far-object-1e6", "far-camera"}) {
    Scene scene = load_scene(
        (cuda_test::source_root() / "scenes/hard" / (std::string(name) + ".toml")).string());
    scene.image = {320, 180};
    const Plan plan = make_plan(scene);
    const RenderResult gpu = cuda.render(plan, RenderRequest{1, 1});
    const Agreement agree = compare(cpu_frame(plan), gpu.frame);
    std::printf("%s: hit mismatches %zu of %zu, median |dZ| %.3g, max |dZ| %.3g\n", name,
                agree.mismatched_hits, agree.pixels, agree.median_dz, agree.max_dz);
    EXPECT_GT(agree.both_hit, agree.pixels / 10) << name;
    EXPECT_LE(agree.mismatch_fraction(), 0.001) << name;
    EXPECT_LE(agree.median_dz, std::string(name) == "far-camera" ? 1e-2 : 1e-6) << name;
  }
}

TEST(CudaPathOnGpu, FrameMetadataNamesTheDeviceAndTheMathMode) {
  ISOTRACE_SKIP_WITHOUT_GPU();
  CudaOptions options;
  options.math = codegen::CudaMath::fast;
  CudaPath cuda(options);
  const RenderResult r = cuda.render(poster_plan("three-spheres.toml", 64, 36), {});
  EXPECT_EQ(r.frame.metadata.at("device"), cuda.device());
  EXPECT_EQ(r.frame.metadata.at("cuda.math"), "fast");
  EXPECT_EQ(r.frame.metadata.at("cuda.arch"), cuda.arch());
}

// NVRTC 12.9+ caches compiles in the driver's compute cache once a driver is loaded, and a hit
// there returns the CUBIN with an empty log: the second compile of a kernel had no ptxas report
// and its bench rows no registers (seen on the GPU host only; a machine without a driver has no
// such cache). Two paths, the module cache off, compile the same kernel: both report ptxas's.
TEST(CudaPathOnGpu, EveryCompileOfAKernelReportsItsRegisters) {
  ISOTRACE_SKIP_WITHOUT_GPU();
  CudaOptions options;
  options.no_cache = true;
  const Plan plan = poster_plan("three-spheres.toml", 64, 36);
  std::string registers[2];
  for (std::string& r : registers) {
    const int compiles = nvrtc_compile_count();
    const RenderResult result = CudaPath(options).render(plan, {});
    ASSERT_GT(nvrtc_compile_count(), compiles) << "the kernel was not compiled again";
    const auto it = result.frame.metadata.find("cuda.registers");
    ASSERT_NE(it, result.frame.metadata.end()) << "no ptxas report in NVRTC's log";
    r = it->second;
  }
  EXPECT_EQ(registers[0], registers[1]);
}

// The counting kernel on the device (the floor's counting frame): the cpu path's samples within
// 1 % in total, never more than the plain kernel's evaluations at a pixel, and the same hits.
TEST(CudaPathOnGpu, TheCountingKernelCountsTheCpuPathsSamples) {
  ISOTRACE_SKIP_WITHOUT_GPU();
  const Plan plan = poster_plan("torus.toml", 160, 90);
  CudaOptions options;
  const Frame plain = CudaPath(options).render(plan, {}).frame;
  options.count_samples_only = true;
  const Frame counting = CudaPath(options).render(plan, {}).frame;
  EXPECT_EQ(counting.metadata.at(kStepsKey), kStepsOfSamples);
  CpuRenderOptions cpu_options;
  cpu_options.count_samples_only = true;
  const Frame cpu = CpuPath(cpu_options).render(plan, {}).frame;
  double samples_gpu = 0, samples_cpu = 0;
  size_t more = 0, hits_differ = 0;
  for (size_t k = 0; k < plain.pixel_count(); ++k) {
    samples_gpu += counting.steps[k];
    samples_cpu += cpu.steps[k];
    more += counting.steps[k] > plain.steps[k];
    hits_differ += counting.hit(k) != plain.hit(k);
  }
  EXPECT_EQ(more, 0u);
  EXPECT_EQ(hits_differ, 0u) << "the counting kernel marched otherwise";
  EXPECT_GT(samples_cpu, 0);
  EXPECT_NEAR(samples_gpu / samples_cpu, 1.0, 0.01);
}

// --precision double: the kernel in double against the cpu path in double, on every poster
// scene (blobby's sin and cos included: CUDA has them in double), in every math mode. Both march
// the same core with R = double and store float channels, so they should agree at least as
// well as the float pair, so the limits are the float test's (`scripts/gpu.sh precision`
// measures the double rows' error on the GPU host). Skips here, without a driver, saying why.
class CudaDoubleVsCpuDouble : public ::testing::TestWithParam<Case> {};

TEST_P(CudaDoubleVsCpuDouble, HitMaskAndDepthAgreeAt320x180) {
  ISOTRACE_SKIP_WITHOUT_GPU();
  const Plan plan = poster_plan(GetParam().scene, 320, 180);
  CpuRenderOptions cpu_options;
  cpu_options.double_precision = true;
  const Frame cpu = CpuPath(cpu_options).render(plan, {}).frame;
  CudaOptions options;
  options.math = GetParam().math;
  options.specialize = GetParam().policy;
  options.precision = codegen::Precision::f64;
  CudaPath cuda(options);
  const RenderResult gpu = cuda.render(plan, RenderRequest{1, 3});
  EXPECT_EQ(gpu.frame.metadata.at("precision"), "double");
  const Agreement agree = compare(cpu, gpu.frame);
  std::printf(
      "%s double, math %s %s on %s: hit mismatches %zu of %zu, median |dZ| %.3g, max |dZ| "
      "%.3g, median |dN| %.3g, gpu %.3f ms\n",
      GetParam().scene.c_str(), std::string(codegen::name_of(GetParam().math)).c_str(),
      std::string(codegen::name_of(GetParam().policy)).c_str(), cuda.device().c_str(),
      agree.mismatched_hits, agree.pixels, agree.median_dz, agree.max_dz, agree.median_dn,
      gpu.times.gpu_ms.back());
  EXPECT_GT(agree.both_hit, agree.pixels / 20);
  EXPECT_LE(agree.mismatch_fraction(), 0.001);
  EXPECT_LE(agree.median_dz, 1e-4);
  EXPECT_LE(agree.median_dn, 1e-2);
}

std::vector<Case> double_cases() {
  std::vector<Case> cases;
  for (const char* scene : {"torus.toml", "blobby.toml", "three-spheres.toml"})
    for (codegen::CudaMath math :
         {codegen::CudaMath::precise, codegen::CudaMath::fmad, codegen::CudaMath::fast})
      cases.push_back({scene, math, codegen::Specialization::runtime});
  cases.push_back({"torus.toml", codegen::CudaMath::fmad, codegen::Specialization::constants});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(PosterScenes, CudaDoubleVsCpuDouble, ::testing::ValuesIn(double_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string name =
                               info.param.scene.substr(0, info.param.scene.find('.'));
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name + "_" + std::string(codegen::name_of(info.param.math)) +
                                  "_" + std::string(codegen::name_of(info.param.policy));
                         });

// --cuda-block changes which threads share a warp, not what a pixel computes: every block
// gives the 8 x 8 block's frame bit for bit (an image that no block divides evenly).
TEST(CudaPathOnGpu, EveryThreadBlockRendersTheSameFrame) {
  ISOTRACE_SKIP_WITHOUT_GPU();
  const Plan plan = poster_plan("blobby.toml", 101, 57);
  const Frame base = CudaPath(CudaOptions{}).render(plan, {}).frame;
  for (auto [x, y] : {std::pair{16, 16}, std::pair{32, 8}, std::pair{32, 32}, std::pair{8, 4}}) {
    SCOPED_TRACE(std::to_string(x) + "x" + std::to_string(y));
    CudaOptions o;
    o.block_x = x;
    o.block_y = y;
    const Frame f = CudaPath(o).render(plan, {}).frame;
    EXPECT_EQ(f.metadata.at("cuda.block"), std::to_string(x) + "x" + std::to_string(y));
    ASSERT_EQ(f.z.size(), base.z.size());
    EXPECT_EQ(std::memcmp(f.z.data(), base.z.data(), base.z.size() * sizeof(float)), 0);
    EXPECT_EQ(std::memcmp(f.rgba.data(), base.rgba.data(), base.rgba.size() * sizeof(float)), 0);
    EXPECT_EQ(f.steps, base.steps);
  }
}

}  // namespace
}  // namespace isotrace::cuda

namespace isotrace::cuda {
namespace {

// The channel sets on the device (--channels; common/image/channel_set.h): the kernel's display
// frame is its full frame's colour quantised by the stated rule, every byte, and its depth
// frame's Z is the full frame's bit for bit (the hit mask with it); the absent channels are
// absent. The same agreement CI checks on the cpu path and llvmpipe
// (tests/glsl/channel_sets_llvmpipe_test.cpp).
TEST(CudaPathOnGpu, DisplayAndDepthSetsAreTheFullFrameQuantisedAndCut) {
  ISOTRACE_SKIP_WITHOUT_GPU();
  for (const char* name : {"torus.toml", "three-spheres.toml"}) {
    SCOPED_TRACE(name);
    const Plan plan = poster_plan(name, 64, 36);
    const auto frame_of = [&plan](ChannelSet set) {
      CudaOptions o;
      o.channels = set;
      return CudaPath(o).render(plan, {}).frame;
    };
    const Frame full = frame_of(ChannelSet::full);
    const Frame display = frame_of(ChannelSet::display);
    const Frame depth = frame_of(ChannelSet::depth);
    EXPECT_TRUE(display.z.empty() && display.steps.empty());
    EXPECT_TRUE(depth.rgba.empty() && depth.steps.empty());
    ASSERT_EQ(display.rgba.size(), full.rgba.size());
    size_t off = 0;
    for (size_t i = 0; i < full.rgba.size(); ++i)
      off += display.rgba[i] != unorm8_value(quantize_unorm8(full.rgba[i]));
    EXPECT_EQ(off, 0u) << "display bytes that are not the full colour quantised";
    ASSERT_EQ(depth.z.size(), full.z.size());
    size_t z_off = 0;
    for (size_t k = 0; k < full.z.size(); ++k)
      z_off += std::memcmp(&depth.z[k], &full.z[k], sizeof(float)) != 0;
    EXPECT_EQ(z_off, 0u) << "depth Z that is not the full Z bit for bit";
    EXPECT_EQ(display.metadata.at("channels"), "display");
  }
}

}  // namespace
}  // namespace isotrace::cuda
