// The closed set of operations of the expression language, defined once. The parser, the
// printer, the simplifier, the derivative rules, the evaluators, the emitters' dialect tables
// and the op counter all read this list (libfive-style X-macro).
#pragma once

#include <string_view>

namespace isotrace::expr {

// How an operation is counted in the per-evaluation op counts.
enum class CostKind { none, add_mul, div, sqrt, transcendental, other };

// X(name, spelling, arity, cost)
//   spelling: the function name in the language (or the infix symbol for arithmetic).
#define ISOTRACE_EXPR_OPS(X)           \
  X(constant, "", 0, none)             \
  X(input, "", 0, none)                \
  X(param, "", 0, none)                \
  X(add, "+", 2, add_mul)              \
  X(sub, "-", 2, add_mul)              \
  X(mul, "*", 2, add_mul)              \
  X(div, "/", 2, div)                  \
  X(neg, "-", 1, add_mul)              \
  X(pow, "pow", 2, transcendental)     \
  X(sin, "sin", 1, transcendental)     \
  X(cos, "cos", 1, transcendental)     \
  X(tan, "tan", 1, transcendental)     \
  X(asin, "asin", 1, transcendental)   \
  X(acos, "acos", 1, transcendental)   \
  X(atan, "atan", 1, transcendental)   \
  X(atan2, "atan2", 2, transcendental) \
  X(exp, "exp", 1, transcendental)     \
  X(log, "log", 1, transcendental)     \
  X(sqrt, "sqrt", 1, sqrt)             \
  X(abs, "abs", 1, other)              \
  X(min, "min", 2, other)              \
  X(max, "max", 2, other)              \
  X(floor, "floor", 1, other)          \
  X(sign, "sign", 1, other)

enum class Op : unsigned char {
#define ISOTRACE_OP_ENUM(name, spelling, arity, cost) name,
  ISOTRACE_EXPR_OPS(ISOTRACE_OP_ENUM)
#undef ISOTRACE_OP_ENUM
};

struct OpInfo {
  std::string_view name;
  std::string_view spelling;
  int arity;
  CostKind cost;
};

const OpInfo& op_info(Op op);

// The inputs a surface program may read: the point and, for d/dt, the ray direction.
enum class Input : unsigned char { x, y, z, dx, dy, dz };
inline constexpr int kInputCount = 6;
std::string_view input_name(Input in);

}  // namespace isotrace::expr
