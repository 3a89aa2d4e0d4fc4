// CUDA C++ under NVRTC: the spelling of every operation, literal and input in the cuda path.
// The single-precision functions (sinf, not sin) keep the arithmetic in float, as GLSL's is.
#include "common/codegen/dialect_table.h"

namespace isotrace::codegen {

const Dialect& cuda_dialect() {
  static const Dialect d = build_dialect(
      Dialect{
          .name = "cuda",
          .scalar = "float",
          // isotrace::core::Vec3<float> of common/march/march_core.h, aliased in the kernel source.
          .vec3 = "Vec3f",
          .function_qualifier = "__device__ inline",
          .out_param = "float& {name}",
          .vec3_ctor = "Vec3f{{0}, {1}, {2}}",
          // Parameters arrive as one array so that changing one needs no recompilation.
          .extra_params = ", const float* params",
          .literal_suffix = "f",
          .infinity = "__int_as_float(0x7f800000)",
          .nan = "__int_as_float(0x7fffffff)",
          .inputs = {"p.x", "p.y", "p.z", "d.x", "d.y", "d.z"},
          .param = "params[{index}]",
          .param_declaration = "",
          .ops = {},  // filled from the list below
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
