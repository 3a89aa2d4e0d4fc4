// GLSL 4.50: the spelling of every operation, literal and input in the shader paths.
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
          // sin and cos apart: GLSL has no sincos. Both calls on one value are there for the
          // driver's compiler to share (on NVIDIA both are hardware instructions behind one
          // scaling); what it makes of them is not visible here, no GL driver reports code.
          .sincos = "",
          .missing_op_reason = {},  // set below where the precision lacks an op
          .range_type = "Range",
          .range_ctor = "Range({0}, {1})",
          .affine_type = "Affine",
          .ray_poly_type = "RayPoly",
          .inout_param = "inout {type} {name}",
          // `real` and `real3`, the twin templates' scalar and vector, are the precision's.
          .prologue = "#version 450 core\n#define real float\n#define real3 vec3\n",
          .core_preamble = "",
          .declares_core_records = true,
          .core_record_type = "{name}",
          .int_constant = "const int {name} = {value};",
          .shape_count = "const int {name} = {value};",
          .shape_kind = "int surface_kind(int k) { return {body}; }",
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
                                  "glsl/test_{test}.glsl", "glsl/refine_{refine}.glsl",
                                  "glsl/march.glsl", "glsl/shade.glsl"},
          .range_template = "glsl/range.glsl",
          .affine_template = "glsl/affine.glsl",
          .fixed_step_template = "glsl/fixed_step.glsl",
          .ray_poly_template = "glsl/ray_poly.glsl",
          .fragment_entry = "glsl/main_fragment.glsl",
          .compute_entry = "glsl/main_compute.glsl",
          .kernel_entry = "",
          .work_group = "layout(local_size_x = {x}, local_size_y = {y}, local_size_z = 1) in;",
          .extra_rays_preamble = "",
          .extra_rays_templates = {"glsl/secondary.glsl", "glsl/supersample.glsl"},
          .pixel_rays_call = "  return render_pixel_rays(i, j);\n",
          .double_tests = {},  // every interval test; narrowed below in double
          .double_tests_reason = {},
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

// GLSL 4.50 in double: GL_ARB_gpu_shader_fp64, core since 4.0, gives double arithmetic, dvec3,
// sqrt, abs, min, max, floor, sign (and isnan, inversesqrt), but no transcendental function:
// those ops have no spelling here, and a surface that needs one is refused by name (emit.cpp)
// rather than evaluated in float. The twin's templates are written in `real` and `real3`, which
// the prologue makes double and dvec3; a literal gets "lf", so that 0.1 is the double 0.1.
Dialect glsl_double_dialect() {
  Dialect d = glsl_float_dialect();
  d.precision = Precision::f64;
  d.scalar = "double";
  d.vec3 = "dvec3";
  d.out_param = "out double {name}";
  d.vec3_ctor = "dvec3({0}, {1}, {2})";
  d.literal_suffix = "lf";
  // A float infinity or NaN converts to the double one; a constant expression either way.
  d.infinity = "double(uintBitsToFloat(0x7F800000u))";
  d.nan = "double(uintBitsToFloat(0x7FC00000u))";
  // The extension is core in 4.50, so the directive costs nothing there; a context without
  // fp64 is refused before compiling (shader_path/glsl_renderer.cpp).
  d.prologue =
      "#version 450 core\n#extension GL_ARB_gpu_shader_fp64 : enable\n"
      "#define real double\n#define real3 dvec3\n";
  d.vec3_literal = "dvec3({0}, {1}, {2})";
  for (expr::Op op :
       {expr::Op::pow, expr::Op::sin, expr::Op::cos, expr::Op::tan, expr::Op::asin, expr::Op::acos,
        expr::Op::atan, expr::Op::atan2, expr::Op::exp, expr::Op::log})
    d.ops[static_cast<int>(op)].clear();
  d.missing_op_reason =
      "GLSL has no double-precision {op} (GL_ARB_gpu_shader_fp64 has no transcendental "
      "functions); --precision double on the GLSL paths refuses it rather than evaluate it in "
      "float (the cpu and cuda paths march it in double)";
  // The interval and affine arithmetic (range.glsl, affine.glsl), the ray's polynomial and the
  // tests built on them round outward by stepping a float's bits and bound libm's float
  // errors; their twins are written for float only.
  d.double_tests = {"sign", "taylor"};
  d.double_tests_reason =
      "the GLSL twin has it in float only: its interval and affine arithmetic rounds outward "
      "by a float's ulp (floatBitsToInt in range.glsl) with float libm bounds, and the never-"
      "missing tests' leaf search and the ray polynomial's bounds are float's; in double the "
      "GLSL paths run the tests sign and taylor (the cpu and cuda paths run every test)";
  return d;
}

}  // namespace

const Dialect& glsl_dialect(Precision precision) {
  static const Dialect f32 = glsl_float_dialect(), f64 = glsl_double_dialect();
  return precision == Precision::f64 ? f64 : f32;
}

}  // namespace isotrace::codegen
