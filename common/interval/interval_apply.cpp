// One switch over the closed set of ops (ops.h): -Wswitch names any op added to the language
// without interval semantics here.
#include "common/interval/interval_ops.h"

namespace isotrace::interval {

IntervalValue apply(expr::Op op, const IntervalValue& a, const IntervalValue& b) {
  using expr::Op;
  switch (op) {
    case Op::constant:
    case Op::input:
    case Op::param:
      return IntervalValue::entire();
    case Op::add:
      return add(a, b);
    case Op::sub:
      return sub(a, b);
    case Op::mul:
      return mul(a, b);
    case Op::div:
      return div(a, b);
    case Op::neg:
      return neg(a);
    case Op::pow:
      return pow(a, b);
    case Op::sin:
      return sin(a);
    case Op::cos:
      return cos(a);
    case Op::tan:
      return tan(a);
    case Op::asin:
      return asin(a);
    case Op::acos:
      return acos(a);
    case Op::atan:
      return atan(a);
    case Op::atan2:
      return atan2(a, b);
    case Op::exp:
      return exp(a);
    case Op::log:
      return log(a);
    case Op::sqrt:
      return sqrt(a);
    case Op::abs:
      return abs(a);
    case Op::min:
      return min(a, b);
    case Op::max:
      return max(a, b);
    case Op::floor:
      return floor(a);
    case Op::sign:
      return sign(a);
  }
  return IntervalValue::entire();
}

}  // namespace isotrace::interval
