// The GLSL twin of the marching core, compiled for the host: the program the glsl-compute path
// runs (less its entry point), turned into C++ by a few mechanical rewrites and a shim for
// GLSL's vector types and built-ins, built with the host compiler in IEEE float arithmetic and
// run pixel by pixel. It must spend exactly the cpu path's evaluations, splits and uncertain
// leaves and find exactly its roots, on every scene under scenes/, for every interval test and
// refiner of the method tables. This is the
// bit-exact half of the guard against drift between common/march/*.h and common/march/glsl/:
// on a GPU driver (llvmpipe included) GLSL may round division and sqrt to 2.5 ulp, so there the
// twins agree within limits only (tests/glsl/render_llvmpipe_test.cpp, tests/glsl/twin_test.cpp).
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>

#include "common/codegen/program.h"
#include "common/codegen/program_data.h"
#include "common/cpu/cpu_path.h"
#include "common/march/method_names.h"
#include "tests/support/scene_files.h"
#include "tests/support/twinned_methods.h"

namespace isotrace::codegen {
namespace {

// What GLSL provides, for a host compiler, in float: GLSL's own definitions of min, max and
// clamp (not fmin), its vectors with component-wise operators.
constexpr const char* kShim = R"(#include <cmath>
#include <cstring>
namespace glsl_twin {
typedef unsigned uint;
struct vec3 {
  float x, y, z;
  vec3() = default;
  explicit vec3(float s) : x(s), y(s), z(s) {}
  vec3(float a, float b, float c) : x(a), y(b), z(c) {}
};
inline vec3 operator+(vec3 a, vec3 b) { return vec3(a.x + b.x, a.y + b.y, a.z + b.z); }
inline vec3 operator-(vec3 a, vec3 b) { return vec3(a.x - b.x, a.y - b.y, a.z - b.z); }
inline vec3 operator-(vec3 a) { return vec3(-a.x, -a.y, -a.z); }
inline vec3 operator*(vec3 a, float s) { return vec3(a.x * s, a.y * s, a.z * s); }
inline vec3 operator*(float s, vec3 a) { return vec3(s * a.x, s * a.y, s * a.z); }
inline vec3 operator*(vec3 a, vec3 b) { return vec3(a.x * b.x, a.y * b.y, a.z * b.z); }
inline vec3& operator+=(vec3& a, vec3 b) { a = a + b; return a; }
struct vec4 {
  float x, y, z, w;
  vec4() = default;
  vec4(vec3 v, float a) : x(v.x), y(v.y), z(v.z), w(a) {}
};
inline float uintBitsToFloat(uint u) { float f; std::memcpy(&f, &u, 4); return f; }
inline bool isnan(float x) { return std::isnan(x); }
inline float min(float x, float y) { return y < x ? y : x; }
inline float max(float x, float y) { return x < y ? y : x; }
inline int clamp(int x, int lo, int hi) { return x < lo ? lo : (x > hi ? hi : x); }
inline float clamp(float x, float lo, float hi) { return min(max(x, lo), hi); }
inline float abs(float x) { return std::fabs(x); }
inline float sqrt(float x) { return std::sqrt(x); }
inline float pow(float x, float y) { return std::pow(x, y); }
inline float sin(float x) { return std::sin(x); }
inline float cos(float x) { return std::cos(x); }
inline float tan(float x) { return std::tan(x); }
inline float asin(float x) { return std::asin(x); }
inline float acos(float x) { return std::acos(x); }
inline float atan(float x) { return std::atan(x); }
inline float atan(float y, float x) { return std::atan2(y, x); }
inline float exp(float x) { return std::exp(x); }
inline float log(float x) { return std::log(x); }
inline float floor(float x) { return std::floor(x); }
inline float sign(float x) { return x > 0.0f ? 1.0f : (x < 0.0f ? -1.0f : 0.0f); }
inline float ceil(float x) { return std::ceil(x); }
inline int floatBitsToInt(float x) { int i; std::memcpy(&i, &x, 4); return i; }
inline float intBitsToFloat(int i) { float f; std::memcpy(&f, &i, 4); return f; }
)";

constexpr const char* kEntry = R"(
}  // namespace glsl_twin

extern "C" void twin_render(const void* scene, const void* params, const void* rays, int width,
                            int height, float* t, unsigned* counts) {
  static_assert(sizeof(glsl_twin::sc) == SCENE_BYTES, "the twin's SceneData layout");
  std::memcpy(&glsl_twin::sc, scene, sizeof glsl_twin::sc);
  PARAMS_COPY
  RAYS_COPY
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const glsl_twin::PixelResult r = glsl_twin::render_pixel(i, j);
      const int k = j * width + i;
      t[k] = r.t;
      counts[4 * k + 0] = r.evals;
      counts[4 * k + 1] = r.invalid;
      counts[4 * k + 2] = r.uncertain;
      counts[4 * k + 3] = r.splits;
    }
}
)";

