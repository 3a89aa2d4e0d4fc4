// GLSL 4.50: the spelling of every operation, literal and input in the shader paths.
#include <stdexcept>

#include "common/codegen/dialect_table.h"

namespace isotrace::codegen {

namespace {

Dialect glsl_float_dialect() {
  return build_dialect(
      Dialect{
          .name = "glsl",
          .language = "GLSL",
          .precision = Precision::f32,
          .scalar = "float",
          .integer = "int",
          .vec3 = "vec3",
          .function_qualifier = "",
          .out_param = "out float {name}",
          .vec3_ctor = "vec3({0}, {1}, {2})",
          .literal_suffix = "",
          // GLSL has no infinity literal, and 1.0/0.0 in a constant expression is undefined.
          .infinity = "uintBitsToFloat(0x7F800000u)",
          .nan = "uintBitsToFloat(0x7FC00000u)",
          .inputs = {"p.x", "p.y", "p.z", "d.x", "d.y", "d.z"},
          .param = "params.{field}",
          .ops = {},  // filled from the list below
          .range_type = "Range",
          .range_ctor = "Range({0}, {1})",
          .affine_type = "Affine",
          .ray_poly_type = "RayPoly",
          .inout_param = "inout {type} {name}",
          .prologue = "#version 450 core\n",
          .core_preamble = "",
          .declares_core_records = true,
          .core_record_type = "{name}",
          .int_constant = "const int {name} = {value};",
          // std140 because it is the one block layout GL 4.5 fixes for every driver; the host
          // packs the same rule (common/codegen/data_layout.h), and a test reads the driver's
          // own offsets back to check it.
          .runtime_block_begin = "layout(std140, binding = 0) uniform IsoData {",
          .runtime_member = "  {type} {name};",
          .runtime_block_end = "};",
          .constant_global = "const {type} {name} = {value};",
          .record_literal = "{type}({parts})",
          .array_literal = "{type}[{count}]({parts})",
          .vec3_literal = "vec3({0}, {1}, {2})",
          .core_before_surfaces = {"glsl/core.glsl"},
          .core_after_dispatch = {"glsl/ray_function.glsl", "glsl/sample_{sample}.glsl",
                                  "glsl/test_{test}.glsl",
                                  "glsl/refine_{refine}.glsl", "glsl/march.glsl",
                                  "glsl/shade.glsl"},
          .range_template = "glsl/range.glsl",
          .affine_template = "glsl/affine.glsl",
          .fixed_step_template = "glsl/fixed_step.glsl",
          .ray_poly_template = "glsl/ray_poly.glsl",
          .fragment_entry = "glsl/main_fragment.glsl",
          .compute_entry = "glsl/main_compute.glsl",
          .kernel_entry = "",
          .work_group =
              "layout(local_size_x = {x}, local_size_y = {y}, local_size_z = 1) in;",
          .extra_rays_preamble = "",
          .extra_rays_templates = {"glsl/secondary.glsl", "glsl/supersample.glsl"},
          .pixel_rays_call = "  return render_pixel_rays(i, j);\n",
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
}

}  // namespace

const Dialect& glsl_dialect(Precision precision) {
  static const Dialect f32 = glsl_float_dialect();
  // The GLSL twin (common/march/glsl/*.glsl) is written in float: the GLSL paths refuse double
  // before a program is described (compare/paths/path_table.cpp), so no caller gets here.
  if (precision == Precision::f64)
    throw std::logic_error("the GLSL dialect prints float programs only");
  return f32;
}

}  // namespace isotrace::codegen
