// The generated kernel, run on the host: its text (dispatch by surface index, parameters, the
// scene in __constant__ memory or compiled in, pixel indexing, the nine channel writes) is
// compiled by the host compiler under a small shim that stands in for CUDA's built-ins, then
// called once per "thread" and compared with the cpu path, under both specialisation policies. The
// GPU run checks the same on the device; this catches a wrong kernel on any machine, before device
// time is spent.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "common/cpu/cpu_path.h"
#include "common/device_scene.h"
#include "common/march/method_names.h"
#include "common/march/scene_data.h"
#include "cuda_path/kernel_source.h"
#include "cuda_test_support.h"

namespace isotrace::cuda {
namespace {

// What NVRTC provides implicitly, for a host compiler. Serial only: the "thread" indices are
// globals set by the caller before each call.
constexpr const char* kShim = R"(#include <cctype>
#include <cmath>
#include <cstring>
#define __device__
#define __global__
#define __constant__
#define __launch_bounds__(...)
struct float4 { float x, y, z, w; };
inline float4 make_float4(float x, float y, float z, float w) { return float4{x, y, z, w}; }
inline float __int_as_float(int i) { float f; std::memcpy(&f, &i, sizeof f); return f; }
inline double __longlong_as_double(long long i) { double f; std::memcpy(&f, &i, sizeof f); return f; }
struct uint3 { unsigned x, y, z; };
extern "C" { uint3 blockIdx, threadIdx, blockDim; }
)";

struct HostKernel {
  void* lib = nullptr;
  void (*render)(DeviceFrame) = nullptr;
  // The run-time data's symbols; absent from a kernel of constants (and `params` from a plan
  // without parameters).
  void* scene = nullptr;   // core::SceneData<R>, R the program's precision
  void* params = nullptr;  // ParamData: one R per parameter
  void* rays = nullptr;    // a plan with samples or secondary rays only
  struct Uint3 {
    unsigned x, y, z;
  };
  Uint3 *block_idx = nullptr, *thread_idx = nullptr, *block_dim = nullptr;
  ~HostKernel() {
    if (lib) dlclose(lib);
  }
};

// Compiles `source` into a shared object in `dir`; empty string on success, else the log.
std::string build(const KernelSource& source, const std::filesystem::path& dir, HostKernel& k) {
  const std::filesystem::path cu = dir / "scene_host.cpp", so = dir / "scene_host.so",
                              log = dir / "build.log";
  std::ofstream(cu) << kShim << source.text;
  const std::string cmd = std::string(ISOTRACE_HOST_CXX) + " -std=c++17 -O1 -shared -fPIC -I" +
                          cuda_test::source_root().string() + " " + cu.string() + " -o " +
                          so.string() + " > " + log.string() + " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::ifstream in(log);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  k.lib = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!k.lib) return dlerror();
  k.render = reinterpret_cast<void (*)(DeviceFrame)>(dlsym(k.lib, kKernelName));
  k.scene = dlsym(k.lib, kSceneSymbol);
  k.params = dlsym(k.lib, kParamsSymbol);
  k.rays = dlsym(k.lib, codegen::kExtraRaysSymbol);
  k.block_idx = static_cast<HostKernel::Uint3*>(dlsym(k.lib, "blockIdx"));
  k.thread_idx = static_cast<HostKernel::Uint3*>(dlsym(k.lib, "threadIdx"));
  k.block_dim = static_cast<HostKernel::Uint3*>(dlsym(k.lib, "blockDim"));
  if (!k.render || !k.block_idx || !k.thread_idx || !k.block_dim)
    return "a symbol of the kernel is missing";
  return {};
}

// One launch as the cuda path makes it: the run-time data uploaded (as CudaPath does, from the
// program's description), 8 x 8 blocks over the image, every thread in turn.
Frame run(const Plan& plan, const codegen::GpuProgram& program, HostKernel& k) {
  if (program.options.specialize == codegen::Specialization::runtime) {
    if (!k.scene) throw std::runtime_error("the kernel has no scene symbol");
    const std::vector<std::byte> scene = codegen::cuda_scene_bytes(program);
    std::memcpy(k.scene, scene.data(), scene.size());
    const std::vector<std::byte> params = codegen::cuda_param_bytes(program);
    if (!params.empty()) {
      if (!k.params) throw std::runtime_error("the kernel has no params symbol");
      std::memcpy(k.params, params.data(), params.size());
    }
    const std::vector<std::byte> rays = codegen::cuda_extra_rays_bytes(program);
    if (!rays.empty()) {
      if (!k.rays) throw std::runtime_error("the kernel has no rays symbol");
      std::memcpy(k.rays, rays.data(), rays.size());
    }
  } else if (k.scene || k.params || k.rays) {
    throw std::runtime_error("a kernel of constants exports run-time data symbols");
  }
  Frame f(plan.image.width, plan.image.height);
  const DeviceFrame out{
      uint64_t(uintptr_t(f.rgba.data())),    uint64_t(uintptr_t(f.z.data())),
      uint64_t(uintptr_t(f.nx.data())),      uint64_t(uintptr_t(f.ny.data())),
      uint64_t(uintptr_t(f.nz.data())),      uint64_t(uintptr_t(f.steps.data())),
      uint64_t(uintptr_t(f.invalid.data())), uint64_t(uintptr_t(f.uncertain.data())),
      uint64_t(uintptr_t(f.splits.data()))};
  const unsigned gx = unsigned((f.width + kBlockWidth - 1) / kBlockWidth);
  const unsigned gy = unsigned((f.height + kBlockHeight - 1) / kBlockHeight);
  *k.block_dim = {unsigned(kBlockWidth), unsigned(kBlockHeight), 1};
  for (unsigned by = 0; by < gy; ++by)
    for (unsigned bx = 0; bx < gx; ++bx)
      for (unsigned ty = 0; ty < unsigned(kBlockHeight); ++ty)
        for (unsigned tx = 0; tx < unsigned(kBlockWidth); ++tx) {
          *k.block_idx = {bx, by, 0};
          *k.thread_idx = {tx, ty, 0};
          k.render(out);
        }
  return f;
}

struct Case {
  std::string scene;
  codegen::Specialization specialize;
  codegen::Precision precision = codegen::Precision::f32;
};

class EmulatedKernel : public ::testing::TestWithParam<Case> {};

TEST_P(EmulatedKernel, RunOnTheHostMatchesTheCpuPath) {
  if (std::system((std::string(ISOTRACE_HOST_CXX) + " --version > /dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "no host compiler at " << ISOTRACE_HOST_CXX;
  Plan plan = cuda_test::plan_of("scenes/" + GetParam().scene + ".toml");
  plan.image = {61, 35};  // odd sizes: partial blocks on both edges
  cuda_test::ScratchDir dir;
  HostKernel k;
  const bool f64 = GetParam().precision == codegen::Precision::f64;
  const codegen::GpuProgram program =
      describe_kernel(plan, {GetParam().specialize, false, GetParam().precision});
  const std::string failure = build(kernel_source_of(program), dir.path(), k);
  ASSERT_TRUE(failure.empty()) << failure;

  const Frame kernel = run(plan, program, k);
  CpuRenderOptions options;
  options.double_precision = f64;  // the double kernel against the cpu path in double
  const Frame cpu = CpuPath(options).render(plan, {}).frame;

  size_t hits = 0, mismatched = 0;
  double max_dz = 0, max_drgb = 0;
  for (size_t p = 0; p < cpu.pixel_count(); ++p) {
    hits += cpu.hit(p);
    if (cpu.hit(p) != kernel.hit(p)) {
      ++mismatched;
      continue;
    }
    if (cpu.hit(p)) max_dz = std::max(max_dz, double(std::abs(cpu.z[p] - kernel.z[p])));
    for (int c = 0; c < 4; ++c)
      max_drgb = std::max(max_drgb, double(std::abs(cpu.rgba[4 * p + c] - kernel.rgba[4 * p + c])));
    EXPECT_EQ(cpu.steps[p], kernel.steps[p]) << "pixel " << p;
    EXPECT_EQ(cpu.invalid[p], kernel.invalid[p]) << "pixel " << p;
  }
  std::printf("%s (%s, %s): %zu hit pixels, %zu hit mismatches, max |dZ| %.3g, max |dRGBA| %.3g\n",
              GetParam().scene.c_str(),
              std::string(codegen::name_of(GetParam().specialize)).c_str(),
              std::string(codegen::name_of(GetParam().precision)).c_str(), hits, mismatched, max_dz,
              max_drgb);
  if (GetParam().scene.rfind("poster/", 0) == 0) {
    EXPECT_GT(hits, cpu.pixel_count() / 20);
  }
  // The same core in the same float arithmetic, op by op: only libm and the evaluator's
  // order of operations could separate the two, so the limits are far below the GPU agreement
  // limits.
  EXPECT_EQ(mismatched, 0u);
  EXPECT_LE(max_dz, 1e-5);
  EXPECT_LE(max_drgb, 1e-4);
}

// Every scene, under both policies: the hard cases (poles, jumps, NaN domains, double roots)
// exercise the validity check and the bracket search, which the poster scenes barely reach.
std::vector<Case> all_cases() {
  std::vector<Case> cases;
  const std::filesystem::path root = cuda_test::source_root() / "scenes";
  for (const auto& f : cuda_test::scene_files())
    for (codegen::Specialization s :
         {codegen::Specialization::runtime, codegen::Specialization::constants})
      cases.push_back({std::filesystem::relative(f, root).replace_extension().string(), s});
  // --precision double: the kernel printed in double (double literals, sin not sinf, the core
  // with R = double) against the cpu path in double, on the poster scenes, a far object in the
  // scene's frame, shadows and secondary rays.
  for (const char* scene :
       {"poster/torus", "poster/blobby", "poster/three-spheres", "hard/far-object",
        "examples/rounded-cube-shadows", "examples/mirror-torus"})
    for (codegen::Specialization s :
         {codegen::Specialization::runtime, codegen::Specialization::constants})
      cases.push_back({scene, s, codegen::Precision::f64});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Scenes, EmulatedKernel, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string n = info.param.scene + "_" +
                                           std::string(codegen::name_of(info.param.specialize));
                           if (info.param.precision == codegen::Precision::f64) n += "_double";
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// The counting kernel (ISOTRACE_COUNT_SAMPLES_ONLY, the floor's counting frame): its steps are
// the cpu path's counting frame's, pixel for pixel, and the rest of its frame the plain
// kernel's: the march is the same, only what the tally counts differs. A sign test, taylor
// samples (with a refiner that reads the slope on blobby), shadows, and secondary rays.
struct CountingCase {
  std::string scene;
  IntervalTest test;
  Refiner refine;
};

class EmulatedCountingKernel : public ::testing::TestWithParam<CountingCase> {};

TEST_P(EmulatedCountingKernel, CountsTheCpuPathsSamples) {
  if (std::system((std::string(ISOTRACE_HOST_CXX) + " --version > /dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "no host compiler at " << ISOTRACE_HOST_CXX;
  const CountingCase& c = GetParam();
  Scene scene = load_scene((cuda_test::source_root() / ("scenes/" + c.scene + ".toml")).string());
  scene.image = {37, 21};
  scene.march.test = c.test;
  scene.march.refine = c.refine;
  const Plan plan = make_plan(scene);
  KernelOptions options;
  options.count_samples_only = true;
  const codegen::GpuProgram program = describe_kernel(plan, options);
  const KernelSource source = kernel_source_of(program);
  ASSERT_NE(source.text.find("#define ISOTRACE_COUNT_SAMPLES_ONLY 1"), std::string::npos);
  cuda_test::ScratchDir dir;
  HostKernel k;
  const std::string failure = build(source, dir.path(), k);
  ASSERT_TRUE(failure.empty()) << failure;
  const Frame kernel = run(plan, program, k);

  CpuRenderOptions cpu_options;
  const Frame plain = CpuPath(cpu_options).render(plan, {}).frame;
  cpu_options.count_samples_only = true;
  const Frame counting = CpuPath(cpu_options).render(plan, {}).frame;
  size_t hits = 0, fewer = 0;
  for (size_t p = 0; p < plain.pixel_count(); ++p) {
    EXPECT_EQ(kernel.steps[p], counting.steps[p]) << "pixel " << p;
    EXPECT_EQ(kernel.hit(p), plain.hit(p)) << "pixel " << p;
    EXPECT_EQ(kernel.splits[p], plain.splits[p]) << "pixel " << p;
    hits += plain.hit(p);
    fewer += kernel.steps[p] < plain.steps[p];
  }
  EXPECT_GT(hits, 0u);
  EXPECT_GT(fewer, 0u) << "no pixel evaluated anything but samples";
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, EmulatedCountingKernel,
    ::testing::Values(
        CountingCase{"poster/torus", IntervalTest::sign, Refiner::bisection},
        CountingCase{"poster/torus", IntervalTest::taylor, Refiner::ridders},
        CountingCase{"poster/blobby", IntervalTest::taylor, Refiner::newton},
        CountingCase{"examples/rounded-cube-shadows", IntervalTest::taylor, Refiner::ridders},
        CountingCase{"examples/mirror-torus", IntervalTest::taylor, Refiner::ridders}),
    [](const ::testing::TestParamInfo<CountingCase>& info) {
      std::string n = info.param.scene + "_" + std::string(name_of(info.param.test)) + "_" +
                      std::string(name_of(info.param.refine));
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

}  // namespace
}  // namespace isotrace::cuda
