// Interval semantics of every operation of the expression language (common/expr/ops.h), with
// outward rounding. Each one returns a value that encloses op(a, b) for every a, b in the
// operands, with the point semantics of common/expr/semantics.h (std::pow, std::fmin, ...)
// except where the real function and IEEE part ways: x/0, log(0) and tan at a pole are
// undefined here (IEEE gives inf), so the reference never calls such a point a root.
//
// Choices that matter to the solver:
//   - Division by an interval containing 0 gives two pieces, (-inf, a/b.lo] u [a/b.hi, inf),
//     undefined and discontinuous: the gap proves "no root" next to a pole of 1/x.
//   - tan over one pole gives its two pieces; over more than one, or with a pole too close to
//     an end to place it, the entire line.
//   - floor over one jump gives {floor lo} u {floor hi}, so floor(x) - 0.5 excludes 0 at once.
//   - sin and cos include +-1 wherever k pi/2 may lie inside (ends checked with a slack for the
//     rounding of pi/2), so wide intervals are exact up to the end values.
//   - pow with a point integer exponent is the integer power (defined for a negative base);
//     with any other exponent a negative base is outside the domain (std::pow gives NaN).
#pragma once

#include "common/expr/ops.h"
#include "common/interval/interval.h"

namespace isotrace::interval {

IntervalValue add(const IntervalValue& a, const IntervalValue& b);
IntervalValue sub(const IntervalValue& a, const IntervalValue& b);
IntervalValue mul(const IntervalValue& a, const IntervalValue& b);
// a * a, knowing both factors are the same value: [-1, 1]^2 is [0, 1], not [-1, 1].
IntervalValue square(const IntervalValue& a);
IntervalValue div(const IntervalValue& a, const IntervalValue& b);
IntervalValue neg(const IntervalValue& a);
IntervalValue pow(const IntervalValue& a, const IntervalValue& b);

IntervalValue sin(const IntervalValue& a);
IntervalValue cos(const IntervalValue& a);
IntervalValue tan(const IntervalValue& a);
IntervalValue asin(const IntervalValue& a);
IntervalValue acos(const IntervalValue& a);
IntervalValue atan(const IntervalValue& a);
IntervalValue atan2(const IntervalValue& y, const IntervalValue& x);

IntervalValue exp(const IntervalValue& a);
IntervalValue log(const IntervalValue& a);
IntervalValue sqrt(const IntervalValue& a);
IntervalValue abs(const IntervalValue& a);
// std::fmin / fmax semantics: where one operand is undefined (NaN) the result is the other.
IntervalValue min(const IntervalValue& a, const IntervalValue& b);
IntervalValue max(const IntervalValue& a, const IntervalValue& b);
IntervalValue floor(const IntervalValue& a);
IntervalValue sign(const IntervalValue& a);

// Dispatch on the op (b is ignored by unary ops). Leaves (constant, input, param) have no
// operands; the evaluator reads their values itself, and they give the entire line here.
IntervalValue apply(expr::Op op, const IntervalValue& a, const IntervalValue& b);

}  // namespace isotrace::interval
