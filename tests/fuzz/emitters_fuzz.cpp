// Expression text -> a one-surface scene -> the generated GLSL (glslang must accept both the
// fragment and the compute variant) and the generated CUDA (NVRTC must compile it). Every
// expression the parser accepts must pass; an error from the emitters or the compilers is a
// finding. Only the emitters' top-level entry points are called, so this stays valid however
// they are built inside.
#include <functional>

#include "common/plan.h"
#include "common/scene/scene_loader.h"
#include "shader_path/glsl_emitter.h"
#include "tests/fuzz/fuzz_support.h"
#if ISOTRACE_HAVE_CUDA
#include "cuda_path/kernel_source.h"
#include "cuda_path/nvrtc_compiler.h"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace isotrace;
  const std::string text(fuzz::as_text(data, size));
  Scene scene;
  try {
    scene = scene_from_expression(text);
  } catch (const Error&) {
    return 0;
  }
  scene.params = {{"R", 1.0}, {"r", 0.4}};
  // The plan's options follow from the text, so each input always builds the same code.
  const std::size_t h = std::hash<std::string>{}(text);
  scene.march.test = (h & 1) ? IntervalTest::taylor : IntervalTest::sign;
  scene.march.refine = (h & 2) ? Refiner::ridders : Refiner::bisection;
  scene.shading.shadows = (h & 4) != 0;
  Plan plan;
  try {
    plan = make_plan(scene);
  } catch (const Error&) {
    return 0;  // not an expression the parser accepts
  }
  try {
    (void)glsl::emit_checked_shader(plan, glsl::Variant::fragment);
    (void)glsl::emit_checked_shader(plan, glsl::Variant::compute);
#if ISOTRACE_HAVE_CUDA
    // NVRTC spends about 0.15 s per transcendental operation (common/expr/limits.h): past a
    // few dozen an input would take longer than the fuzzer's time-out, so such inputs are
    // checked against glslang only. The code they generate differs only in how many calls
    // it holds, not in kind.
    int transcendental = 0;
    for (const PlannedSurface& s : plan.surfaces)
      transcendental += s.code.f.op_counts().transcendental +
                        s.code.f_dfdt.op_counts().transcendental +
                        s.code.grad.op_counts().transcendental;
    if (transcendental <= 48) {
      cuda::CompileOptions options;
      options.no_cache = true;
      (void)cuda::compile_kernel(cuda::generate_kernel_source(plan), options);
    }
#endif
  } catch (const Error& e) {
    fuzz::finding("accepted expression, rejected generated code: " + text + "\n" + e.format());
  }
  return 0;
}
