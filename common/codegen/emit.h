// SSA programs as source text. One generic emitter prints the same lines for every target;
// everything that differs between targets (types, literals, function names, how parameters
// arrive) is a row of that target's Dialect table, never an `if (glsl)` in the emitter.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/expr/ops.h"
#include "common/expr/program.h"
#include "common/expr/surface_code.h"

namespace isotrace::codegen {

inline constexpr int kOpCount = 0
#define ISOTRACE_OP_COUNT(name, spelling, arity, cost) +1
    ISOTRACE_EXPR_OPS(ISOTRACE_OP_COUNT)
#undef ISOTRACE_OP_COUNT
    ;

// Templates below use {0} and {1} for the operands, {name} and {index} for a parameter.
struct Dialect {
  std::string name;                // "glsl", "cuda"
  std::string scalar;              // "float"
  std::string vec3;                // "vec3", "Vec3f"
  std::string function_qualifier;  // "" or "__device__ inline" (followed by a space when set)
  std::string out_param;           // "out float {name}", "float& {name}"
  std::string vec3_ctor;           // "vec3({0}, {1}, {2})", "Vec3f{{0}, {1}, {2}}"
  std::string extra_params;        // appended to every signature: "", ", const float* params"
  std::string literal_suffix;      // "", "f"
  std::string infinity;            // an expression for +inf (neither language has a literal)
  std::string nan;                 // an expression for a quiet NaN
  std::array<std::string, expr::kInputCount> inputs;  // "p.x" ... "d.z"
  std::string param;                                  // "u_{name}", "params[{index}]"
  std::string param_declaration;          // "uniform float u_{name};" or "" when passed as an array
  std::array<std::string, kOpCount> ops;  // per Op: "{0} + {1}", "sinf({0})"; leaves unused
};

const Dialect& glsl_dialect();
const Dialect& cuda_dialect();
// "glsl" or "cuda"; throws isotrace::Error for another name.
const Dialect& dialect_named(const std::string& name);

// A float literal in the dialect: enough digits to round-trip a float, always with a decimal
// point or exponent ("1.0", "1.5f", "1e-05f"); negative values in parentheses.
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

// Declarations the functions rely on (GLSL: one uniform per parameter; CUDA: nothing).
std::string emit_param_declarations(const Dialect& d, const std::vector<std::string>& param_names);

}  // namespace isotrace::codegen
