// GLSL 4.50: the spelling of every operation, literal and input in the shader paths.
#include "common/codegen/dialect_table.h"

namespace isotrace::codegen {

const Dialect& glsl_dialect() {
  static const Dialect d = build_dialect(
      Dialect{
          .name = "glsl",
          .scalar = "float",
          .vec3 = "vec3",
          .function_qualifier = "",
          .out_param = "out float {name}",
          .vec3_ctor = "vec3({0}, {1}, {2})",
          .extra_params = "",
          .literal_suffix = "",
          // GLSL has no infinity literal, and 1.0/0.0 in a constant expression is undefined.
          .infinity = "uintBitsToFloat(0x7F800000u)",
          .nan = "uintBitsToFloat(0x7FC00000u)",
          .inputs = {"p.x", "p.y", "p.z", "d.x", "d.y", "d.z"},
          // Parameters are uniforms so that they can be tuned live without recompiling.
          .param = "u_{name}",
          .param_declaration = "uniform float u_{name};",
          .ops = {},  // filled from the list below
      },
      {
          {expr::Op::add, "{0} + {1}"},
          {expr::Op::sub, "{0} - {1}"},
          {expr::Op::mul, "{0} * {1}"},
          {expr::Op::div, "{0} / {1}"},
          {expr::Op::neg, "-{0}"},
          {expr::Op::pow, "pow({0}, {1})"},
          {expr::Op::sin, "sin({0})"},
          {expr::Op::cos, "cos({0})"},
          {expr::Op::tan, "tan({0})"},
          {expr::Op::asin, "asin({0})"},
          {expr::Op::acos, "acos({0})"},
          {expr::Op::atan, "atan({0})"},
          {expr::Op::atan2, "atan({0}, {1})"},
          {expr::Op::exp, "exp({0})"},
          {expr::Op::log, "log({0})"},
          {expr::Op::sqrt, "sqrt({0})"},
          {expr::Op::abs, "abs({0})"},
          {expr::Op::min, "min({0}, {1})"},
          {expr::Op::max, "max({0}, {1})"},
          {expr::Op::floor, "floor({0})"},
          {expr::Op::sign, "sign({0})"},
      });
  return d;
}

}  // namespace isotrace::codegen
