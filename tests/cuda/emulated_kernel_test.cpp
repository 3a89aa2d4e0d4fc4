// The generated kernel, run on the host: its text (dispatch by surface index, parameters,
// __constant__ scene, pixel indexing, the seven channel writes) is compiled by the host
// compiler under a small shim that stands in for CUDA's built-ins, then called once per
// "thread" and compared with the cpu path. The GPU run checks the same on the device; this
// catches a wrong kernel on any machine, before device time is spent.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "common/cpu/cpu_path.h"
#include "common/device_scene.h"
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
#define __launch_bounds__(n)
struct float4 { float x, y, z, w; };
inline float4 make_float4(float x, float y, float z, float w) { return float4{x, y, z, w}; }
inline float __int_as_float(int i) { float f; std::memcpy(&f, &i, sizeof f); return f; }
struct uint3 { unsigned x, y, z; };
extern "C" { uint3 blockIdx, threadIdx, blockDim; }
)";

struct HostKernel {
  void* lib = nullptr;
  void (*render)(DeviceFrame) = nullptr;
  core::SceneData<float>* scene = nullptr;
  float* params = nullptr;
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
  k.scene = static_cast<core::SceneData<float>*>(dlsym(k.lib, kSceneSymbol));
  k.params = static_cast<float*>(dlsym(k.lib, kParamsSymbol));
  k.block_idx = static_cast<HostKernel::Uint3*>(dlsym(k.lib, "blockIdx"));
  k.thread_idx = static_cast<HostKernel::Uint3*>(dlsym(k.lib, "threadIdx"));
  k.block_dim = static_cast<HostKernel::Uint3*>(dlsym(k.lib, "blockDim"));
  if (!k.render || !k.scene || !k.params || !k.block_idx || !k.thread_idx || !k.block_dim)
    return "a symbol of the kernel is missing";
  return {};
}

// One launch as the cuda path makes it: 8 x 8 blocks over the image, every thread in turn.
Frame run(const Plan& plan, HostKernel& k) {
  *k.scene = make_scene_data<float>(plan, SceneDataOptions{plan.shading.highlight_invalid});
  const std::vector<float> values = plan.param_values();
  for (size_t i = 0; i < values.size(); ++i) k.params[i] = values[i];
  Frame f(plan.image.width, plan.image.height);
  const DeviceFrame out{uint64_t(uintptr_t(f.rgba.data())),   uint64_t(uintptr_t(f.z.data())),
                        uint64_t(uintptr_t(f.nx.data())),     uint64_t(uintptr_t(f.ny.data())),
                        uint64_t(uintptr_t(f.nz.data())),     uint64_t(uintptr_t(f.steps.data())),
                        uint64_t(uintptr_t(f.invalid.data()))};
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

class EmulatedKernel : public ::testing::TestWithParam<std::string> {};

TEST_P(EmulatedKernel, RunOnTheHostMatchesTheCpuPath) {
  if (std::system((std::string(ISOTRACE_HOST_CXX) + " --version > /dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "no host compiler at " << ISOTRACE_HOST_CXX;
  Plan plan = cuda_test::plan_of("scenes/" + GetParam() + ".toml");
  plan.image = {61, 35};  // odd sizes: partial blocks on both edges
  cuda_test::ScratchDir dir;
  HostKernel k;
  const std::string failure = build(generate_kernel_source(plan), dir.path(), k);
  ASSERT_TRUE(failure.empty()) << failure;

  const Frame kernel = run(plan, k);
  CpuRenderOptions options;
  options.progress = false;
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
  std::printf("%s: %zu hit pixels, %zu hit mismatches, max |dZ| %.3g, max |dRGBA| %.3g\n",
              GetParam().c_str(), hits, mismatched, max_dz, max_drgb);
  if (GetParam().rfind("poster/", 0) == 0) {
    EXPECT_GT(hits, cpu.pixel_count() / 20);
  }
  // The same core in the same float arithmetic, op by op: only libm and the evaluator's
  // order of operations could separate the two, so the limits are far below issue 5's.
  EXPECT_EQ(mismatched, 0u);
  EXPECT_LE(max_dz, 1e-5);
  EXPECT_LE(max_drgb, 1e-4);
}

// Every scene: the hard cases (poles, jumps, NaN domains, double roots) exercise the validity
// check and the bracket search, which the poster scenes barely reach.
std::vector<std::string> all_scenes() {
  std::vector<std::string> names;
  const std::filesystem::path root = cuda_test::source_root() / "scenes";
  for (const auto& f : cuda_test::scene_files())
    names.push_back(std::filesystem::relative(f, root).replace_extension().string());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Scenes, EmulatedKernel, ::testing::ValuesIn(all_scenes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace isotrace::cuda
