// The cuda path's host side against a stand-in driver (fake_libcuda.cpp), on a machine without
// a GPU: the real NVRTC CUBIN is loaded, SceneData and the parameters reach the module's
// globals, the launch covers the image, every channel is read back into the right place, a
// failing call is an Error naming it, and nothing is left allocated or retained afterwards.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <cstdlib>
#include <utility>

#include "common/device_scene.h"
#include "common/error.h"
#include "common/march/scene_data.h"
#include "cuda_path/cuda_path.h"
#include "cuda_path/device_peaks_query.h"
#include "cuda_path/kernel_source.h"
#include "cuda_path/nvrtc_compiler.h"
#include "cuda_test_support.h"

namespace isotrace::cuda {
namespace {

// Before any test runs, so the path's first dlopen finds the stand-in.
const bool kUseFakeDriver = [] {
  setenv("ISOTRACE_LIBCUDA", ISOTRACE_FAKE_LIBCUDA, 1);
  return true;
}();

// The stand-in's steering functions, from the very library the driver table opened.
struct Fake {
  void* lib = dlopen(ISOTRACE_FAKE_LIBCUDA, RTLD_NOW | RTLD_LOCAL);
  template <class F>
  F* fn(const char* name) {
    void* p = lib ? dlsym(lib, name) : nullptr;
    if (!p) throw std::runtime_error(std::string("fake driver lacks ") + name);
    return reinterpret_cast<F*>(p);
  }
  void declare(const char* name, size_t bytes) {
    fn<void(const char*, size_t)>("fake_cuda_declare_global")(name, bytes);
  }
  const void* global(const char* name) {
    return fn<const void*(const char*)>("fake_cuda_global")(name);
  }
  void fail(const char* call) { fn<void(const char*)>("fake_cuda_fail")(call); }
  int count(const char* what) { return fn<int()>(what)(); }
};

class FakeDriver : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(kUseFakeDriver);
    ASSERT_NE(fake.lib, nullptr) << dlerror();
    fake.fail(nullptr);
    fake.declare(kSceneSymbol, sizeof(core::SceneData<float>));
    // ParamData holds one float per parameter of the plan: the torus's R and r.
    fake.declare(kParamsSymbol, sizeof(float) * 2);
    options.cache_dir = cache.path();
  }
  Fake fake;
  cuda_test::ScratchDir cache;
  CudaOptions options;
};

// --precision double: the scene that reaches __constant__ memory is core::SceneData<double>,
// made in double (the parameter 1.1 whole, not 1.1f), and the frame says double.
TEST_F(FakeDriver, InDoubleTheSceneAndParametersUploadedAreDoubles) {
  ASSERT_EQ(CudaPath::unavailable_reason(), std::nullopt);
  fake.declare(kSceneSymbol, sizeof(core::SceneData<double>));
  fake.declare(kParamsSymbol, sizeof(double) * 2);
  Plan plan = cuda_test::plan_of("scenes/poster/torus.toml");
  plan.image = {16, 9};
  plan.params[0].value = 1.1;
  CudaOptions f64 = options;
  f64.precision = codegen::Precision::f64;
  CudaPath path(f64);
  const RenderResult r = path.render(plan, RenderRequest{0, 1});
  EXPECT_EQ(r.frame.metadata.at("precision"), "double");
  const auto* scene = static_cast<const core::SceneData<double>*>(fake.global(kSceneSymbol));
  EXPECT_EQ(scene->width, 16);
  EXPECT_EQ(scene->march.step, plan.march.step);
  EXPECT_EQ(scene->camera.tan_half_fov_y, make_scene_data<double>(plan).camera.tan_half_fov_y);
  const auto* params = static_cast<const double*>(fake.global(kParamsSymbol));
  EXPECT_EQ(params[0], 1.1);
}

