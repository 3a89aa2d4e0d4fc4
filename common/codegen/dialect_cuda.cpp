// CUDA C++ under NVRTC: the spelling of every operation, literal and input in the cuda path.
// The single-precision functions (sinf, not sin) keep the arithmetic in float, as GLSL's is.
#include "common/codegen/dialect_table.h"

namespace isotrace::codegen {

const Dialect& cuda_dialect() {
  static const Dialect d = build_dialect(
      Dialect{
          .name = "cuda",
          .language = "CUDA C++",
          .scalar = "float",
          .integer = "int",
          // isotrace::core::Vec3<float> of common/march/vec.h, aliased in the preamble.
          .vec3 = "Vec3f",
          .function_qualifier = "__device__ inline",
          .out_param = "float& {name}",
          .vec3_ctor = "Vec3f{{0}, {1}, {2}}",
          .literal_suffix = "f",
          .infinity = "__int_as_float(0x7f800000)",
          .nan = "__int_as_float(0x7fffffff)",
          .inputs = {"p.x", "p.y", "p.z", "d.x", "d.y", "d.z"},
          .param = "params.{field}",
          .ops = {},  // filled from the list below
          .range_type = "Rangef",
          .range_ctor = "Rangef{{0}, {1}}",
          .affine_type = "Affinef",
          .ray_poly_type = "RayPolyf",
          .inout_param = "{type}& {name}",
          .prologue = "",
          // The core is compiled from the very headers the cpu path compiles: NVRTC receives
          // them as in-memory headers under these names (cuda_path/core_source.h).
          .core_preamble =
              "// The split stack sized for this plan's depth, and shadow rays compiled in only\n"
              "// when the scene traces them (common/march/march_core.h).\n"
              "#define ISOTRACE_SPLIT_STACK_DEPTH {split_depth}\n"
              "#define ISOTRACE_SHADOW_RAYS {shadow_rays}\n"
              "#include \"common/march/march_core.h\"\n"
              "\n"
              "using isotrace::core::Vec3f;\n"
              "using Rangef = isotrace::core::Range<float>;\n"
              "using Affinef = isotrace::core::Affine<float>;\n"
              "using RayPolyf = isotrace::core::RayPoly<float>;\n"
              "// The other range and affine functions are found by argument-dependent lookup.\n"
              "using isotrace::core::a_point;\n"
              "using isotrace::core::a_segment;\n"
              "using isotrace::core::r_point;\n"
              "using isotrace::core::r_segment;\n"
              "\n"
              "// The interval test and refiner are template arguments of the core: this kernel\n"
              "// holds the code of these two only.\n"
              "constexpr isotrace::IntervalTest kTest = isotrace::IntervalTest::{test};\n"
              "constexpr isotrace::Refiner kRefine = isotrace::Refiner::{refine};\n",
          .declares_core_records = false,
          .core_record_type = "isotrace::core::{name}<float>",
          .int_constant = "",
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
              "  const isotrace::core::PixelResult<float> px =\n"
              "      isotrace::core::render_pixel_rays<kTest, kRefine>(sc, rays, surfaces, i, j);\n",
      },
      {
          {expr::Op::add, "{0} + {1}"},
          {expr::Op::sub, "{0} - {1}"},
          {expr::Op::mul, "{0} * {1}"},
          {expr::Op::div, "{0} / {1}"},
          {expr::Op::neg, "-{0}"},
          {expr::Op::pow, "powf({0}, {1})"},
          {expr::Op::sin, "sinf({0})"},
          {expr::Op::cos, "cosf({0})"},
          {expr::Op::tan, "tanf({0})"},
          {expr::Op::asin, "asinf({0})"},
          {expr::Op::acos, "acosf({0})"},
          {expr::Op::atan, "atanf({0})"},
          {expr::Op::atan2, "atan2f({0}, {1})"},
          {expr::Op::exp, "expf({0})"},
          {expr::Op::log, "logf({0})"},
          {expr::Op::sqrt, "sqrtf({0})"},
          {expr::Op::abs, "fabsf({0})"},
          {expr::Op::min, "fminf({0}, {1})"},
          {expr::Op::max, "fmaxf({0}, {1})"},
          {expr::Op::floor, "floorf({0})"},
          // No signf in CUDA; operands are plain names, so repeating {0} evaluates nothing twice.
          {expr::Op::sign, "({0} > 0.0f ? 1.0f : ({0} < 0.0f ? -1.0f : 0.0f))"},
      });
  return d;
}

}  // namespace isotrace::codegen
