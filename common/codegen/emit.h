// SSA programs as source text. One generic emitter prints the same lines for every target;
// everything that differs between targets (types, literals, function names, how parameters
// arrive) is a row of that target's Dialect table, never an `if (glsl)` in the emitter.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/codegen/target.h"
#include "common/expr/ops.h"
#include "common/expr/program.h"
#include "common/expr/surface_code.h"

namespace isotrace::codegen {

inline constexpr int kOpCount = 0
#define ISOTRACE_OP_COUNT(name, spelling, arity, cost) +1
    ISOTRACE_EXPR_OPS(ISOTRACE_OP_COUNT)
#undef ISOTRACE_OP_COUNT
    ;

// One row per thing the two languages spell differently; the printer (print_program.cpp) and
// the SSA emitter below read nothing else about a target. Patterns use {0}, {1}, {2} for
// operands, {name}, {type}, {value}, {parts} as each row says.
struct Dialect {
  std::string name;                      // "glsl", "cuda"
  std::string language;                  // for messages: "GLSL", "CUDA C++"
  Precision precision = Precision::f32;  // of the scalar, the vectors and the literals
  std::string scalar;                    // "float", "double"
  std::string integer;                   // "int"
  std::string vec3;                      // "vec3", "Vec3f"
  std::string function_qualifier;        // "" or "__device__ inline" (followed by a space when set)
  std::string out_param;                 // "out float {name}", "float& {name}"
  std::string vec3_ctor;                 // "vec3({0}, {1}, {2})", "Vec3f{{0}, {1}, {2}}"
  std::string literal_suffix;            // "", "f"
  std::string infinity;                  // an expression for +inf (neither language has a literal)
  std::string nan;                       // an expression for a quiet NaN
  std::array<std::string, expr::kInputCount> inputs;  // "p.x" ... "d.z"
  std::string param;                                  // a parameter's value: "params.{field}"
  std::array<std::string, kOpCount> ops;  // per Op: "{0} + {1}", "sinf({0})"; leaves unused
  // The sine and cosine of one value in one call, {0} the value, {1} and {2} the names they are
  // written to: "sincosf({0}, &{1}, &{2})". Empty: the two are spelled apart (GLSL, whose
  // compiler shares their argument reduction itself).
  std::string sincos;
  // Where an op has no spelling (GLSL in double has no sin): why, "{op}" its name. An
  // expression that uses it is refused with this (emit_function throws isotrace::Error).
  std::string missing_op_reason;
  // Interval and reduced affine arithmetic (common/march/range.h, affine.h and their GLSL twins):
  // the types, and a range's constructor. The operations are functions of the same names in
  // both languages (r_add, a_mul, ...).
  std::string range_type;   // "Range", "Rangef"
  std::string range_ctor;   // "Range({0}, {1})", "Rangef{{0}, {1}}"
  std::string affine_type;  // "Affine", "Affinef"
  // The ray's polynomial in t (common/march/ray_poly.h and its GLSL twin), and how a function
  // takes a record it writes into.
  std::string ray_poly_type;  // "RayPoly", "RayPolyf"
  std::string inout_param;    // "inout {type} {name}", "{type}& {name}"