// The GLSL program as C++: the entry point cut off, the uniform block made plain globals,
// `out`/`inout` parameters references, float literals float.
std::string as_cpp(const ProgramText& program, bool has_params, bool has_rays) {
  std::string text;
  for (const SourceSection& s : program.sections()) {
    if (s.origin.rfind("glsl/main_", 0) == 0) break;
    for (int line = s.first_line; line <= s.last_line; ++line) text += program.line(line) + "\n";
  }
  text = std::regex_replace(text, std::regex("#version[^\n]*\n"), "");
  text = std::regex_replace(text, std::regex(R"(layout\(std140[^\n]*\{\n)"), "");
  text = std::regex_replace(
      text, std::regex(R"(\n  (SceneData sc;|ParamData params;|ExtraRaysData rays;))"), "\n$1");
  text = std::regex_replace(
      text, std::regex(R"((ExtraRaysData rays;|ParamData params;|SceneData sc;)\n\};\n)"), "$1\n");
  text = std::regex_replace(text, std::regex(R"(([(,]\s*)(?:inout|out) (\w+) )"), "$1$2& ");
  text = std::regex_replace(
      text, std::regex(R"(\b([0-9]+\.[0-9]*(?:e[-+]?[0-9]+)?|[0-9]+e[-+]?[0-9]+)\b)"), "$1f");
  std::string entry = kEntry;
  entry.replace(entry.find("SCENE_BYTES"), 11,
                std::to_string(size_of(*scene_data_type_of_core(), LayoutRule::c)));
  entry.replace(entry.find("PARAMS_COPY"), 11,
                has_params ? "std::memcpy(&glsl_twin::params, params, sizeof glsl_twin::params);"
                           : "(void)params;");
  entry.replace(
      entry.find("RAYS_COPY"), 9,
      has_rays ? "std::memcpy(&glsl_twin::rays, rays, sizeof glsl_twin::rays);" : "(void)rays;");
  return std::string(kShim) + text + entry;
}

using RenderFn = void (*)(const void*, const void*, const void*, int, int, float*, unsigned*);

struct HostTwin {
  void* lib = nullptr;
  RenderFn render = nullptr;
  ~HostTwin() {
    if (lib) dlclose(lib);
  }
};

std::string build(const std::string& source, const std::filesystem::path& dir, HostTwin& twin) {
  const std::filesystem::path cpp = dir / "twin.cpp", so = dir / "twin.so", log = dir / "build.log";
  std::ofstream(cpp) << source;
  // -O0 and no contraction: every float operation as written, rounded once, as the core's.
  const std::string cmd = std::string(ISOTRACE_HOST_CXX) +
                          " -std=c++20 -O0 -ffp-contract=off -shared -fPIC " + cpp.string() +
                          " -o " + so.string() + " > " + log.string() + " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    std::ifstream in(log);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()) +
           "\n(source: " + cpp.string() + ")";
  }
  twin.lib = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!twin.lib) return dlerror();
  twin.render = reinterpret_cast<RenderFn>(dlsym(twin.lib, "twin_render"));
  return twin.render ? "" : "twin_render is missing";
}