TEST_F(FakeDriver, RenderUploadsTheSceneCoversTheImageAndReadsEveryChannelBack) {
  ASSERT_EQ(CudaPath::unavailable_reason(), std::nullopt);
  Plan plan = cuda_test::plan_of("scenes/poster/torus.toml");
  plan.image = {37, 23};  // not a multiple of the 8 x 8 block
  plan.params[0].value = 1.25;
  const int launches = fake.count("fake_cuda_launches");
  const int holds = fake.count("fake_cuda_holds");
  RenderResult r;
  {
    CudaOptions runtime = options;
    runtime.specialize = codegen::Specialization::runtime;  // what reaches __constant__ memory
    CudaPath path(runtime);
    EXPECT_EQ(path.device(), "Fake CUDA Device");
    EXPECT_EQ(path.arch(), "sm_90");
    r = path.render(plan, RenderRequest{2, 3});
    EXPECT_EQ(path.last_compile().arch, "sm_90");
    EXPECT_EQ(fake.count("fake_cuda_retained_contexts"), 1);
  }
  EXPECT_EQ(fake.count("fake_cuda_launches"), launches + 5) << "2 warm-up + 3 timed frames";
  // Each timed frame's events wait behind the hold kernel (cuda_path.cpp says why).
  EXPECT_EQ(fake.count("fake_cuda_holds"), holds + 3) << "one hold a timed frame";
  EXPECT_EQ(fake.fn<unsigned long long()>("fake_cuda_last_hold_ns")(), kHoldNanoseconds);
  unsigned grid[3], block[3];
  fake.fn<void(unsigned*, unsigned*)>("fake_cuda_last_launch")(grid, block);
  EXPECT_EQ(grid[0], 5u);  // ceil(37 / 8)
  EXPECT_EQ(grid[1], 3u);  // ceil(23 / 8)
  EXPECT_EQ(block[0] * block[1], unsigned(kBlockWidth * kBlockHeight));

  // What reached __constant__ memory.
  const auto* scene = static_cast<const core::SceneData<float>*>(fake.global(kSceneSymbol));
  EXPECT_EQ(scene->width, 37);
  EXPECT_EQ(scene->height, 23);
  EXPECT_FLOAT_EQ(scene->march.step, float(plan.march.step));
  const auto* params = static_cast<const float*>(fake.global(kParamsSymbol));
  EXPECT_FLOAT_EQ(params[0], 1.25f);
  EXPECT_FLOAT_EQ(params[1], float(plan.params[1].value));

  // Buffer b, element e holds b * 1e6 + e: each channel came from its own buffer, whole.
  const Frame& f = r.frame;
  ASSERT_EQ(f.pixel_count(), 37u * 23u);
  for (size_t k = 0; k < f.pixel_count(); ++k) {
    ASSERT_EQ(f.rgba[4 * k + 3], float(4 * k + 3)) << k;
    ASSERT_EQ(f.z[k], float(1000000 + k)) << k;
    ASSERT_EQ(f.nx[k], float(2000000 + k)) << k;
    ASSERT_EQ(f.ny[k], float(3000000 + k)) << k;
    ASSERT_EQ(f.nz[k], float(4000000 + k)) << k;
    ASSERT_EQ(f.steps[k], 5000000u + k) << k;
    ASSERT_EQ(f.invalid[k], 6000000u + k) << k;
    ASSERT_EQ(f.uncertain[k], 7000000u + k) << k;
    ASSERT_EQ(f.splits[k], 8000000u + k) << k;
  }
  ASSERT_EQ(r.times.gpu_ms.size(), 3u);
  ASSERT_EQ(r.times.wall_ms.size(), 3u);
  EXPECT_DOUBLE_EQ(r.times.gpu_ms[0], 0.75);
  EXPECT_EQ(f.metadata.at("device"), "Fake CUDA Device");
  EXPECT_EQ(f.metadata.at("path"), "cuda");

  EXPECT_EQ(fake.count("fake_cuda_live_allocations"), 0);
  EXPECT_EQ(fake.count("fake_cuda_live_modules"), 0);
  EXPECT_EQ(fake.count("fake_cuda_live_events"), 0);
  EXPECT_EQ(fake.count("fake_cuda_retained_contexts"), 0);
}

// --cuda-block: the launch takes the block asked for and a grid that covers the image with it,
// the kernel's __launch_bounds__ is compiled for it, the occupancy is of it, the frame says it;
// a block CUDA would refuse is refused before a context is made.
TEST_F(FakeDriver, TheThreadBlockIsTheOneAskedForAndCoversTheImage) {
  ASSERT_EQ(CudaPath::unavailable_reason(), std::nullopt);
  Plan plan = cuda_test::plan_of("scenes/poster/torus.toml");
  plan.image = {37, 23};
  CudaOptions wide = options;
  wide.block_x = 32;
  wide.block_y = 8;
  CudaPath path(wide);
  const RenderResult r = path.render(plan, RenderRequest{0, 1});
  unsigned grid[3], block[3];
  fake.fn<void(unsigned*, unsigned*)>("fake_cuda_last_launch")(grid, block);
  EXPECT_EQ(block[0], 32u);
  EXPECT_EQ(block[1], 8u);
  EXPECT_EQ(grid[0], 2u);  // ceil(37 / 32)
  EXPECT_EQ(grid[1], 3u);  // ceil(23 / 8)
  EXPECT_EQ(r.frame.metadata.at("cuda.block"), "32x8");
  KernelOptions kernel;
  kernel.block_x = 32;
  kernel.block_y = 8;
  EXPECT_NE(generate_kernel_source(plan, kernel).text.find("kBlockWidth = 32, kBlockHeight = 8"),
            std::string::npos);

  for (auto [x, y] : {std::pair{0, 8}, std::pair{64, 32}, std::pair{2048, 1}, std::pair{8, -1}}) {
    CudaOptions bad = options;
    bad.block_x = x;
    bad.block_y = y;
    try {
      CudaPath refused(bad);
      ADD_FAILURE() << x << "x" << y << " was taken";
    } catch (const Error& e) {
      EXPECT_EQ(e.key(), "--cuda-block") << e.format();
      EXPECT_NE(e.format().find("at most 1024 threads"), std::string::npos) << e.format();
    }
  }
  EXPECT_EQ(fake.count("fake_cuda_live_allocations"), 0);
}