  // --- The program around the surface code (print_program.cpp).
  std::string prologue;  // the first lines: GLSL's #version
  // Included before the data when the target compiles the marching core from its C++ headers
  // (CUDA): {split_depth}, {shadow_rays}, {test}, {refine}. Empty for GLSL, which takes the
  // core's twin from core_templates, after the dispatch.
  std::string core_preamble;
  bool declares_core_records = false;  // GLSL prints SceneData and its parts; CUDA includes them
  std::string core_record_type;        // "{name}", "isotrace::core::{name}<float>"
  std::string int_constant;            // "const int {name} = {value};"; empty: the core has them
  // The scene's structure, compiled in in either policy (march_core.h, SceneShape; GLSL: the
  // twin's trace_ray and shade_hit read the same names): a count, {name} and {value}, and the
  // kind of surface k, {body} an expression of k. CUDA's are members of SceneSurfaces, GLSL's
  // globals printed with the data.
  std::string shape_count;  // "const int {name} = {value};"
  std::string shape_kind;   // "int surface_kind(int k) { return {body}; }"
  // Run-time data: a block around its members (GLSL) or one global per member (CUDA).
  std::string runtime_block_begin, runtime_member, runtime_block_end;
  // Compiled-in data: one global per member, {value} a literal of the whole record.
  std::string constant_global;
  std::string record_literal;  // "{type}({parts})", "{{parts}}"
  std::string array_literal;   // "{type}[{count}]({parts})", "{{parts}}"
  std::string vec3_literal;    // "vec3({0}, {1}, {2})", "{{0}, {1}, {2}}"
  // The core's templates under common/march/, before the surfaces' code (what it calls) and
  // after the dispatch (what calls it), with {test}, {refine} and {sample} ("f", or "f_dfdt"
  // when the test reads the slope); the interval and affine arithmetic's, printed before the
  // surfaces when the test reads an extension; and the fixed step's, printed before the
  // template that names {test} when the test marches at the fixed step. Empty where the core
  // has them (CUDA includes march_core.h).
  std::vector<std::string> core_before_surfaces, core_after_dispatch;
  std::string range_template, affine_template, fixed_step_template, ray_poly_template;
  // The entry point's template per target, and its work-group line: {x}, {y}, {threads}.
  std::string fragment_entry, compute_entry, kernel_entry;
  std::string work_group;
  // --- Extra rays (common/march/supersample.h, secondary.h), printed only for a plan that
  // needs them (Plan::needs_extra_rays): the lines after core_preamble that bring the core's
  // part in ({bounce_depth}: the bounce stack's depth; CUDA), the twin's templates spliced in
  // before render_pixel (GLSL), and the call of the extra rays' pixel entry point that takes
  // the place of render_pixel's (the "pixel_rays" block of shade.glsl or main_kernel.cu).
  std::string extra_rays_preamble;
  std::vector<std::string> extra_rays_templates;
  std::string pixel_rays_call;
  // --- Double precision: the interval tests the dialect's core has in double (empty: every
  // one), and why another is refused.
  std::vector<std::string> double_tests;
  std::string double_tests_reason;
};

// Each language in either precision (--precision; common/codegen/target.h).
const Dialect& glsl_dialect(Precision precision = Precision::f32);
const Dialect& cuda_dialect(Precision precision = Precision::f32);
// "glsl" or "cuda"; throws isotrace::Error for another name.
const Dialect& dialect_named(const std::string& name);

// A literal of the dialect's scalar: `v` rounded to float for a float dialect, with enough
// digits to round-trip it (9 for a float, 17 for a double), always with a decimal point or
// exponent ("1.0", "1.5f", "1e-05f", GLSL's double "0.1lf"); negative values in parentheses.
std::string format_literal(double v, const Dialect& d);

// The signature of one emitted function.
struct FunctionSignature {
  std::string name;
  bool takes_direction = false;  // adds "vec3 d" after "vec3 p"
  // The first `returned` outputs are the return value (1: scalar, 3: vec3); the others become
  // out parameters named by Program::output_names.
  int returned = 1;
};

// One function, one statement per line ("  float v3 = v1 * v2;"). Constants, inputs and
// parameters are written in place at their uses rather than as statements of their own.
std::string emit_function(const expr::Program& program, const Dialect& d,
                          const FunctionSignature& signature,
                          const std::vector<std::string>& param_names);

// The functions of surface k: "float f_<k>(vec3 p)", "vec3 grad_f_<k>(vec3 p)" and, when
// with_dfdt, "float f_dfdt_<k>(vec3 p, vec3 d, out float df_dt)"; each after a comment with
// the expression as written and as simplified.
std::string emit_surface_functions(const expr::SurfaceCode& surface, int k, const Dialect& d,
                                   const std::vector<std::string>& param_names, bool with_dfdt);

// How a program is extended to a ray segment: interval arithmetic (Range, r_ functions) or
// reduced affine arithmetic (Affine, a_ functions).
enum class Extension { range, affine };

// The extension of a program with one output over the ray segment o + [t0, t1] d:
// "Range NAME(vec3 o, vec3 d, float t0, float t1)" (or Affine), every instruction one
// operation of the extension (r_add, a_mul, ...), constants and parameters as points.
std::string emit_extension_function(const expr::Program& program, const Dialect& d,
                                    const std::string& name,
                                    const std::vector<std::string>& param_names,
                                    Extension extension);

// The coefficients of surface k's polynomial along the ray o + t d, c0 returned and the others
// as out parameters: "float ray_poly_<k>(vec3 p, vec3 d, out float c1, ...)" after a comment
// with the degree; empty for a surface that is not a polynomial (SurfaceCode::ray_degree -1).
std::string emit_ray_poly_function(const expr::SurfaceCode& surface, int k, const Dialect& d,
                                   const std::vector<std::string>& param_names);

// The function an op becomes in an extension: "r_add", "a_sin".
std::string extension_function_of(expr::Op op, Extension extension);

}  // namespace isotrace::codegen
