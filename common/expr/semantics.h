// The value of every operation, written once. The constant folder (double) and both
// evaluators (float, double) call apply_op, so a folded constant and an evaluated one agree.
#pragma once

#include <cmath>

#include "common/expr/ops.h"

namespace isotrace::expr {

// op applied to a and b (b is ignored by unary ops). Leaves (constant, input, param) have no
// operands and give 0 here; callers read their values elsewhere.
template <class R>
inline R apply_op(Op op, R a, R b) {
  switch (op) {
    case Op::constant:
    case Op::input:
    case Op::param:
      return R(0);
    case Op::add:
      return a + b;
    case Op::sub:
      return a - b;
    case Op::mul:
      return a * b;
    case Op::div:
      return a / b;
    case Op::neg:
      return -a;
    case Op::pow:
      return std::pow(a, b);
    case Op::sin:
      return std::sin(a);
    case Op::cos:
      return std::cos(a);
    case Op::tan:
      return std::tan(a);
    case Op::asin:
      return std::asin(a);
    case Op::acos:
      return std::acos(a);
    case Op::atan:
      return std::atan(a);
    case Op::atan2:
      return std::atan2(a, b);
    case Op::exp:
      return std::exp(a);
    case Op::log:
      return std::log(a);
    case Op::sqrt:
      return std::sqrt(a);
    case Op::abs:
      return std::fabs(a);
    // fmin/fmax (not a < b ? a : b) because CUDA's fminf/fmaxf are what the GPU runs.
    case Op::min:
      return std::fmin(a, b);
    case Op::max:
      return std::fmax(a, b);
    case Op::floor:
      return std::floor(a);
    case Op::sign:
      return a > R(0) ? R(1) : (a < R(0) ? R(-1) : R(0));
  }
  return R(0);
}

}  // namespace isotrace::expr