// --cuda-occupancy: NVRTC gets the kernel's minimum of resident blocks for the path's block, the
// frame says what was asked (beside the occupancy ptxas's registers give, "cuda.occupancy");
// a number of warps no SM holds is refused before a context is made.
TEST_F(FakeDriver, TheOccupancyAskedForReachesNvrtcAndTheFrame) {
  Plan plan = cuda_test::plan_of("scenes/poster/torus.toml");
  plan.image = {16, 8};
  CudaOptions asked = options;
  asked.occupancy_warps = 16;  // 8 blocks of the 8 x 8 block's 2 warps
  CudaPath path(asked);
  const RenderResult r = path.render(plan, RenderRequest{0, 1});
  const std::vector<std::string>& o = path.last_compile().options;
  EXPECT_NE(std::find(o.begin(), o.end(), "-DISOTRACE_MIN_BLOCKS=8"), o.end());
  EXPECT_EQ(r.frame.metadata.at("cuda.occupancy_asked"), "16");
  EXPECT_NE(r.frame.metadata.at("cuda.occupancy").find("/64 warps"), std::string::npos);
  for (int bad : {-1, 65}) {
    CudaOptions refused_options = options;
    refused_options.occupancy_warps = bad;
    try {
      CudaPath refused(refused_options);
      ADD_FAILURE() << bad << " warps were taken";
    } catch (const Error& e) {
      EXPECT_EQ(e.key(), "--cuda-occupancy") << e.format();
    }
  }
}

TEST_F(FakeDriver, SecondRenderReusesTheLoadedModule) {
  const Plan plan = cuda_test::plan_of("scenes/poster/three-spheres.toml");
  Plan small = plan;
  small.image = {16, 8};
  CudaPath path(options);
  const int loads = fake.count("fake_cuda_module_loads");
  path.render(small, {});
  EXPECT_FALSE(path.last_compile().from_cache);
  small.camera.eye = {0.0, 2.0, 7.0};
  const int compiles = nvrtc_compile_count();
  path.render(small, {});
  EXPECT_TRUE(path.last_compile().reused);
  EXPECT_EQ(nvrtc_compile_count(), compiles);
  // The scene's module, and the timing kernels' (the hold and the empty kernel) once a path.
  EXPECT_EQ(fake.count("fake_cuda_module_loads"), loads + 2);

  // A second path finds the module in the disk cache.
  CudaPath other(options);
  other.render(small, {});
  EXPECT_TRUE(other.last_compile().from_cache);
  EXPECT_FALSE(other.last_compile().reused);
  EXPECT_EQ(nvrtc_compile_count(), compiles);
}

TEST_F(FakeDriver, NoCachePathCompilesOncePerKernelNotPerRender) {
  Plan plan = cuda_test::plan_of("scenes/poster/three-spheres.toml");
  plan.image = {16, 8};
  options.no_cache = true;
  CudaPath path(options);
  const int compiles = nvrtc_compile_count();
  path.render(plan, {});
  path.render(plan, {});
  EXPECT_EQ(nvrtc_compile_count(), compiles + 2) << "the scene's kernel and the timing kernels";
  EXPECT_FALSE(std::filesystem::exists(cache.path() / (path.last_compile().cache_key + ".cubin")));
}

TEST_F(FakeDriver, FailingLaunchIsAnErrorNamingTheCallAndLeaksNothing) {
  Plan plan = cuda_test::plan_of("scenes/poster/three-spheres.toml");
  plan.image = {16, 8};
  fake.fail("cuLaunchKernel");
  try {
    CudaPath path(options);
    path.render(plan, {});
    FAIL() << "the failed launch went unnoticed";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("cuLaunchKernel("), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("CUDA_ERROR_LAUNCH_FAILED (unspecified launch failure)"),
              std::string::npos)
        << e.message();
  }
  EXPECT_EQ(fake.count("fake_cuda_live_allocations"), 0);
  EXPECT_EQ(fake.count("fake_cuda_live_modules"), 0);
  EXPECT_EQ(fake.count("fake_cuda_retained_contexts"), 0);
}