class GlslTwinOnTheHost : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(GlslTwinOnTheHost, SpendsTheCoresEvaluationsAndFindsItsRootsOnEveryPixelWithEveryMethod) {
  if (std::system((std::string(ISOTRACE_HOST_CXX) + " --version > /dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "no host compiler at " << ISOTRACE_HOST_CXX;
  Scene scene = load_scene(GetParam().string());
  scene.image = {48, 27};
  const Plan compiled = make_plan(scene);
  // The heavy scenes in their own configuration only (test_support::is_heavy_scene).
  const bool heavy = test_support::is_heavy_scene(GetParam());
  for (const std::string& test_name : interval_test_names()) {
    // A test that does not apply to the scene (descartes on a non-polynomial) is refused by
    // make_plan: PlanRefusals tests that.
    if (!test_applies(*parse_interval_test(test_name), compiled)) continue;
    if (heavy && test_name != isotrace::name_of(compiled.march.test)) continue;
    for (const std::string& refine_name : refiner_names()) {
      if (heavy && refine_name != isotrace::name_of(compiled.march.refine)) continue;
      const IntervalTest test = *parse_interval_test(test_name);
      const Refiner refine = *parse_refiner(refine_name);
      if (!test_support::twinned_pair(test, refine)) continue;
      scene.march.test = test;
      scene.march.refine = refine;
      const Plan plan = make_plan(scene);
      ProgramOptions options;
      options.target = Target::glsl_compute;
      options.specialize = Specialization::runtime;
      const GpuProgram program = describe_program(plan, options);
      const std::string what = GetParam().filename().string() + " " +
                               std::string(isotrace::name_of(test)) + " + " +
                               std::string(isotrace::name_of(refine));
      const std::filesystem::path dir =
          std::filesystem::temp_directory_path() /
          ("isotrace-twin-" + std::to_string(::getpid()) + "-" + GetParam().stem().string() +
           std::to_string(int(test)) + std::to_string(int(refine)));
      std::filesystem::create_directories(dir);
      HostTwin twin;
      const std::string failure = build(
          as_cpp(print_program(program), program.params_type != nullptr, program.core.extra_rays),
          dir, twin);
      ASSERT_TRUE(failure.empty()) << what << ":\n" << failure;

      const std::vector<std::byte> sc = cuda_scene_bytes(program);
      const std::vector<std::byte> params = cuda_param_bytes(program);
      const std::vector<std::byte> rays = cuda_extra_rays_bytes(program);
      const size_t n = size_t(plan.image.width) * size_t(plan.image.height);
      std::vector<float> t(n);
      std::vector<unsigned> counts(4 * n);
      twin.render(sc.data(), params.data(), rays.data(), plan.image.width, plan.image.height,
                  t.data(), counts.data());
      CpuRenderOptions cpu_options;
      const Frame cpu = CpuPath(cpu_options).render(plan, {}).frame;
      size_t steps_differ = 0, t_differ = 0, counts_differ = 0;
      for (size_t k = 0; k < n; ++k) {
        steps_differ += cpu.steps[k] != counts[4 * k];
        t_differ += !(cpu.z[k] == t[k] || (std::isinf(cpu.z[k]) && std::isinf(t[k])));
        counts_differ += cpu.invalid[k] != counts[4 * k + 1] ||
                         cpu.uncertain[k] != counts[4 * k + 2] ||
                         cpu.splits[k] != counts[4 * k + 3];
      }
      EXPECT_EQ(steps_differ, 0u) << what;
      EXPECT_EQ(t_differ, 0u) << what;
      EXPECT_EQ(counts_differ, 0u) << what << ": invalid roots, uncertain leaves or splits";
      std::filesystem::remove_all(dir);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, GlslTwinOnTheHost,
    ::testing::ValuesIn(test_support::sanitizer_sample(test_support::scene_files())),
    [](const ::testing::TestParamInfo<std::filesystem::path>& info) {
      return test_support::scene_param_name(info.param);
    });

}  // namespace
}  // namespace isotrace::codegen
