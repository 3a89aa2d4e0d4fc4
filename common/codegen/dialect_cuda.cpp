// CUDA C++ under NVRTC: the spelling of every operation, literal and input in the cuda path,
// in either precision. In float the single-precision functions (sinf, not sin) keep the
// arithmetic in float, as GLSL's is; in double every function is the double one (sin), every
// literal unsuffixed, and the core is instantiated with R = double. --use_fast_math changes
// float arithmetic only: CUDA has no fast double intrinsics, so a double kernel under `fast`
// differs from `fmad` only in what remains in float (the frame's channels).
#include "common/codegen/dialect_table.h"

namespace isotrace::codegen {
namespace {

Dialect cuda_dialect_of(Precision precision) {
  const bool f64 = precision == Precision::f64;
  // {R}: the scalar; {V}, {G}, {A}, {P}: the vector, range, affine and ray-polynomial aliases
  // the preamble declares; {f}: a float function's suffix.
  const auto spell = [f64](std::string pattern) {
    pattern = substitute(pattern, "R", f64 ? "double" : "float");
    pattern = substitute(pattern, "V", f64 ? "Vec3d" : "Vec3f");
    pattern = substitute(pattern, "G", f64 ? "Ranged" : "Rangef");
    pattern = substitute(pattern, "A", f64 ? "Affined" : "Affinef");
    pattern = substitute(pattern, "P", f64 ? "RayPolyd" : "RayPolyf");
    return substitute(pattern, "f", f64 ? "" : "f");
  };
  const std::string zero = f64 ? "0.0" : "0.0f", one = f64 ? "1.0" : "1.0f";
  Dialect base{
      .name = "cuda",
      .language = "CUDA C++",
      .precision = precision,
      .scalar = spell("{R}"),
      .integer = "int",
      // isotrace::core::Vec3<R> of common/march/vec.h, aliased in the preamble.
      .vec3 = spell("{V}"),
      .function_qualifier = "__device__ inline",
      .out_param = spell("{R}& {name}"),
      .vec3_ctor = spell("{V}{{0}, {1}, {2}}"),
      .literal_suffix = spell("{f}"),
      .infinity = f64 ? "__longlong_as_double(0x7ff0000000000000LL)" : "__int_as_float(0x7f800000)",
      .nan = f64 ? "__longlong_as_double(0x7fffffffffffffffLL)" : "__int_as_float(0x7fffffff)",
      .inputs = {"p.x", "p.y", "p.z", "d.x", "d.y", "d.z"},
      .param = "params.{field}",
      .ops = {},  // filled from the list below
      // CUDA's precise sinf and cosf each reduce their argument (Payne-Hanek's slow path
      // for a large one, with its local array); sincosf reduces it once for both. Under
      // --use_fast_math it is __sincosf, the two SFU results of __sinf and __cosf.
      .sincos = "isotrace::core::core_sincos({0}, &{1}, &{2})",
      .missing_op_reason = {},  // CUDA spells every op in both precisions
      .range_type = spell("{G}"),
      .range_ctor = spell("{G}{{0}, {1}}"),
      .affine_type = spell("{A}"),
      .ray_poly_type = spell("{P}"),
      .inout_param = "{type}& {name}",
      .prologue = "",
      // The core is compiled from the very headers the cpu path compiles: NVRTC receives
      // them as in-memory headers under these names (cuda_path/core_source.h).
      .core_preamble =
          spell("// The split stack sized for this plan's depth, and shadow rays compiled in only\n"
                "// when the scene traces them (common/march/march_core.h).\n"
                "#define ISOTRACE_SPLIT_STACK_DEPTH {split_depth}\n"
                "#define ISOTRACE_SHADOW_RAYS {shadow_rays}\n"
                "#include \"common/march/march_core.h\"\n"
                "\n"
                "// The march's scalar (--precision): the core is instantiated with it.\n"
                "using Real = {R};\n"
                "using isotrace::core::{V};\n"
                "using {G} = isotrace::core::Range<{R}>;\n"
                "using {A} = isotrace::core::Affine<{R}>;\n"
                "using {P} = isotrace::core::RayPoly<{R}>;\n"
                "// The other range and affine functions are found by argument-dependent lookup.\n"
                "using isotrace::core::a_point;\n"
                "using isotrace::core::a_segment;\n"
                "using isotrace::core::r_point;\n"
                "using isotrace::core::r_segment;\n"
                "\n"
                "// The interval test and refiner are template arguments of the core: this kernel\n"
                "// holds the code of these two only.\n"
                "constexpr isotrace::IntervalTest kTest = isotrace::IntervalTest::{test};\n"
                "constexpr isotrace::Refiner kRefine = isotrace::Refiner::{refine};\n"),
      .declares_core_records = false,
      .core_record_type = spell("isotrace::core::{name}<{R}>"),
      .int_constant = "",
      .shape_count = "  static constexpr int {name} = {value};",
      .shape_kind = "  __device__ static constexpr int kind(int k) { return {body}; }",
      // __constant__ memory broadcasts one read to a whole warp: every thread reads the
      // same scene.
      .runtime_block_begin = "",
      .runtime_member = "__constant__ {type} {name};",
      .runtime_block_end = "",
      .constant_global = "__device__ constexpr {type} {name} = {value};",
      .record_literal = "{{parts}}",
      .array_literal = "{{parts}}",
      .vec3_literal = "{{0}, {1}, {2}}",
      .core_before_surfaces = {},
      .core_after_dispatch = {"cuda/surfaces.cu"},
      .range_template = "",
      .affine_template = "",
      .fixed_step_template = "",
      .ray_poly_template = "",
      .fragment_entry = "",
      .compute_entry = "",
      .kernel_entry = "cuda/main_kernel.cu",
      .work_group = "constexpr int kBlockWidth = {x}, kBlockHeight = {y};",
      .extra_rays_preamble =
          "\n// Samples and secondary rays, with the bounce stack sized for this plan\n"
          "// (common/march/supersample.h, secondary.h).\n"
          "#define ISOTRACE_BOUNCE_STACK_DEPTH {bounce_depth}\n"
          "#include \"common/march/supersample.h\"\n",
      .extra_rays_templates = {},
      .pixel_rays_call =
          "  const isotrace::core::PixelResult<Real> px =\n"
          "      isotrace::core::render_pixel_rays<kTest, kRefine>(sc, rays, surfaces, i, j);\n",
      .double_tests = {},  // every interval test; GLSL in double narrows it
      .double_tests_reason = {},
  };
  // The elementary functions through the core's overloads (common/march/core_math.h), which
  // pick float or double by the argument and which --cuda-libm outline makes out-of-line calls.
  const auto libm = [](std::string call) { return "isotrace::core::" + call; };
  // No signf in CUDA; operands are plain names, so repeating {0} evaluates nothing twice.
  const std::string sign =
      "({0} > " + zero + " ? " + one + " : ({0} < " + zero + " ? -" + one + " : " + zero + "))";
  return build_dialect(std::move(base), {
                                            {expr::Op::add, "{0} + {1}"},
                                            {expr::Op::sub, "{0} - {1}"},
                                            {expr::Op::mul, "{0} * {1}"},
                                            {expr::Op::div, "{0} / {1}"},
                                            {expr::Op::neg, "-{0}"},
                                            {expr::Op::pow, libm("core_pow({0}, {1})")},
                                            {expr::Op::sin, libm("core_sin({0})")},
                                            {expr::Op::cos, libm("core_cos({0})")},
                                            {expr::Op::tan, libm("core_tan({0})")},
                                            {expr::Op::asin, libm("core_asin({0})")},
                                            {expr::Op::acos, libm("core_acos({0})")},
                                            {expr::Op::atan, libm("core_atan({0})")},
                                            {expr::Op::atan2, libm("core_atan2({0}, {1})")},
                                            {expr::Op::exp, libm("core_exp({0})")},
                                            {expr::Op::log, libm("core_log({0})")},
                                            {expr::Op::sqrt, spell("sqrt{f}({0})")},
                                            {expr::Op::abs, spell("fabs{f}({0})")},
                                            {expr::Op::min, spell("fmin{f}({0}, {1})")},
                                            {expr::Op::max, spell("fmax{f}({0}, {1})")},
                                            {expr::Op::floor, spell("floor{f}({0})")},
                                            {expr::Op::sign, sign},
                                        });
}

}  // namespace

const Dialect& cuda_dialect(Precision precision) {
  static const Dialect f32 = cuda_dialect_of(Precision::f32), f64 = cuda_dialect_of(Precision::f64);
  return precision == Precision::f64 ? f64 : f32;
}

}  // namespace isotrace::codegen