TEST_F(FakeDriver, AsynchronousFaultIsCaughtAtTheFramesSynchronisation) {
  Plan plan = cuda_test::plan_of("scenes/poster/three-spheres.toml");
  plan.image = {16, 8};
  fake.fail("cuCtxSynchronize");
  CudaPath path(options);
  try {
    path.render(plan, {});
    FAIL() << "the fault went unnoticed";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("cuCtxSynchronize()"), std::string::npos) << e.message();
  }
}

TEST_F(FakeDriver, HostAndKernelLayoutMismatchIsCaught) {
  fake.declare(kSceneSymbol, sizeof(core::SceneData<float>) + 4);
  Plan plan = cuda_test::plan_of("scenes/poster/three-spheres.toml");
  plan.image = {16, 8};
  CudaPath path(options);
  try {
    path.render(plan, {});
    FAIL() << "a SceneData of the wrong size was uploaded";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("disagree on the layout"), std::string::npos) << e.message();
  }
  EXPECT_EQ(fake.count("fake_cuda_live_allocations"), 0);
}

// What the bench asks of a render besides its frames: the frames again back to back between
// one pair of events, an empty kernel of the same grid timed as a frame is, and ptxas's
// registers, spills and occupancy in the frame's metadata.
TEST_F(FakeDriver, OverheadsAreTimedOnRequestAndPtxasResourcesReachTheMetadata) {
  Plan plan = cuda_test::plan_of("scenes/poster/torus.toml");
  plan.image = {16, 8};
  options.no_cache = true;
  CudaPath path(options);
  const RenderResult plain = path.render(plan, RenderRequest{0, 2});
  EXPECT_TRUE(std::isnan(plain.times.back_to_back_ms)) << "not asked for";
  const int launches = fake.count("fake_cuda_launches");
  const int holds = fake.count("fake_cuda_holds");
  RenderRequest request{1, 4};
  request.overheads = true;
  const RenderResult r = path.render(plan, request);
  EXPECT_EQ(fake.count("fake_cuda_launches"), launches + 1 + 4 + 4 + 4)
      << "warm-up, timed frames, back-to-back frames, empty kernels";
  EXPECT_EQ(fake.count("fake_cuda_holds"), holds + 4 + 4)
      << "a hold before each timed frame and each empty kernel, none in the back-to-back run";
  EXPECT_EQ(r.times.back_to_back_frames, 4);
  EXPECT_FLOAT_EQ(r.times.back_to_back_ms, 0.75f / 4);  // the fake's events are 0.75 ms apart
  EXPECT_FLOAT_EQ(r.times.empty_kernel_ms, 0.75f);
  ASSERT_TRUE(path.last_compile().resources);
  const KernelResources& k = *path.last_compile().resources;
  EXPECT_GT(k.registers, 0);
  EXPECT_LE(k.registers, 255);
  EXPECT_EQ(k.max_warps, 64);
  EXPECT_EQ(r.frame.metadata.at("cuda.registers"), std::to_string(k.registers));
  EXPECT_NE(r.frame.metadata.at("cuda.occupancy").find("/64 warps"), std::string::npos);
}

// The floor of every bench row reads these: the attributes from the device, the rates from the
// compute capability, and peaks in the units the floor divides by.
TEST_F(FakeDriver, DevicePeaksComeFromTheDeviceAttributesAndTheComputeCapability) {
  const DevicePeaksOrWhy read = read_device_peaks(0);
  ASSERT_TRUE(read.peaks) << read.why_not;
  const DevicePeaks& p = *read.peaks;
  EXPECT_EQ(p.name, "Fake CUDA Device");
  EXPECT_EQ(p.sm_count, 132);
  EXPECT_EQ(p.per_sm.fp32_lanes, 128);  // compute capability 9.0
  EXPECT_EQ(p.per_sm.sfu, 16);
  // 2 x 128 x 132 x 1.98 GHz = 66.9 TFLOP/s; 16 x 132 x 1.98 GHz = 4.18 T SFU results/s;
  // 2 x 2.619 GHz x 5120 bits / 8 = 3.352 TB/s: NVIDIA's figures for the H100 SXM.
  EXPECT_NEAR(p.fp32_ops_per_s(), 66.908e12, 0.001e12);
  EXPECT_NEAR(p.sfu_ops_per_s(), 4.1818e12, 0.0001e12);
  EXPECT_NEAR(p.bytes_per_s(), 3.35232e12, 0.00001e12);
}

TEST_F(FakeDriver, PeaksOfADeviceThatDoesNotExistSayHowManyThereAre) {
  const DevicePeaksOrWhy read = read_device_peaks(3);
  EXPECT_FALSE(read.peaks);
  EXPECT_EQ(read.why_not, "no CUDA device 3 (this host has 1)");
}

}  // namespace
}  // namespace isotrace::cuda
